#include "render/gl_context.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ff::render {

std::string_view to_string(GlBackend backend) {
  switch (backend) {
    case GlBackend::osmesa: return "osmesa";
    case GlBackend::egl: return "egl";
    case GlBackend::automatic: return "automatic";
  }
  return "?";
}

GlBackend parse_gl_backend(std::string_view name) {
  if (name == "osmesa") return GlBackend::osmesa;
  if (name == "egl") return GlBackend::egl;
  if (name == "automatic") return GlBackend::automatic;
  throw std::invalid_argument("unknown GL backend '" + std::string(name) + "' (expected osmesa, egl or automatic)");
}

void check_image_size(int width, int height, const GlLimits* limits) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0)
    throw std::invalid_argument("image size " + size + " is invalid: width and height must be positive");
  if (limits == nullptr) return;
  const int max_w = std::min(limits->max_renderbuffer_size, limits->max_viewport_width);
  const int max_h = std::min(limits->max_renderbuffer_size, limits->max_viewport_height);
  if (width > max_w || height > max_h)
    throw std::invalid_argument("image size " + size + " exceeds this OpenGL context's limit of " +
                                std::to_string(max_w) + "x" + std::to_string(max_h) + " (GL_MAX_RENDERBUFFER_SIZE " +
                                std::to_string(limits->max_renderbuffer_size) + ", GL_MAX_VIEWPORT_DIMS " +
                                std::to_string(limits->max_viewport_width) + "x" +
                                std::to_string(limits->max_viewport_height) + ")");
}

GlContext::GlContext(GlBackend backend, int width, int height) : backend_(backend), width_(width), height_(height) {
  check_image_size(width, height, nullptr);
}

void GlContext::initialise(GlProcLoader loader) {
  const std::string name(to_string(backend_));
  gl_.load(loader, name.c_str());
  GLint value[2] = {0, 0};
  gl_.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, value);
  limits_.max_renderbuffer_size = value[0];
  gl_.GetIntegerv(GL_MAX_VIEWPORT_DIMS, value);
  limits_.max_viewport_width = value[0];
  limits_.max_viewport_height = value[1];
  gl_.GetIntegerv(GL_MAX_SAMPLES, value);
  limits_.max_samples = value[0];
  check_gl_error(gl_, (name + ": reading the context limits").c_str());
  const auto text = [&](GLenum what) {
    const GLubyte* s = gl_.GetString(what);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  description_ = text(GL_RENDERER) + ", " + text(GL_VERSION);
  check_image_size(width_, height_, &limits_);
}

std::unique_ptr<GlContext> make_gl_context(GlBackend backend, int width, int height) {
  check_image_size(width, height, nullptr);
  switch (backend) {
    case GlBackend::osmesa: return make_osmesa_context(width, height);
    case GlBackend::egl: return make_egl_context(width, height);
    case GlBackend::automatic: break;
  }
  std::string egl_reason;
  try {
    return make_egl_context(width, height);
  } catch (const std::runtime_error& e) {
    egl_reason = e.what();
  }
  try {
    return make_osmesa_context(width, height);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("no OpenGL backend is available: " + egl_reason + "; " + e.what());
  }
}

}  // namespace ff::render

#pragma once
// An off-screen OpenGL 3.3 core context on the CPU or a GPU, with no window or display.
//
// Two backends, both Mesa on this project's machines (llvmpipe when there is no GPU):
//   osmesa: OSMesaCreateContextAttribs (Mesa <= 25.0; Mesa 25.1 removed OSMesa).
//   egl:    EGL_MESA_platform_surfaceless (a GPU render node if Mesa finds one, else llvmpipe),
//           else the first device of EGL_EXT_platform_device (e.g. NVIDIA's EGL).
// Neither has a useful default framebuffer: every frame is drawn into an FBO (see
// OffscreenTarget), so a context is bound to no size; width() and height() are the frame size
// the caller asked for, checked against the context's limits at creation.
//
// Threading: a context is used by one thread at a time; call make_current() before any GL call
// on it (FrameRenderer does so in every public method). GL entry points come from the backend's
// own loader (see GlApi), so two contexts of different backends can live in one process.
#include <memory>
#include <string>
#include <string_view>

#include "render/gl_api.hpp"

namespace ff::render {

// `automatic` tries egl first, then osmesa (both are llvmpipe here and equally fast; EGL is the
// path that outlives Mesa 25.1 and reaches a GPU where one exists).
enum class GlBackend { osmesa, egl, automatic };

// "osmesa", "egl" or "automatic"; parse throws std::invalid_argument naming the bad value.
std::string_view to_string(GlBackend backend);
GlBackend parse_gl_backend(std::string_view name);

struct GlLimits {
  int max_renderbuffer_size = 0;  // GL_MAX_RENDERBUFFER_SIZE (pixels)
  int max_viewport_width = 0;     // GL_MAX_VIEWPORT_DIMS
  int max_viewport_height = 0;
  int max_samples = 0;  // GL_MAX_SAMPLES (MSAA)
};

// Throws std::invalid_argument when width or height is not positive, or exceeds the limits
// (the message names the size and the limit). A null `limits` checks positivity only.
void check_image_size(int width, int height, const GlLimits* limits);

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread. Throws std::runtime_error on failure.
  virtual void make_current() = 0;

  int width() const { return width_; }
  int height() const { return height_; }
  GlBackend backend() const { return backend_; }  // osmesa or egl, never automatic
  const GlApi& gl() const { return gl_; }
  const GlLimits& limits() const { return limits_; }
  // "GL_RENDERER, GL_VERSION" of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core
  // Profile) Mesa 22.3.6".
  const std::string& description() const { return description_; }

 protected:
  GlContext(GlBackend backend, int width, int height);
  // For the backends' constructors, with the new context current: loads the entry points,
  // reads the limits and checks the size against them.
  void initialise(GlProcLoader loader);

 private:
  GlBackend backend_;
  int width_, height_;
  GlApi gl_;
  GlLimits limits_;
  std::string description_;
};

// Creates a current context of the given backend for width x height frames.
// Throws std::invalid_argument for a bad size, std::runtime_error naming the backend and the
// reason when it is unavailable (for automatic: both reasons).
std::unique_ptr<GlContext> make_gl_context(GlBackend backend, int width, int height);

// The two backends (osmesa_context.cpp, egl_context.cpp); make_gl_context chooses between them.
std::unique_ptr<GlContext> make_osmesa_context(int width, int height);
std::unique_ptr<GlContext> make_egl_context(int width, int height);

}  // namespace ff::render

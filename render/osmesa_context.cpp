// The OSMesa backend: a core-profile context from OSMesaCreateContextAttribs.
// OSMesa needs a colour buffer to make a context current; ours is a single pixel because every
// frame is drawn into the renderer's FBO, never into OSMesa's buffer.
// GL/glcorearb.h (through gl_context.hpp) must come before GL/osmesa.h: osmesa.h pulls in the
// legacy GL/gl.h, which would otherwise hide glcorearb.h's OpenGL 1.x function pointer types.
#include "render/gl_context.hpp"

#include <GL/osmesa.h>

#include <array>
#include <memory>
#include <stdexcept>

namespace ff::render {
namespace {

struct OsmesaDestroy {
  void operator()(osmesa_context* context) const { OSMesaDestroyContext(context); }
};

GlProc osmesa_loader(const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); }

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(int width, int height) : GlContext(GlBackend::osmesa, width, height) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              0,
                              OSMESA_STENCIL_BITS,
                              0,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_.reset(OSMesaCreateContextAttribs(attributes, nullptr));
    if (!context_)
      throw std::runtime_error("osmesa: OSMesaCreateContextAttribs could not create an OpenGL 3.3 core context");
    make_current();
    initialise(osmesa_loader);
  }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_.get(), pixel_.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw std::runtime_error("osmesa: OSMesaMakeCurrent failed");
  }

 private:
  std::unique_ptr<osmesa_context, OsmesaDestroy> context_;
  std::array<unsigned char, 4> pixel_{};
};

}  // namespace

std::unique_ptr<GlContext> make_osmesa_context(int width, int height) {
  return std::make_unique<OsmesaContext>(width, height);
}

}  // namespace ff::render

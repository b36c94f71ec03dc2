#include "render/gl_api.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace ff::render {

void GlApi::load(GlProcLoader loader, const char* backend_name) {
#define FF_GL_LOAD(type, name)                                   \
  name = reinterpret_cast<type>(loader("gl" #name));             \
  if (name == nullptr)                                           \
    throw std::runtime_error(std::string(backend_name) +         \
                             ": the OpenGL entry point gl" #name \
                             " is not available (an OpenGL 3.3 core context is required)");
  FF_GL_ENTRY_POINTS(FF_GL_LOAD)
#undef FF_GL_LOAD
}

void check_gl_error(const GlApi& gl, const char* what) {
  const GLenum error = gl.GetError();
  if (error == GL_NO_ERROR) return;
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(error));
  throw std::runtime_error(std::string(what) + ": GL error " + code);
}

}  // namespace ff::render

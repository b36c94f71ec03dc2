// The EGL backend: a core-profile context with no surface (EGL_KHR_surfaceless_context) on the
// Mesa surfaceless platform, or on the first EGL device where that platform is missing.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>

#include "render/gl_context.hpp"

namespace ff::render {
namespace {

bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const auto end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

std::string egl_error_text(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
  return std::string("egl: ") + what + " failed (EGL error " + code + ")";
}

template <typename F>
F egl_function(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

// An EGL display is shared by all contexts on it, and eglTerminate would end them all, so the
// display is initialised once per process and terminated when its last context goes.
struct DisplayUse {
  std::mutex mutex;
  EGLDisplay display = EGL_NO_DISPLAY;
  int users = 0;
  std::string platform;
};
DisplayUse& display_use() {
  static DisplayUse use;
  return use;
}

EGLDisplay open_platform_display(std::string& platform) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_platform_base"))
    throw std::runtime_error("egl: EGL_EXT_platform_base is missing, so no surfaceless display can be opened");
  const auto get_display = egl_function<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (has_extension(client, "EGL_MESA_platform_surfaceless")) {
    platform = "surfaceless";
    return get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  }
  if (has_extension(client, "EGL_EXT_platform_device")) {
    const auto query_devices = egl_function<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    EGLDeviceEXT device = nullptr;
    EGLint count = 0;
    if (query_devices != nullptr && query_devices(1, &device, &count) && count > 0) {
      platform = "device";
      return get_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    }
    throw std::runtime_error("egl: EGL_EXT_platform_device lists no device");
  }
  throw std::runtime_error("egl: neither EGL_MESA_platform_surfaceless nor EGL_EXT_platform_device is available");
}

EGLDisplay acquire_display() {
  auto& use = display_use();
  std::lock_guard lock(use.mutex);
  if (use.users == 0) {
    EGLDisplay display = open_platform_display(use.platform);
    if (display == EGL_NO_DISPLAY) throw std::runtime_error(egl_error_text("eglGetPlatformDisplayEXT"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) throw std::runtime_error(egl_error_text("eglInitialize"));
    use.display = display;
  }
  ++use.users;
  return use.display;
}

void release_display() {
  auto& use = display_use();
  std::lock_guard lock(use.mutex);
  if (--use.users == 0) {
    eglTerminate(use.display);
    use.display = EGL_NO_DISPLAY;
  }
}

class EglContext final : public GlContext {
 public:
  EglContext(int width, int height) : GlContext(GlBackend::egl, width, height), display_(acquire_display()) {
    const char* extensions = eglQueryString(display_.get(), EGL_EXTENSIONS);
    if (!has_extension(extensions, "EGL_KHR_surfaceless_context"))
      throw std::runtime_error("egl: the display lacks EGL_KHR_surfaceless_context");
    if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error(egl_error_text("eglBindAPI(EGL_OPENGL_API)"));
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
      const EGLint wanted[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (!eglChooseConfig(display_.get(), wanted, &config, 1, &count) || count == 0)
        throw std::runtime_error("egl: no config supports desktop OpenGL");
    }
    const EGLint attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_.get(), config, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) throw std::runtime_error(egl_error_text("eglCreateContext (OpenGL 3.3 core)"));
    try {
      make_current();
      initialise(loader);
    } catch (...) {
      destroy();
      throw;
    }
  }
  ~EglContext() override { destroy(); }

  void make_current() override {
    if (!eglMakeCurrent(display_.get(), EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw std::runtime_error(egl_error_text("eglMakeCurrent"));
  }

 private:
  // Holds one use of the shared display for the lifetime of the context.
  class DisplayHandle {
   public:
    explicit DisplayHandle(EGLDisplay display) : display_(display) {}
    ~DisplayHandle() { release_display(); }
    DisplayHandle(const DisplayHandle&) = delete;
    DisplayHandle& operator=(const DisplayHandle&) = delete;
    EGLDisplay get() const { return display_; }

   private:
    EGLDisplay display_;
  };

  static GlProc loader(const char* name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); }

  void destroy() {
    if (context_ == EGL_NO_CONTEXT) return;
    if (eglGetCurrentContext() == context_)
      eglMakeCurrent(display_.get(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_.get(), context_);
    context_ = EGL_NO_CONTEXT;
  }

  DisplayHandle display_;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<GlContext> make_egl_context(int width, int height) {
  return std::make_unique<EglContext>(width, height);
}

}  // namespace ff::render

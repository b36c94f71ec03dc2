#include "app/live/live_window.hpp"

#define GLFW_INCLUDE_NONE
#include <EGL/egl.h>
#include <GLFW/glfw3.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace ff {

namespace {

using render::InputEvent;
using render::OverlayKey;

bool key_of(int glfw_key, OverlayKey& key) {
  switch (glfw_key) {
    case GLFW_KEY_TAB: key = OverlayKey::tab; return true;
    case GLFW_KEY_LEFT: key = OverlayKey::left; return true;
    case GLFW_KEY_RIGHT: key = OverlayKey::right; return true;
    case GLFW_KEY_UP: key = OverlayKey::up; return true;
    case GLFW_KEY_DOWN: key = OverlayKey::down; return true;
    case GLFW_KEY_PAGE_UP: key = OverlayKey::page_up; return true;
    case GLFW_KEY_PAGE_DOWN: key = OverlayKey::page_down; return true;
    case GLFW_KEY_HOME: key = OverlayKey::home; return true;
    case GLFW_KEY_END: key = OverlayKey::end; return true;
    case GLFW_KEY_INSERT: key = OverlayKey::insert; return true;
    case GLFW_KEY_DELETE: key = OverlayKey::del; return true;
    case GLFW_KEY_BACKSPACE: key = OverlayKey::backspace; return true;
    case GLFW_KEY_SPACE: key = OverlayKey::space; return true;
    case GLFW_KEY_ENTER: key = OverlayKey::enter; return true;
    case GLFW_KEY_ESCAPE: key = OverlayKey::escape; return true;
    case GLFW_KEY_KP_ENTER: key = OverlayKey::keypad_enter; return true;
    case GLFW_KEY_A: key = OverlayKey::a; return true;
    case GLFW_KEY_C: key = OverlayKey::c; return true;
    case GLFW_KEY_V: key = OverlayKey::v; return true;
    case GLFW_KEY_X: key = OverlayKey::x; return true;
    case GLFW_KEY_Y: key = OverlayKey::y; return true;
    case GLFW_KEY_Z: key = OverlayKey::z; return true;
    case GLFW_KEY_LEFT_CONTROL:
    case GLFW_KEY_RIGHT_CONTROL: key = OverlayKey::ctrl; return true;
    case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT: key = OverlayKey::shift; return true;
    case GLFW_KEY_LEFT_ALT:
    case GLFW_KEY_RIGHT_ALT: key = OverlayKey::alt; return true;
    case GLFW_KEY_LEFT_SUPER:
    case GLFW_KEY_RIGHT_SUPER: key = OverlayKey::super; return true;
    default: return false;
  }
}

std::string utf8_of(unsigned cp) {
  std::string s;
  if (cp < 0x80) s += static_cast<char>(cp);
  else if (cp < 0x800) s += {static_cast<char>(0xc0 | (cp >> 6)), static_cast<char>(0x80 | (cp & 0x3f))};
  else if (cp < 0x10000)
    s += {static_cast<char>(0xe0 | (cp >> 12)), static_cast<char>(0x80 | ((cp >> 6) & 0x3f)),
          static_cast<char>(0x80 | (cp & 0x3f))};
  else
    s += {static_cast<char>(0xf0 | (cp >> 18)), static_cast<char>(0x80 | ((cp >> 12) & 0x3f)),
          static_cast<char>(0x80 | ((cp >> 6) & 0x3f)), static_cast<char>(0x80 | (cp & 0x3f))};
  return s;
}

// libglvnd lets a thread have one current context of one API (EGL or GLX) at a time: the
// off-screen EGL context is released before the window's GLX context is made current (the
// renderer makes its own context current again in each of its calls).
void release_egl_context() {
  if (eglGetCurrentContext() != EGL_NO_CONTEXT)
    eglMakeCurrent(eglGetCurrentDisplay(), EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

// Legacy GL 1.x entry points of the window's context.
using GlViewport = void (*)(int, int, int, int);
using GlRasterPos2f = void (*)(float, float);
using GlPixelZoom = void (*)(float, float);
using GlDrawPixels = void (*)(int, int, unsigned, unsigned, const void*);

}  // namespace

struct LiveWindow::Impl {
  GLFWwindow* window = nullptr;
  int width_px, height_px;
  LiveInbox& inbox;
  GlViewport viewport = nullptr;
  GlRasterPos2f raster_pos = nullptr;
  GlPixelZoom pixel_zoom = nullptr;
  GlDrawPixels draw_pixels = nullptr;

  Impl(int w, int h, LiveInbox& i) : width_px(w), height_px(h), inbox(i) {}
  static Impl& of(GLFWwindow* w) { return *static_cast<Impl*>(glfwGetWindowUserPointer(w)); }
  void send(InputEvent e) {
    std::vector<InputEvent> one;
    one.push_back(std::move(e));
    inbox.push(std::move(one));  // a full inbox drops the event, as the server answers 503
  }
};

LiveWindow::LiveWindow(int width_px, int height_px, LiveInbox& inbox)
    : impl_(std::make_unique<Impl>(width_px, height_px, inbox)) {
  if (!glfwInit())
    throw std::runtime_error("--window: no display (GLFW cannot start; DISPLAY or WAYLAND_DISPLAY unset?)");
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  release_egl_context();  // glfwCreateWindow makes the new context current
  impl_->window = glfwCreateWindow(width_px, height_px, "formflight live", nullptr, nullptr);
  if (!impl_->window) {
    glfwTerminate();
    throw std::runtime_error("--window: GLFW cannot open a " + std::to_string(width_px) + "x" +
                             std::to_string(height_px) + " window");
  }
  glfwMakeContextCurrent(impl_->window);
  glfwSwapInterval(0);  // the session paces itself
  impl_->viewport = reinterpret_cast<GlViewport>(glfwGetProcAddress("glViewport"));
  impl_->raster_pos = reinterpret_cast<GlRasterPos2f>(glfwGetProcAddress("glRasterPos2f"));
  impl_->pixel_zoom = reinterpret_cast<GlPixelZoom>(glfwGetProcAddress("glPixelZoom"));
  impl_->draw_pixels = reinterpret_cast<GlDrawPixels>(glfwGetProcAddress("glDrawPixels"));
  if (!impl_->viewport || !impl_->raster_pos || !impl_->pixel_zoom || !impl_->draw_pixels) {
    glfwDestroyWindow(impl_->window);
    glfwTerminate();
    throw std::runtime_error("--window: the window's GL context lacks glDrawPixels");
  }
  glfwMakeContextCurrent(nullptr);
  glfwSetWindowUserPointer(impl_->window, impl_.get());
  glfwSetCursorPosCallback(impl_->window, [](GLFWwindow* w, double x, double y) {
    Impl& m = Impl::of(w);
    int ww = 0, wh = 0;
    glfwGetWindowSize(w, &ww, &wh);
    const double sx = ww > 0 ? static_cast<double>(m.width_px) / ww : 1.0,
                 sy = wh > 0 ? static_cast<double>(m.height_px) / wh : 1.0;
    m.send(InputEvent::move(static_cast<float>(x * sx), static_cast<float>(y * sy)));
  });
  glfwSetMouseButtonCallback(impl_->window, [](GLFWwindow* w, int button, int action, int) {
    if (button > 2 || action == GLFW_REPEAT) return;
    const auto b = button == GLFW_MOUSE_BUTTON_LEFT    ? render::MouseButton::left
                   : button == GLFW_MOUSE_BUTTON_RIGHT ? render::MouseButton::right
                                                       : render::MouseButton::middle;
    Impl::of(w).send(action == GLFW_PRESS ? InputEvent::press(b) : InputEvent::release(b));
  });
  glfwSetScrollCallback(impl_->window, [](GLFWwindow* w, double dx, double dy) {
    Impl::of(w).send(InputEvent::wheel(static_cast<float>(dy), static_cast<float>(dx)));
  });
  glfwSetKeyCallback(impl_->window, [](GLFWwindow* w, int glfw_key, int, int action, int) {
    OverlayKey key;
    if (action == GLFW_REPEAT || !key_of(glfw_key, key)) return;
    Impl::of(w).send(action == GLFW_PRESS ? InputEvent::key_down(key) : InputEvent::key_up(key));
  });
  glfwSetCharCallback(impl_->window, [](GLFWwindow* w, unsigned cp) {
    if (cp < 0x20 || cp == '"' || cp == '\\' || (cp >= 0x7f && cp < 0xa0) || cp > 0x10ffff ||
        (cp >= 0xd800 && cp <= 0xdfff))
      return;
    Impl::of(w).send(InputEvent::typed(utf8_of(cp)));
  });
}

LiveWindow::~LiveWindow() {
  glfwDestroyWindow(impl_->window);
  glfwTerminate();
}

bool LiveWindow::show(const LiveFrame& frame) {
  Impl& m = *impl_;
  release_egl_context();
  glfwMakeContextCurrent(m.window);
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(m.window, &fw, &fh);
  m.viewport(0, 0, fw, fh);
  m.raster_pos(-1.0f, 1.0f);
  m.pixel_zoom(static_cast<float>(fw) / static_cast<float>(frame.width_px),
               -static_cast<float>(fh) / static_cast<float>(frame.height_px));
  m.draw_pixels(frame.width_px, frame.height_px, 0x1908 /* GL_RGBA */, 0x1401 /* GL_UNSIGNED_BYTE */,
                frame.rgba.data());
  glfwSwapBuffers(m.window);
  glfwMakeContextCurrent(nullptr);
  glfwPollEvents();
  return !glfwWindowShouldClose(m.window);
}

}  // namespace ff

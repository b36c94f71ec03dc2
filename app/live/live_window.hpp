#pragma once
// `formflight live --window`: the live session in a desktop window (GLFW) where a display exists.
// The frames are still drawn off screen by the session (the same renderer, overlay and recording);
// the window shows each one (glDrawPixels in the window's own legacy GL context, entry points from
// glfwGetProcAddress so they cannot clash with the off-screen backend's) and turns the window's
// pointer, button, wheel, key and character input into the same events as the browser sends, in
// frame pixels, into the session's inbox.
#include <memory>

#include "app/live/live_frames.hpp"
#include "app/live/live_server.hpp"

namespace ff {

class LiveWindow {
 public:
  // Opens a width x height window. Throws std::runtime_error when there is no display or GLFW
  // cannot make a window.
  LiveWindow(int width_px, int height_px, LiveInbox& inbox);
  ~LiveWindow();
  LiveWindow(const LiveWindow&) = delete;
  LiveWindow& operator=(const LiveWindow&) = delete;

  // Shows `frame`, then polls the window's input. False once the person closed the window.
  bool show(const LiveFrame& frame);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ff

#pragma once
// Input for the overlay as a person makes it: pointer moves, button presses and releases, wheel
// turns, keys and typed text, in order, in frame pixels (top-down, as the frames and ImGui).
//
// Dear ImGui 1.86 samples its input once per frame (io.MousePos, io.MouseDown[], io.KeysDown[]),
// so a press and a release in the same frame would be lost, a move after a press would move the
// press, and a move before a release would never reach the widget being dragged. InputQueue
// hands the events to the frames in order, in the spirit of ImGui 1.87's trickling input queue:
// a frame takes events until the next one is
//   - a second transition (press or release) of a button or key that already changed this frame,
//   - a pointer move after a button transition of this frame, or
//   - a button transition after a pointer move of this frame,
// so pointer moves and button changes reach ImGui in separate frames (several moves in one frame
// count as the last), and any sequence of events, fed at once or frame by frame, reaches ImGui as
// it was made; the same sequence always gives the same frames.
#include <cstddef>
#include <deque>
#include <string>
#include <vector>

namespace ff::render {

enum class MouseButton { left = 0, right = 1, middle = 2 };

// The keys ImGui 1.86 knows by name (its ImGuiKey_ list) and the modifiers.
enum class OverlayKey {
  tab,
  left,
  right,
  up,
  down,
  page_up,
  page_down,
  home,
  end,
  insert,
  del,
  backspace,
  space,
  enter,
  escape,
  keypad_enter,
  a,
  c,
  v,
  x,
  y,
  z,
  ctrl,
  shift,
  alt,
  super,
};

struct InputEvent {
  enum class Kind { mouse_move, mouse_button, mouse_wheel, key, text };
  Kind kind = Kind::mouse_move;
  float x = 0.0f, y = 0.0f;  // mouse_move: the pointer (pixels); mouse_wheel: x horizontal, y vertical (notches, + =
                             // away from the person / right)
  MouseButton button = MouseButton::left;  // mouse_button
  OverlayKey key = OverlayKey::tab;        // key
  bool down = false;                       // mouse_button, key: pressed (true) or released
  std::string text;                        // text: UTF-8

  static InputEvent move(float x_px, float y_px) { return {Kind::mouse_move, x_px, y_px, {}, {}, false, {}}; }
  static InputEvent press(MouseButton b) { return {Kind::mouse_button, 0, 0, b, {}, true, {}}; }
  static InputEvent release(MouseButton b) { return {Kind::mouse_button, 0, 0, b, {}, false, {}}; }
  static InputEvent wheel(float vertical, float horizontal = 0.0f) {
    return {Kind::mouse_wheel, horizontal, vertical, {}, {}, false, {}};
  }
  static InputEvent key_down(OverlayKey k) { return {Kind::key, 0, 0, {}, k, true, {}}; }
  static InputEvent key_up(OverlayKey k) { return {Kind::key, 0, 0, {}, k, false, {}}; }
  static InputEvent typed(std::string utf8) { return {Kind::text, 0, 0, {}, {}, false, std::move(utf8)}; }
};

class InputQueue {
 public:
  void push(InputEvent event) { pending_.push_back(std::move(event)); }
  // Removes and returns the events of the next frame (see the header comment); empty when
  // nothing is pending.
  std::vector<InputEvent> take_frame();
  std::size_t pending() const { return pending_.size(); }

 private:
  std::deque<InputEvent> pending_;
};

}  // namespace ff::render

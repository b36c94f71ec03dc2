#pragma once
// The Dear ImGui overlay of a frame: what the simulation is doing and the controls that change it.
//   - Status (top right of the area, set_area: the 3D view): the date (TT), the simulated time in tu and days, the
//   time-scale, the
//     live diagnostics of every pair (theta, etilde, Delta in km) and a strip chart of theta(t)
//     over the last frames, with the extremes of the samples between them (add_sample), one line
//     per pair in the colour of its second satellite.
//   - Parameters (bottom left of the area), for a single-term law epsilon Delta^n: "Epsilon" (|epsilon| on a
//     log scale over 1e-9..1e-3, sign kept, four significant digits, the value shown is the value
//     applied), "Power n" (-3..3 in quarter steps, or typed after Ctrl+click; n = 0, which exerts
//     no force, is refused; disabled under the mean_direction coupling, which admits n = 1 only);
//     other laws are listed read-only. Then a collapsing header "Thrusters" with a checkbox
//     "Satellite k" per satellite, "Gravity" (point / J2 / harmonics, the last only when the
//     set-up has a field file), "Time-scale" (log scale over 1..1e8), and a collapsing header
//     "View", closed at first, with a checkbox per layer ("View/Orbit rings", "View/Night
//     lights", "View/Stars", "View/Labels", "View/Links", "View/Ground tracks",
//     "View/Cross-track": render/render_settings.hpp's view_switches()).
//   - Chapter (top centre, only when set_chapter gave one): a replay's chapter caption.
// Text is DejaVu Sans at 15 px per 720 frame lines (at least 10 px); a missing or unreadable font
// falls back to ImGui's built-in font with a warning.
//
// Use, as FrameRenderer: push() every snapshot that should feed the strip chart (in time order);
// per frame, feed the person's input (queued, see InputQueue), FrameRenderer::draw(), then
// draw(renderer.framebuffer()), then FrameRenderer::read_rgba(). draw() returns the parameter
// changes made in that frame, for SnapshotProducer::submit_asap. Sliders report once,
// when released (so a drag restarts the integrator once); checkboxes and the combo report at once.
// The controls show the parameters in force from the snapshots, and a person's edit until the
// snapshots catch up with it.
//
// Determinism: ImGui's clock advances by exactly 1 / frames_per_second per draw() (never the wall
// clock), nothing is saved (no imgui.ini), and the windows have fixed places, so the same
// snapshots and input give the same pixels.
//
// Keyboard: keys and typed text reach ImGui as from a keyboard; Ctrl+click on "Power n",
// "Epsilon" or "Time-scale" opens a text field where the value can be typed (Enter applies it,
// Escape cancels). A typed epsilon keeps its sign (-2e-6 is the attractive law) and may lie
// outside the slider's range; 0 is refused, as is a time-scale <= 0.
//
// Threading: ImGui's current context is a process-wide global; use overlays from one thread at a
// time. draw() and the destructor make the GL context current.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "render/gl_context.hpp"
#include "render/overlay_input.hpp"
#include "render/pixel_rect.hpp"
#include "render/render_settings.hpp"
#include "render/widget_rects.hpp"
#include "sim/parameter_change.hpp"
#include "sim/snapshot.hpp"

namespace ff::render {

struct OverlaySettings {
  int width_px = 1280;  // the frame size (the renderer's)
  int height_px = 720;
  double frames_per_second = 30.0;  // > 0; ImGui's time step per frame is its inverse
  double time_scale = 1.0;          // > 0; initial "Time-scale" (simulated seconds per second)
  std::size_t chart_samples = 600;  // >= 2; snapshots of theta(t) in the strip chart
};

class Overlay {
 public:
  // `context` must outlive the overlay. Reads assets.shader_dir (imgui.vert, imgui.frag; a
  // missing or broken file throws std::runtime_error) and assets.font. Throws
  // std::invalid_argument for settings out of range or a size the context cannot render.
  Overlay(GlContext& context, const OverlaySettings& settings, const RenderAssets& assets);
  ~Overlay();
  Overlay(const Overlay&) = delete;
  Overlay& operator=(const Overlay&) = delete;

  // Input for the coming frames, in frame pixels (top-down), applied before each frame's
  // ImGui::NewFrame by InputQueue's rule (at most one transition per button or key per frame).
  void feed(const InputEvent& event);
  void mouse_move(float x_px, float y_px) { feed(InputEvent::move(x_px, y_px)); }
  void mouse_press(MouseButton button = MouseButton::left) { feed(InputEvent::press(button)); }
  void mouse_release(MouseButton button = MouseButton::left) { feed(InputEvent::release(button)); }
  void mouse_wheel(float vertical, float horizontal = 0.0f) { feed(InputEvent::wheel(vertical, horizontal)); }
  void key_press(OverlayKey key) { feed(InputEvent::key_down(key)); }
  void key_release(OverlayKey key) { feed(InputEvent::key_up(key)); }
  void type_text(std::string utf8) { feed(InputEvent::typed(std::move(utf8))); }
  std::size_t pending_input() const;

  // Makes `snapshot` the current one and adds its theta to the strip chart (a snapshot earlier
  // than the previous one restarts the chart). Requires pairs.size() == r.size() - 1 >= 0 and
  // has_thruster.size() == r.size() or 0 (every satellite on), else std::invalid_argument.
  void push(const Snapshot& snapshot);
  // A simulation sample between frames (a trail state): the strip chart shows the extremes of
  // theta between frames as well as at them (render/theta_history.hpp).
  void add_sample(const Snapshot& snapshot);
  // Builds the overlay of the current snapshot and draws it into `framebuffer`
  // (FrameRenderer::framebuffer(), after FrameRenderer::draw()). Returns the parameter changes the
  // person made in this frame; nullopt when there are none. Throws std::logic_error before the
  // first push().
  std::optional<ParameterChange> draw(unsigned framebuffer);

  // Where the widgets were in the last draw() (WidgetRects' paths: the windows "Status" and
  // "Parameters", and "Epsilon", "Power n", "Thrusters", "Thrusters/Satellite 1", "Gravity",
  // "Gravity/J2" while the combo is open, "Time-scale", ...).
  std::optional<WidgetRect> widget_rect(std::string_view path) const;
  std::vector<std::string> widget_paths() const;

  // The "Time-scale" control (simulated seconds per second). Display only in `render`, whose
  // frames advance by --time-per-frame.
  double time_scale() const;
  // Sets the "Time-scale" control (> 0 and finite, else std::invalid_argument), as a replay's
  // `set time-scale` does; the slider shows it from the next draw().
  void set_time_scale(double seconds_per_second);
  // The columns of the frame the windows keep to, from the next draw() on: FrameRenderer::view_rect(),
  // so that in the split layout no window covers the Hill panel. The whole frame until set, and
  // whenever the columns are narrower than two windows of 14 em (a 320x180 split frame). Only its
  // x and width count (the windows keep to the frame's top and bottom). `hill_panel`
  // (FrameRenderer::hill_panel_rect()), when it lies in those columns (the inset layout), is kept
  // clear by the Status window, which then leaves out its strip chart and then its theory line
  // where they would not fit above it. Throws std::invalid_argument for columns outside the frame.
  void set_area(const PixelRect& area, const PixelRect& hill_panel = {});
  // The view's layers the "View" checkboxes show (the caller's RenderSettings), from the next draw().
  void set_view_layers(const ViewLayers& layers);
  // The layers as the person set them with a "View" checkbox in the last draw(); nullopt when no
  // checkbox was clicked. The caller applies them (FrameRenderer::set_view) from the next frame;
  // the checkboxes show them at once.
  std::optional<ViewLayers> view_change() const;
  // A caption shown centred at the top of the frame (window "Chapter") from the next draw() on;
  // empty hides it. Long captions wrap.
  void set_chapter(std::string caption);
  const std::string& chapter() const;
  float font_px() const;
  // Why a fallback is in use (the font); empty when all assets loaded.
  const std::vector<std::string>& warnings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ff::render

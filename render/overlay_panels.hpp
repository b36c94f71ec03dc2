#pragma once
// The overlay's two windows (see overlay.hpp), built with Dear ImGui between NewFrame() and
// Render(). Used by Overlay only.
#include <array>
#include <string>
#include <vector>

#include "render/render_settings.hpp"
#include "render/theta_history.hpp"
#include "render/widget_rects.hpp"
#include "sim/parameter_change.hpp"
#include "sim/snapshot.hpp"

namespace ff::render {

// Labels that need glyphs beyond ASCII, and their ASCII spellings for ImGui's built-in font.
struct OverlaySymbols {
  const char* theta;
  const char* etilde;
  const char* delta;
  const char* degree;
  const char* times;
  static OverlaySymbols unicode();
  static OverlaySymbols ascii();
};

// What the parameter controls show: the parameters in force, or a person's edit until the
// snapshots catch up with it.
struct OverlayControls {
  bool single_term = false;        // the law is c Delta^n, so "Epsilon" (and maybe "Power n") are editable
  bool power_editable = false;     // single term and a coupling that admits any power (pairwise)
  double epsilon = 0.0;            // |c|
  double epsilon_sign = 1.0;       // the sign of c, which edits keep
  double power = 1.0;              // n
  double power_before_edit = 1.0;  // n when the "Power n" slider was grabbed (n = 0 reverts to it)
  std::vector<PowerTerm> terms;    // the law in force, listed when it is not a single term
  std::vector<bool> thrusters;     // per satellite
  GravityKind gravity = GravityKind::j2;
  bool harmonics_available = false;
  double time_scale = 1.0;      // simulated seconds per second (UI state only)
  ViewLayers layers;            // the view's layers (Overlay::set_view_layers; the "View" checkboxes)
  bool layers_changed = false;  // set by parameter_window when a "View" checkbox was clicked
  bool header_toggled = false;  // set by parameter_window when a collapsing header opened or closed
  // The text typed into a log slider's Ctrl+click field (one field is open at a time).
  std::array<char, 48> typed_text{};
};

// The parameters in force of a snapshot (an empty has_thruster means every satellite has one).
struct ParametersInForce {
  std::vector<PowerTerm> terms;
  std::vector<bool> thrusters;
  ThrustCoupling coupling = ThrustCoupling::mean_direction;
  GravityKind gravity = GravityKind::j2;
  bool harmonics_available = false;

  static ParametersInForce of(const Snapshot& snapshot);
  bool operator==(const ParametersInForce& other) const;
};

// Sets the controls (all but the time-scale) to show `parameters`.
void show_parameters(const ParametersInForce& parameters, OverlayControls& controls);

struct OverlayLayout {
  float frame_width_px = 0, frame_height_px = 0;
  // The part of the frame the windows keep to (the 3D view: in the split layout the left half, so
  // that no window covers the Hill panel).
  float area_x_px = 0, area_width_px = 0;
  // The Status window's height at most (the room above an inset Hill panel); FLT_MAX: no limit.
  float status_max_height_px = 0;
  float font_px = 0;         // text height
  float margin_px = 0;       // between the windows and the frame's edges
  float panel_width_px = 0;  // width of both windows
};

// The status window in the top right corner; `history` already holds `snapshot`. Records the
// window as "Status" in `rects`. Within layout.status_max_height_px it leaves out the strip chart,
// then the theory's line, where they would not fit.
void status_window(const Snapshot& snapshot, const ThetaHistory& history, const OverlayControls& controls,
                   const OverlaySymbols& symbols, const OverlayLayout& layout, WidgetRects& rects);

// The parameter window in the bottom left corner. Edits `controls`, records the window
// ("Parameters") and its widgets' places in `rects` and returns the parameter changes made in this
// frame (empty when none). A "View" checkbox edits controls.layers and sets
// controls.layers_changed.
ParameterChange parameter_window(OverlayControls& controls, const OverlaySymbols& symbols, const OverlayLayout& layout,
                                 WidgetRects& rects);

}  // namespace ff::render

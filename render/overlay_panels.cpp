#include "render/overlay_panels.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // TempInputText: the Ctrl+click field of the log sliders

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "render/palette.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/units.hpp"

namespace ff::render {

namespace {

// Fixed places and sizes (from the contents), nothing saved: the same input gives the same frames.
constexpr ImGuiWindowFlags kFixedWindow = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize |
                                          ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav;

// Slider ranges. Epsilon: decades around the paper's 1e-6 (GM_E / R_E^2); the time-scale from real
// time to 1e8 simulated seconds per second; powers n of the paper's section on power laws, in
// quarter steps.
constexpr double kEpsilonLog10Min = -9.0, kEpsilonLog10Max = -3.0;
constexpr double kTimeScaleLog10Min = 0.0, kTimeScaleLog10Max = 8.0;
constexpr double kPowerMin = -3.0, kPowerMax = 3.0;

ImU32 colour_of_satellite(std::size_t k) {
  const Rgb8 c = satellite_colour(k);
  return IM_COL32(c.r, c.g, c.b, 255);
}

// x with the four significant digits the sliders show, read back, so that the value applied is
// the value shown.
double as_shown(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", x);
  return std::strtod(text, nullptr);
}

// The smallest 1, 2 or 5 x 10^k >= x (x > 0).
float round_up_125(float x) {
  const float decade = std::pow(10.0f, std::floor(std::log10(x)));
  for (float m : {1.0f, 2.0f, 5.0f, 10.0f})
    if (m * decade >= x) return m * decade;
  return 10.0f * decade;
}

WidgetRect last_item_rect() {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  return {a.x, a.y, b.x, b.y, a.x, b.x};
}

// ImGui 1.86's slider geometry (SliderBehaviorT): a floating-point slider's grab is
// style.GrabMinSize wide and stays 2 px inside the frame, and its centre spans the value range.
WidgetRect last_slider_rect() {
  WidgetRect r = last_item_rect();
  constexpr float grab_padding_px = 2.0f;
  const float grab_px = std::min(ImGui::GetStyle().GrabMinSize, r.x_max - r.x_min - 2.0f * grab_padding_px);
  r.track_x_min = r.x_min + grab_padding_px + 0.5f * grab_px;
  r.track_x_max = r.x_max - grab_padding_px - 0.5f * grab_px;
  return r;
}

// The current window's rectangle (as laid out in this frame: auto-sized windows take the size
// their contents had in the previous frame).
void record_window(const char* name, WidgetRects& rects) {
  const ImVec2 p = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  rects.record(name, {p.x, p.y, p.x + size.x, p.y + size.y, p.x, p.x + size.x});
}

// A row of the parameter window: the label on the left, then the widget up to the right edge.
void row(const char* label, float label_width_px) {
  ImGui::AlignTextToFramePadding();
  ImGui::TextUnformatted(label);
  ImGui::SameLine(label_width_px);
  ImGui::SetNextItemWidth(-FLT_MIN);
}

enum class SliderEdit { none, moved, typing, typed };

// A slider over log10(value) in [log10_min, log10_max] that shows `shown` (the value itself).
// Returns moved when the person dragged it (with `value` set to the new value as shown), typing
// while a text field opened by Ctrl+click holds it, and typed when Enter applied that field:
// `value` is then the typed number as shown (four significant digits), any accepts() admits,
// inside or outside the slider's range. Escape, or a number accepts() refuses, leaves the value
// as it was. The field is ImGui's own Ctrl+click field (TempInputText, as SliderScalar opens it)
// over our text: ImGui 1.86's logarithmic slider cannot serve, as with a "%.3e" format it takes a
// "logarithmic zero" of 10, which breaks a range of 1e-9..1e-3, and this slider shows a literal.
template <class Accepts>
SliderEdit log_slider(const char* id, double& value, double log10_min, double log10_max, const std::string& shown,
                      std::array<char, 48>& typed, Accepts accepts) {
  ImGuiWindow* window = ImGui::GetCurrentWindow();
  const ImGuiID slider_id = window->GetID(id);
  constexpr ImGuiInputTextFlags kTypedFlags =
      ImGuiInputTextFlags_CharsScientific | ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll;
  const auto entered = [&] {
    char* end = nullptr;
    const double x = std::strtod(typed.data(), &end);
    // Refused: as if the field were still open (it closes; nothing is applied).
    if (end == typed.data() || *end != '\0' || !std::isfinite(x) || !accepts(x)) return SliderEdit::typing;
    value = as_shown(x);
    return SliderEdit::typed;
  };
  if (ImGui::TempInputIsActive(slider_id)) {
    // The field in the slider's place (the bounding box SliderScalar gives an unlabelled slider).
    const ImVec2 at = window->DC.CursorPos;
    const ImRect box(at, ImVec2(at.x + ImGui::CalcItemWidth(), at.y + ImGui::GetFrameHeight()));
    ImGui::ItemSize(box, ImGui::GetStyle().FramePadding.y);
    if (!ImGui::ItemAdd(box, slider_id, &box)) return SliderEdit::typing;
    if (ImGui::TempInputText(box, slider_id, id, typed.data(), static_cast<int>(typed.size()), kTypedFlags))
      return entered();
    return SliderEdit::typing;
  }
  double x = std::clamp(value > 0.0 ? std::log10(value) : log10_min, log10_min, log10_max);
  // `shown` is the slider's format string: a literal (it has no '%'), so ImGui prints it as is.
  const bool moved = ImGui::SliderScalar(id, ImGuiDataType_Double, &x, &log10_min, &log10_max, shown.c_str(),
                                         ImGuiSliderFlags_NoInput);
  if (ImGui::IsItemActivated() && ImGui::GetIO().KeyCtrl) {
    // Ctrl+click: the field opens at once, as ImGui's own does, holding the number shown; the
    // press moves nothing.
    const std::string number = shown.substr(0, shown.find_first_not_of("0123456789.eE+-"));  // "x" dropped
    std::snprintf(typed.data(), typed.size(), "%s", number.c_str());
    const ImRect box(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
    ImGui::TempInputText(box, slider_id, id, typed.data(), static_cast<int>(typed.size()), kTypedFlags);
    return SliderEdit::typing;
  }
  if (!moved) return SliderEdit::none;
  value = as_shown(std::pow(10.0, x));
  return SliderEdit::moved;
}

// The collapsing header "View" (closed at first, so that the window stays small) with a checkbox
// per layer in two columns. "Orbit rings" is ticked for auto and on; a click makes it off, or on.
void view_section(OverlayControls& controls, WidgetRects& rects) {
  const bool open = ImGui::CollapsingHeader("View");
  controls.header_toggled |= ImGui::IsItemToggledOpen();
  rects.record("View", last_item_rect());
  if (!open) return;
  rects.push("View");
  int column = 0;
  const auto checkbox = [&](const char* label, bool& on) {
    if (column++ % 2 == 1) ImGui::SameLine(0.5f * ImGui::GetContentRegionMax().x);
    const bool clicked = ImGui::Checkbox(label, &on);
    rects.record(label, last_item_rect());
    controls.layers_changed |= clicked;
    return clicked;
  };
  bool rings = controls.layers.orbit_rings != OrbitRings::off;
  if (checkbox("Orbit rings", rings)) controls.layers.orbit_rings = rings ? OrbitRings::on : OrbitRings::off;
  for (const ViewSwitch& s : view_switches()) checkbox(s.label, controls.layers.*s.layer);
  rects.pop();
}

std::string format(const char* fmt, double x) {
  char text[64];
  std::snprintf(text, sizeof text, fmt, x);
  return text;
}

std::string law_text(const std::vector<PowerTerm>& terms, const OverlaySymbols& symbols) {
  if (terms.empty()) return "off";
  std::string out;
  for (std::size_t k = 0; k < terms.size(); ++k)
    out += (k ? " + " : "") + format("%.3g ", terms[k].coefficient) + symbols.delta + format("^%g", terms[k].power);
  return out;
}

}  // namespace

OverlaySymbols OverlaySymbols::unicode() { return {"\u03b8", "\u1ebd", "\u0394", "\u00b0", "\u00d7"}; }
OverlaySymbols OverlaySymbols::ascii() { return {"theta", "e~", "Delta", "deg", "x"}; }

ParametersInForce ParametersInForce::of(const Snapshot& snapshot) {
  ParametersInForce p{snapshot.thrust_terms, snapshot.has_thruster, snapshot.thrust_coupling, snapshot.gravity,
                      snapshot.harmonics_available};
  if (p.thrusters.empty()) p.thrusters.assign(snapshot.r.size(), true);
  return p;
}

bool ParametersInForce::operator==(const ParametersInForce& o) const {
  const auto same_term = [](const PowerTerm& a, const PowerTerm& b) {
    return a.power == b.power && a.coefficient == b.coefficient;
  };
  return std::equal(terms.begin(), terms.end(), o.terms.begin(), o.terms.end(), same_term) &&
         thrusters == o.thrusters && coupling == o.coupling && gravity == o.gravity &&
         harmonics_available == o.harmonics_available;
}

void show_parameters(const ParametersInForce& parameters, OverlayControls& controls) {
  controls.terms = parameters.terms;
  controls.single_term = parameters.terms.size() == 1;
  controls.power_editable = controls.single_term && parameters.coupling == ThrustCoupling::pairwise;
  if (controls.single_term) {
    const PowerTerm& term = parameters.terms.front();
    controls.epsilon = std::fabs(term.coefficient);
    controls.epsilon_sign = term.coefficient < 0.0 ? -1.0 : 1.0;
    controls.power = controls.power_before_edit = term.power;
  }
  controls.thrusters = parameters.thrusters;
  controls.gravity = parameters.gravity;
  controls.harmonics_available = parameters.harmonics_available;
}

void status_window(const Snapshot& snapshot, const ThetaHistory& history, const OverlayControls& controls,
                   const OverlaySymbols& symbols, const OverlayLayout& layout, WidgetRects& rects) {
  ImGui::SetNextWindowPos(ImVec2(layout.area_x_px + layout.area_width_px - layout.margin_px, layout.margin_px),
                          ImGuiCond_Always, ImVec2(1, 0));
  ImGui::SetNextWindowSizeConstraints(ImVec2(layout.panel_width_px, 0),
                                      ImVec2(layout.panel_width_px, layout.status_max_height_px));
  ImGui::Begin("Status", nullptr, kFixedWindow | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoInputs);
  record_window("Status", rects);

  ImGui::Text("%s TT", format_epoch(epoch_plus_tu(snapshot.epoch, snapshot.t_tu), 0).c_str());
  ImGui::Text("t = %.2f tu = %.3f d", snapshot.t_tu, units::tu_to_days(snapshot.t_tu));
  if (history.paused()) {
    // A pause: the time stands still whatever the time-scale says.
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "paused (time-scale %.3g%s)", controls.time_scale,
                       symbols.times);
  } else {
    ImGui::Text("time-scale %.3g%s", controls.time_scale, symbols.times);
  }

  const std::string theta_header = std::string(symbols.theta) + " (" + symbols.degree + ")";
  const std::string delta_header = std::string(symbols.delta) + " (km)";
  if (!snapshot.pairs.empty() && ImGui::BeginTable("pairs", 4, ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("pair");
    ImGui::TableSetupColumn(theta_header.c_str());
    ImGui::TableSetupColumn(symbols.etilde);
    ImGui::TableSetupColumn(delta_header.c_str());
    ImGui::TableHeadersRow();
    for (std::size_t p = 0; p < snapshot.pairs.size(); ++p) {
      const PairDiagnostics& d = snapshot.pairs[p];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::PushStyleColor(ImGuiCol_Text, colour_of_satellite(p + 1));
      ImGui::Text("1-%zu", p + 2);
      ImGui::PopStyleColor();
      ImGui::TableNextColumn();
      ImGui::Text("%+.3f", d.theta_rad / units::deg);
      ImGui::TableNextColumn();
      ImGui::Text("%.3e", d.etilde);
      ImGui::TableNextColumn();
      ImGui::Text("%.2f", units::re_to_km(d.distance));
    }
    ImGui::EndTable();
  }
  // What still fits above an inset Hill panel: the chart goes first, then the theory's line.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float room = layout.status_max_height_px - ImGui::GetCursorPosY() - style.WindowPadding.y;
  const float line_px = ImGui::GetTextLineHeightWithSpacing();
  const float chart_px = 4.5f * layout.font_px;
  const bool chart_fits = room >= line_px + chart_px + style.ItemSpacing.y + line_px;
  if (!snapshot.pairs.empty() && room >= line_px) {
    // The averaged theory's theta period for the parameters in force, or in a few words why the
    // theory does not apply (its validity flag, docs/THEORY.md).
    if (snapshot.theory.valid) {
      ImGui::Text("theory: %s period %.4g tu", symbols.theta, snapshot.theory.theta_period_tu);
    } else if (!snapshot.theory.flag.empty()) {  // empty: not computed (a snapshot made by hand)
      ImGui::TextDisabled("theory: no %s period (%s)", symbols.theta, snapshot.theory.flag.c_str());
    }
  }

  // The strip chart: every pair's theta on the same symmetric scale, drawn as stacked PlotLines
  // over one frame (the later ones with a transparent background), with the zero line.
  if (chart_fits && history.size() >= 2 && history.pairs() > 0) {  // one satellite: no pair, no chart
    const float range_deg = round_up_125(std::max(history.max_abs_deg(), 1e-3f));
    const ImVec2 at = ImGui::GetCursorScreenPos();
    const ImVec2 size(ImGui::GetContentRegionAvail().x, chart_px);
    for (std::size_t p = 0; p < history.pairs(); ++p) {
      ImGui::SetCursorScreenPos(at);
      ImGui::PushID(static_cast<int>(p));
      ImGui::PushStyleColor(ImGuiCol_PlotLines, colour_of_satellite(p + 1));
      if (p > 0) ImGui::PushStyleColor(ImGuiCol_FrameBg, IM_COL32(0, 0, 0, 0));
      ImGui::PlotLines("##theta", history.series_deg(p).data(), history.values(), history.offset(), nullptr, -range_deg,
                       range_deg, size);
      ImGui::PopStyleColor(p > 0 ? 2 : 1);
      ImGui::PopID();
      if (p == 0) {
        const float y = at.y + 0.5f * size.y;
        ImGui::GetWindowDrawList()->AddLine(ImVec2(at.x, y), ImVec2(at.x + size.x, y), IM_COL32(255, 255, 255, 60));
      }
    }
    ImGui::Text("%s: \u00b1%g%s, last %.0f tu", symbols.theta, range_deg, symbols.degree,
                history.last_t_tu() - history.first_t_tu());
  }
  ImGui::End();
}

ParameterChange parameter_window(OverlayControls& controls, const OverlaySymbols& symbols, const OverlayLayout& layout,
                                 WidgetRects& rects) {
  ParameterChange change;
  ImGui::SetNextWindowPos(ImVec2(layout.area_x_px + layout.margin_px, layout.frame_height_px - layout.margin_px),
                          ImGuiCond_Always, ImVec2(0, 1));
  ImGui::SetNextWindowSizeConstraints(ImVec2(layout.panel_width_px, 0), ImVec2(layout.panel_width_px, FLT_MAX));
  const bool open = ImGui::Begin("Parameters", nullptr, kFixedWindow);
  record_window("Parameters", rects);
  if (!open) {
    ImGui::End();
    return change;
  }
  const float label_px = 5.5f * layout.font_px;

  if (controls.single_term) {
    bool law_edited = false;
    row("Epsilon", label_px);
    // The value follows the drag; the change is reported when the slider is released.
    double signed_epsilon = controls.epsilon_sign * controls.epsilon;
    const SliderEdit edit =
        log_slider("##epsilon", controls.epsilon, kEpsilonLog10Min, kEpsilonLog10Max, format("%.3e", signed_epsilon),
                   controls.typed_text, [](double c) { return c != 0.0; });
    if (edit == SliderEdit::typed) {
      // A typed value carries its sign: -2e-6 is the attractive law.
      signed_epsilon = controls.epsilon;
      controls.epsilon_sign = signed_epsilon < 0.0 ? -1.0 : 1.0;
      controls.epsilon = std::fabs(signed_epsilon);
      law_edited = true;
    } else {
      law_edited |= edit != SliderEdit::typing && ImGui::IsItemDeactivatedAfterEdit();
    }
    rects.record("Epsilon", last_slider_rect());

    row("Power n", label_px);
    ImGui::BeginDisabled(!controls.power_editable);  // the mean_direction coupling takes n = 1 only
    const double power_before = controls.power;
    // Ctrl+click turns it into a text field: n can be typed (Enter applies it).
    ImGui::SliderScalar("##power", ImGuiDataType_Double, &controls.power, &kPowerMin, &kPowerMax, "%.2f");
    controls.power = std::round(4.0 * controls.power) / 4.0;  // quarter steps: the integers, halves and 0 are reachable
    if (ImGui::IsItemActivated()) controls.power_before_edit = power_before;
    if (ImGui::IsItemDeactivatedAfterEdit()) {
      if (controls.power == 0.0) {
        controls.power = controls.power_before_edit;  // n = 0 exerts no force: keep the law
      } else {
        law_edited = true;
      }
    }
    ImGui::EndDisabled();
    rects.record("Power n", last_slider_rect());
    if (law_edited)
      change.thrust_terms = std::vector<PowerTerm>{{controls.power, controls.epsilon_sign * controls.epsilon}};
  } else {
    row("Thrust", label_px);
    ImGui::TextUnformatted(law_text(controls.terms, symbols).c_str());
  }

  const bool thrusters_open = ImGui::CollapsingHeader("Thrusters", ImGuiTreeNodeFlags_DefaultOpen);
  controls.header_toggled |= ImGui::IsItemToggledOpen();
  rects.record("Thrusters", last_item_rect());
  if (thrusters_open) {
    rects.push("Thrusters");
    for (std::size_t k = 0; k < controls.thrusters.size(); ++k) {
      if (k % 2 == 1) ImGui::SameLine(0.5f * ImGui::GetContentRegionMax().x);
      const std::string label = "Satellite " + std::to_string(k + 1);
      bool on = controls.thrusters[k];
      ImGui::PushStyleColor(ImGuiCol_CheckMark, colour_of_satellite(k));
      if (ImGui::Checkbox(label.c_str(), &on)) {
        controls.thrusters[k] = on;
        change.thrusters.push_back({k, on});
      }
      ImGui::PopStyleColor();
      rects.record(label, last_item_rect());
    }
    rects.pop();
  }

  static constexpr const char* kGravityNames[] = {"point", "J2", "harmonics"};  // GravityKind's order
  row("Gravity", label_px);
  const bool combo_open = ImGui::BeginCombo("##gravity", kGravityNames[static_cast<int>(controls.gravity)]);
  rects.record("Gravity", last_item_rect());
  if (combo_open) {
    rects.push("Gravity");
    for (int i = 0; i < 3; ++i) {
      const auto kind = static_cast<GravityKind>(i);
      const bool available = kind != GravityKind::harmonics || controls.harmonics_available;
      if (ImGui::Selectable(kGravityNames[i], kind == controls.gravity,
                            available ? 0 : ImGuiSelectableFlags_Disabled) &&
          kind != controls.gravity) {
        controls.gravity = kind;
        change.gravity = kind;
      }
      if (!available && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
        ImGui::SetTooltip("needs a gravity field file: name one with [model] field in the scenario");
      rects.record(kGravityNames[i], last_item_rect());
    }
    rects.pop();
    ImGui::EndCombo();
  }

  row("Time-scale", label_px);
  log_slider("##time-scale", controls.time_scale, kTimeScaleLog10Min, kTimeScaleLog10Max,
             format("%.3g", controls.time_scale) + symbols.times, controls.typed_text,
             [](double v) { return v > 0.0; });
  rects.record("Time-scale", last_slider_rect());

  view_section(controls, rects);

  ImGui::End();
  return change;
}

}  // namespace ff::render

#pragma once
// The parameters a replay can set, by their documented names (docs/REPLAY.md, "Parameters"):
// what values each takes, and the text of a value as recordings write it.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "render/render_settings.hpp"

namespace ff {

enum class ReplayParameterKind {
  thrust_epsilon,    // c of the single-term law c Delta^n (GM_E / R_E^2 per R_E^n), finite
  thrust_power,      // n of that law, finite and != 0
  thruster,          // thruster.K (1-based satellite K): on | off
  gravity,           // point | j2 | harmonics
  time_scale,        // simulated seconds per video second, > 0
  camera_target,     // formation | earth
  camera_azimuth,    // degrees ("30deg" or "30"), finite
  camera_elevation,  // degrees, [-89, 89]
  camera_zoom,       // > 0
  layout,            // inset | split
  hill_centre,       // satellite1 | barycentre
  orbit_rings,       // view.orbit-rings: auto | on | off (render/render_settings.hpp)
  view_switch,       // view.WORD for each render::view_switches() entry: on | off
};

struct ReplayParameter {
  ReplayParameterKind kind;
  int satellite = 0;                          // thruster: 1-based
  const render::ViewSwitch* layer = nullptr;  // view_switch
};

// The documented names, for messages ("thruster.K" stands for thruster.1, thruster.2, ...).
const std::vector<std::string>& replay_parameter_names();
// The parameter named `name`, or nullopt (the caller lists replay_parameter_names()).
std::optional<ReplayParameter> find_replay_parameter(std::string_view name);
// Whether the parameter takes a number (and so can be ramped).
bool is_numeric(ReplayParameterKind kind);
// The words a non-numeric parameter takes ("on", "off"; "point", "j2", "harmonics"; ...).
const std::vector<std::string>& replay_parameter_words(ReplayParameterKind kind);

// Reads a numeric value: a decimal number, for the camera angles optionally followed by "deg".
// Returns nullopt when the text is not such a number; `why` then says what is expected.
// A number outside the parameter's range also returns nullopt, with `why` naming the range.
std::optional<double> parse_replay_number(ReplayParameterKind kind, std::string_view text, std::string& why);

// The view.* parameters that differ from `before` in `after`, with their values as a replay writes
// them ("view.stars", "off"), orbit rings first, then view_switches()' order.
std::vector<std::pair<std::string, std::string>> view_layer_values(const render::ViewLayers& before,
                                                                   const render::ViewLayers& after);

// The shortest decimal that reads back as the same double ("2e-06", "30", "0.1").
std::string shortest_number(double x);

}  // namespace ff

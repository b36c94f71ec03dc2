#include "app/replay/replay_parameters.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace ff {

namespace {

struct Named {
  const char* name;
  ReplayParameterKind kind;
};

constexpr Named kNamed[] = {
    {"thrust.epsilon", ReplayParameterKind::thrust_epsilon},
    {"thrust.power", ReplayParameterKind::thrust_power},
    {"gravity", ReplayParameterKind::gravity},
    {"time-scale", ReplayParameterKind::time_scale},
    {"camera.target", ReplayParameterKind::camera_target},
    {"camera.azimuth", ReplayParameterKind::camera_azimuth},
    {"camera.elevation", ReplayParameterKind::camera_elevation},
    {"camera.zoom", ReplayParameterKind::camera_zoom},
    {"layout", ReplayParameterKind::layout},
    {"hill.centre", ReplayParameterKind::hill_centre},
    {"view.orbit-rings", ReplayParameterKind::orbit_rings},
};

constexpr std::string_view kViewPrefix = "view.";

}  // namespace

const std::vector<std::string>& replay_parameter_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out = {"thrust.epsilon", "thrust.power",  "thruster.K",     "gravity",
                                    "time-scale",     "camera.target", "camera.azimuth", "camera.elevation",
                                    "camera.zoom",    "layout",        "hill.centre",    "view.orbit-rings"};
    for (const render::ViewSwitch& s : render::view_switches()) out.push_back(std::string(kViewPrefix) + s.word);
    return out;
  }();
  return names;
}

std::optional<ReplayParameter> find_replay_parameter(std::string_view name) {
  for (const Named& n : kNamed)
    if (name == n.name) return ReplayParameter{n.kind, 0};
  if (name.substr(0, kViewPrefix.size()) == kViewPrefix)
    if (const render::ViewSwitch* s = render::find_view_switch(name.substr(kViewPrefix.size())))
      return ReplayParameter{ReplayParameterKind::view_switch, 0, s};
  constexpr std::string_view prefix = "thruster.";
  if (name.substr(0, prefix.size()) == prefix) {
    const std::string_view digits = name.substr(prefix.size());
    int k = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), k);
    if (error == std::errc() && end == digits.data() + digits.size() && k >= 1 && digits.front() != '0')
      return ReplayParameter{ReplayParameterKind::thruster, k};
  }
  return std::nullopt;
}

bool is_numeric(ReplayParameterKind kind) {
  switch (kind) {
    case ReplayParameterKind::thrust_epsilon:
    case ReplayParameterKind::thrust_power:
    case ReplayParameterKind::time_scale:
    case ReplayParameterKind::camera_azimuth:
    case ReplayParameterKind::camera_elevation:
    case ReplayParameterKind::camera_zoom: return true;
    default: return false;
  }
}

const std::vector<std::string>& replay_parameter_words(ReplayParameterKind kind) {
  static const std::vector<std::string> none, on_off{"on", "off"}, gravity{"point", "j2", "harmonics"},
      target{"formation", "earth"}, layout{"inset", "split"}, centre{"satellite1", "barycentre"},
      rings{"auto", "on", "off"};
  switch (kind) {
    case ReplayParameterKind::thruster: return on_off;
    case ReplayParameterKind::gravity: return gravity;
    case ReplayParameterKind::camera_target: return target;
    case ReplayParameterKind::layout: return layout;
    case ReplayParameterKind::hill_centre: return centre;
    case ReplayParameterKind::orbit_rings: return rings;
    case ReplayParameterKind::view_switch: return on_off;
    default: return none;
  }
}

std::optional<double> parse_replay_number(ReplayParameterKind kind, std::string_view text, std::string& why) {
  const bool angle = kind == ReplayParameterKind::camera_azimuth || kind == ReplayParameterKind::camera_elevation;
  std::string_view digits = text;
  if (angle && digits.size() > 3 && digits.substr(digits.size() - 3) == "deg") digits.remove_suffix(3);
  double x = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(x)) {
    why = angle ? "expected an angle such as 30deg" : "expected a finite number";
    return std::nullopt;
  }
  switch (kind) {
    case ReplayParameterKind::thrust_power:
      if (x == 0.0) {
        why = "power n = 0 is a constant potential and exerts no force";
        return std::nullopt;
      }
      break;
    case ReplayParameterKind::time_scale:
    case ReplayParameterKind::camera_zoom:
      if (!(x > 0.0)) {
        why = "expected a number > 0";
        return std::nullopt;
      }
      break;
    case ReplayParameterKind::camera_elevation:
      if (x < -89.0 || x > 89.0) {
        why = "the elevation must be within -89deg..89deg";
        return std::nullopt;
      }
      break;
    default: break;
  }
  return x;
}

std::vector<std::pair<std::string, std::string>> view_layer_values(const render::ViewLayers& before,
                                                                   const render::ViewLayers& after) {
  std::vector<std::pair<std::string, std::string>> out;
  if (before.orbit_rings != after.orbit_rings)
    out.emplace_back("view.orbit-rings", render::orbit_rings_name(after.orbit_rings));
  for (const render::ViewSwitch& s : render::view_switches())
    if (before.*s.layer != after.*s.layer)
      out.emplace_back(std::string(kViewPrefix) + s.word, render::on_off(after.*s.layer));
  return out;
}

std::string shortest_number(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

}  // namespace ff

#include "render/render_settings.hpp"

namespace ff::render {

const char* orbit_rings_name(OrbitRings rings) {
  switch (rings) {
    case OrbitRings::automatic: return "auto";
    case OrbitRings::on: return "on";
    case OrbitRings::off: return "off";
  }
  return "?";
}

std::optional<OrbitRings> orbit_rings_named(std::string_view name) {
  if (name == "auto") return OrbitRings::automatic;
  if (name == "on") return OrbitRings::on;
  if (name == "off") return OrbitRings::off;
  return std::nullopt;
}

std::span<const ViewSwitch> view_switches() {
  static constexpr ViewSwitch kSwitches[] = {
      {"night-lights", &ViewLayers::night_lights, "city lights on the Earth's night side", "Night lights"},
      {"stars", &ViewLayers::stars, "the bright stars behind the 3D view", "Stars"},
      {"labels", &ViewLayers::labels, "the satellites' names next to them in the 3D view", "Labels"},
      {"links", &ViewLayers::links, "lines from satellite 1 to the others with their distance", "Links"},
      {"ground-tracks", &ViewLayers::ground_tracks, "each satellite's track on the rotating Earth over its trail",
       "Ground tracks"},
      {"cross-track", &ViewLayers::cross_track, "the Hill panel's cross-track plot, on a scale of its own",
       "Cross-track"},
  };
  return kSwitches;
}

const ViewSwitch* find_view_switch(std::string_view word) {
  for (const ViewSwitch& s : view_switches())
    if (word == s.word) return &s;
  return nullptr;
}

RenderAssets default_render_assets() {
  return {FORMFLIGHT_SHADER_DIR, "/usr/share/xplanet/images/earth.jpg",
          "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/xplanet/images/night.jpg",
          "/usr/share/xplanet/stars/BSC"};
}

}  // namespace ff::render

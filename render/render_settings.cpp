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

RenderAssets default_render_assets() {
  return {FORMFLIGHT_SHADER_DIR, "/usr/share/xplanet/images/earth.jpg",
          "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/xplanet/images/night.jpg",
          "/usr/share/xplanet/stars/BSC"};
}

}  // namespace ff::render

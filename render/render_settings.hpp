#pragma once
// What a frame shows and where the renderer finds its files.
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>

namespace ff::render {

// inset: the Hill panel in the lower right corner of the 3D view; split: 3D view on the left
// half, Hill panel on the right half.
enum class HillLayout { inset, split };
// The origin of the Hill panel (its axes are always satellite 1's Hill frame):
// satellite1: positions relative to satellite 1 (the paper's Fig. 1 view);
// barycentre: positions relative to the barycentre of all satellites (Fig. 12).
enum class HillCentre { satellite1, barycentre };
// formation: the camera orbits the Hill centre (satellite 1 or the barycentre) in its local
// frame and keeps the formation in view; earth: the camera orbits the Earth's centre.
enum class CameraTarget { formation, earth };
// Each satellite's osculating orbit as a ring (render/orbit_ring.hpp). automatic: shown when the
// simulated time between two frames is more than kOrbitRingsFrameFraction of an orbit, where a
// trail alone is loops or an arc too short to show the orbit; on, off: always, never.
enum class OrbitRings { automatic, on, off };
inline constexpr double kOrbitRingsFrameFraction = 0.05;
// "auto", "on", "off" (the option and replay words), and back; nullopt for another word.
const char* orbit_rings_name(OrbitRings rings);
std::optional<OrbitRings> orbit_rings_named(std::string_view name);

// The layers a person turns on and off: render options, replay parameters (view.NAME) and render
// checkpoints hold them as they are here.
struct ViewLayers {
  OrbitRings orbit_rings = OrbitRings::automatic;
  // City lights on the night hemisphere (RenderAssets::night_lights), fading in across the
  // terminator's twilight band.
  bool night_lights = true;
  // The bright stars behind everything (RenderAssets::star_catalogue).
  bool stars = true;
  // Labels next to the satellites in the 3D view (render/label_placement.hpp), and lines from
  // satellite 1 to each other satellite with their distance.
  bool labels = true;
  bool links = true;
  // Each satellite's ground track over its trail's time span (render/ground_track.hpp).
  bool ground_tracks = false;
  // The Hill panel's cross-track plot below its radial one (render/hill_panel.hpp).
  bool cross_track = true;

  bool operator==(const ViewLayers&) const = default;
};

// An on/off layer by its word: `--WORD on|off` in render, `view.WORD` in replays.
struct ViewSwitch {
  const char* word;  // "night-lights"
  bool ViewLayers::*layer;
  const char* what;   // for --help and the docs
  const char* label;  // the overlay's checkbox, "View/Night lights"
};
// Every on/off layer, in the order checkpoints keep them (orbit rings, which also take "auto",
// come first and are not among them).
std::span<const ViewSwitch> view_switches();
// The switch named `word`, or nullptr.
const ViewSwitch* find_view_switch(std::string_view word);
inline const char* on_off(bool on) { return on ? "on" : "off"; }

struct RenderSettings : ViewLayers {
  int width_px = 1280;  // frame size; checked against the GL context's limits
  int height_px = 720;
  HillLayout hill_layout = HillLayout::inset;
  HillCentre hill_centre = HillCentre::satellite1;
  CameraTarget camera_target = CameraTarget::formation;
  // Camera direction seen from its target. formation: azimuth from "behind" (-along-track)
  // towards +cross-track, elevation above the local horizontal plane (towards +radial).
  // earth: azimuth from inertial +x towards +y, elevation above the equator. Degrees;
  // elevation is clamped to [-89, 89].
  double camera_azimuth_deg = 70.0;
  double camera_elevation_deg = 20.0;
  // > 0; 1 frames the formation (or the Earth) with a margin, 2 is twice as close.
  double camera_zoom = 1.0;
  double camera_fov_y_deg = 40.0;  // vertical field of view, (0, 170)
  // How far back in time the trails reach (tu), >= 0; 0 draws no trails. The default is about one
  // orbit at 7000 km (2 pi a^1.5 = 7.27 tu).
  double trail_length_tu = 7.3;
  // The Earth itself (off only to time the other layers: `formflight bench render --layers`).
  bool earth = true;
  // MSAA samples of the draw framebuffer, clamped to GL_MAX_SAMPLES. 1 (no MSAA) is the default:
  // every primitive is anti-aliased in its shader (line and disc edges, glyph coverage, the
  // Earth's limb), and 4x MSAA made llvmpipe 3-4 times slower (render/README.md).
  int msaa_samples = 1;
};

// Files the renderer reads. shader_dir must hold the shaders (missing ones throw); a missing
// earth texture is replaced by a procedural globe and a missing font disables labels (both
// reported by FrameRenderer::warnings()).
struct RenderAssets {
  std::filesystem::path shader_dir;
  std::filesystem::path earth_texture;  // equirectangular day map, longitude -180..180 left to right
  std::filesystem::path font;           // a TrueType font
  // Night lights, the same projection as the day map; empty: none, silently; a file that cannot be
  // read: none, with a warning.
  std::filesystem::path night_lights;
  // The Yale Bright Star Catalogue as xplanet ships it (render/star_field.hpp); empty: no stars,
  // silently; a file that cannot be read: no stars, with a warning.
  std::filesystem::path star_catalogue;
};

// The shader folder of this source tree (FORMFLIGHT_SHADER_DIR, set by render/CMakeLists.txt),
// /usr/share/xplanet/images/earth.jpg and night.jpg (Debian xplanet-images), the star catalogue
// /usr/share/xplanet/stars/BSC (Debian xplanet) and DejaVu Sans
// (Debian fonts-dejavu-core).
RenderAssets default_render_assets();

}  // namespace ff::render

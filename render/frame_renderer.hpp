#pragma once
// Draws one researcher-quality frame of a formation into an off-screen framebuffer:
//   - the 3D view: the Earth (textured, lit by the Sun with a soft terminator, turned by the
//     Earth angle), each satellite as a fixed-size marker in its Okabe-Ito colour with a fading
//     orbit trail, seen by an orbit camera around the formation or the Earth;
//   - the co-rotating (Hill) frame panel, inset or split (see HillPanel);
//   - labels: the time, a legend, the panel's axes and scale bar.
// It depends on the simulation only through Snapshot.
//
// Use: push() every snapshot that should feed the trails (in time order), draw(), read_rgba().
// Each public method makes the context current first. After draw() the renderer's multisampled
// framebuffer (framebuffer()) stays bound with the viewport set to the whole frame, blending on
// and depth testing off, so an overlay (e.g. Dear ImGui) can draw on top before read_rgba().
//
// Determinism: the same snapshots and settings give the same pixels with the same Mesa build;
// other drivers or Mesa versions rasterise slightly differently (hence the golden tests'
// tolerance).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/gl_context.hpp"
#include "render/pixel_rect.hpp"
#include "render/render_settings.hpp"
#include "sim/snapshot.hpp"

namespace ff::render {

class FrameRenderer {
 public:
  // `context` must outlive the renderer. Compiles the shaders (throws std::runtime_error naming a missing or broken
  // shader file), loads the Earth texture and the font (falling back with a warning) and allocates the framebuffers.
  // Throws std::invalid_argument for out-of-range settings (naming the setting) or a frame size the context cannot
  // render.
  FrameRenderer(GlContext& context, const RenderSettings& settings, const RenderAssets& assets);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Makes `snapshot` the current one and extends the trails. Requires at least one satellite,
  // v.size() == r.size() and, for the satellite-1 Hill centre, pairs.size() == r.size() - 1
  // (else std::invalid_argument). A snapshot earlier than the previous one restarts the trails.
  void push(const Snapshot& snapshot);
  // Changes what the frame shows from the next draw() on: camera target, azimuth, elevation and
  // zoom, the Hill panel's layout and centre, the trail length. The frame size, MSAA samples and
  // field of view cannot change (std::invalid_argument), nor can settings check_settings rejects.
  // A new Hill centre (or trail length) restarts the Hill panel's trails from the current
  // snapshot; the 3D trails are kept unless the trail length changes.
  void set_view(const RenderSettings& settings);
  // Renders the current snapshot. Throws std::logic_error before the first push().
  void draw();
  // The frame as RGBA8, rows top to bottom, width() * height() * 4 bytes (alpha is 255).
  void read_rgba(std::vector<std::uint8_t>& rgba);

  int width() const;
  int height() const;
  const RenderSettings& settings() const;
  // Why a fallback is in use (missing texture, missing font); empty when all assets loaded.
  const std::vector<std::string>& warnings() const;
  // The GL name of the framebuffer draw() renders into (the overlay hook).
  unsigned framebuffer() const;

  // Geometry of the current frame (after push), for tests and overlays. Pixels are top-down
  // frame pixels; pixel i spans [i, i + 1).
  PixelRect view_rect() const;        // the 3D view
  PixelRect hill_panel_rect() const;  // the Hill panel
  // Where an inertial position (R_E) appears in the 3D view: (x, y, depth in [-1, 1]); empty
  // when it is behind the camera.
  std::optional<Vec3> project(const Vec3& r_inertial) const;
  // Where a point with Hill components (km: radial, along-track, cross-track, relative to the
  // panel's origin) appears in the Hill panel.
  Eigen::Vector2d project_hill(const Vec3& hill_km) const;
  // Where it appears in the Hill panel's cross-track plot; empty when that plot is not shown
  // (RenderSettings::cross_track off, or a panel under kCrossTrackMinPanelPx tall). The plot's
  // vertical scale (km per pixel) is cross_track_km_per_px().
  std::optional<Eigen::Vector2d> project_cross_track(const Vec3& hill_km) const;
  double cross_track_km_per_px() const;
  // Each satellite's position in the Hill panel (km, relative to the panel's origin).
  const std::vector<Vec3>& hill_positions_km() const;
  // The camera's eye (inertial, R_E).
  const Vec3& camera_eye() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ff::render

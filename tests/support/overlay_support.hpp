#pragma once
// Shared pieces of the overlay tests: the renderer's synthetic three-satellite formation with
// the parameters in force filled in, and a frame of the renderer with the overlay on top.
#include <memory>
#include <optional>

#include "render/frame_renderer.hpp"
#include "render/overlay.hpp"
#include "support/render_support.hpp"

namespace ff::render::test {

// formation_snapshot() with the paper's law epsilon Delta^1 (pairwise coupling, so any power can
// be chosen), all thrusters on, J2, and a field file available (so "harmonics" can be chosen).
inline Snapshot overlay_snapshot(double t_tu, double epsilon = 1e-6) {
  Snapshot s = formation_snapshot(t_tu);
  s.thrust_terms = {{1.0, epsilon}};
  s.thrust_coupling = ThrustCoupling::pairwise;
  s.has_thruster = {true, true, true};
  s.theory.flag = "3 satellites";  // what snapshot_theory says of a triangle
  s.gravity = GravityKind::j2;
  s.harmonics_available = true;
  return s;
}

inline RenderSettings overlay_render_settings(int width, int height) {
  RenderSettings s;
  s.width_px = width;
  s.height_px = height;
  return s;
}

// A renderer and an overlay on one context, fed the same history: 120 snapshots over one orbit
// ending at t = 20 tu (as the renderer's golden scene), with `epsilon` in force.
class OverlayScene {
 public:
  OverlayScene(GlContext& context, int width, int height, double epsilon = 1e-6,
               const RenderAssets& assets = default_render_assets())
      : renderer_(context, overlay_render_settings(width, height), assets),
        overlay_(context, OverlaySettings{width, height, 30.0, 1.0e5, 600}, assets) {
    for (int j = 0; j < 120; ++j) push(overlay_snapshot(20.0 - 7.3 * (119 - j) / 119.0, epsilon));
  }

  void push(const Snapshot& snapshot) {
    renderer_.push(snapshot);
    overlay_.push(snapshot);
  }

  // One frame: the renderer, then the overlay (whose changes are returned through `change`).
  RgbaImage frame(std::optional<ParameterChange>* change = nullptr) {
    renderer_.draw();
    std::optional<ParameterChange> c = overlay_.draw(renderer_.framebuffer());
    if (change != nullptr) *change = c;
    RgbaImage image{renderer_.width(), renderer_.height(), {}};
    renderer_.read_rgba(image.rgba);
    return image;
  }

  FrameRenderer& renderer() { return renderer_; }
  Overlay& overlay() { return overlay_; }

 private:
  FrameRenderer renderer_;
  Overlay overlay_;
};

}  // namespace ff::render::test

// Golden images of the renderer (OSMesa, llvmpipe, 320x180): the 3D view with the inset Hill
// panel, the Earth-centred view, and the Hill panel (barycentre origin) of a split frame. The
// metric and its threshold are in test_render_support.hpp (worst 8x8 tile RMS difference).
// Refresh the baselines after an intended change with FORMFLIGHT_UPDATE_GOLDEN=1 and review them.
#include <gtest/gtest.h>

#include <cstring>

#include "render/gl_context.hpp"
#include "support/render_support.hpp"

namespace ff::render::test {
namespace {

constexpr int width = 320, height = 180;

class RenderGolden : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = make_gl_context(GlBackend::osmesa, width, height).release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }

  static RenderSettings settings(HillLayout layout, CameraTarget target, HillCentre centre) {
    RenderSettings s;
    s.width_px = width;
    s.height_px = height;
    s.hill_layout = layout;
    s.camera_target = target;
    s.hill_centre = centre;
    return s;
  }

  // The standard scene: 120 snapshots over one orbit ending at t = 20 tu; the last may be
  // replaced (for the perturbed scene).
  static RgbaImage render_scene(const RenderSettings& s, const Snapshot* last = nullptr, PixelRect* panel = nullptr) {
    FrameRenderer renderer(*context_, s, default_render_assets());
    EXPECT_TRUE(renderer.warnings().empty()) << renderer.warnings().front();
    auto history = formation_history(20.0, 7.3, 120);
    if (last != nullptr) history.back() = *last;
    for (const Snapshot& snapshot : history) renderer.push(snapshot);
    if (panel != nullptr) *panel = renderer.hill_panel_rect();
    return render(renderer);
  }

  static GlContext* context_;
};
GlContext* RenderGolden::context_ = nullptr;

TEST_F(RenderGolden, FormationViewWithInsetPanel) {
  expect_matches_golden("render_formation_inset",
                        render_scene(settings(HillLayout::inset, CameraTarget::formation, HillCentre::satellite1)));
}

TEST_F(RenderGolden, EarthView) {
  expect_matches_golden("render_earth_view",
                        render_scene(settings(HillLayout::inset, CameraTarget::earth, HillCentre::satellite1)));
}

TEST_F(RenderGolden, HillPanelAroundTheBarycentre) {
  const RenderSettings s = settings(HillLayout::split, CameraTarget::formation, HillCentre::barycentre);
  PixelRect panel;
  const RgbaImage frame = render_scene(s, nullptr, &panel);
  expect_matches_golden("render_hill_panel_barycentre", crop(frame, panel));
}

TEST_F(RenderGolden, SameInputGivesTheSamePixels) {
  const RenderSettings s = settings(HillLayout::inset, CameraTarget::formation, HillCentre::satellite1);
  const RgbaImage a = render_scene(s), b = render_scene(s);
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_EQ(std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size()), 0);
}

// Designed to fail: the metric must reject a satellite moved by a few pixels and a colour shift.
TEST_F(RenderGolden, MetricRejectsAMovedSatelliteAndAShiftedColour) {
  const RenderSettings s = settings(HillLayout::inset, CameraTarget::formation, HillCentre::satellite1);
  const RgbaImage reference = render_scene(s);
  EXPECT_TRUE(matches_golden(reference, reference));

  // Satellite 2 moved 2.5e-4 rad (1.75 km) along its orbit: about 3 px.
  const Snapshot moved = formation_snapshot(20.0, 2.5e-4);
  {
    FrameRenderer renderer(*context_, s, default_render_assets());
    renderer.push(formation_snapshot(20.0));
    const auto before = renderer.project(formation_snapshot(20.0).r[1]);
    const auto after = renderer.project(moved.r[1]);
    ASSERT_TRUE(before && after);
    const double shift_px = std::hypot(after->x() - before->x(), after->y() - before->y());
    std::printf("satellite 2 moved by %.2f px in the 3D view\n", shift_px);
    EXPECT_GT(shift_px, 2.0);
    EXPECT_LT(shift_px, 5.0);
  }
  const RgbaImage perturbed = render_scene(s, &moved);
  const double moved_rms = worst_tile_rms(perturbed, reference);
  std::printf("moved satellite: worst tile RMS %.1f levels\n", moved_rms);
  EXPECT_FALSE(matches_golden(perturbed, reference));

  // Every colour brightened by 8 levels (R, G and B).
  RgbaImage shifted = reference;
  for (std::size_t i = 0; i < shifted.rgba.size(); ++i)
    if (i % 4 != 3) shifted.rgba[i] = static_cast<std::uint8_t>(std::min(255, shifted.rgba[i] + 8));
  const double shifted_rms = worst_tile_rms(shifted, reference);
  std::printf("colours + 8 levels: worst tile RMS %.1f levels\n", shifted_rms);
  EXPECT_FALSE(matches_golden(shifted, reference));

  // The stored baseline rejects the perturbed frame too, and the candidate is written for review.
  if (golden_update_requested()) return;  // never store a perturbed frame as the baseline
  EXPECT_NONFATAL_FAILURE(
      expect_matches_golden("render_formation_inset", perturbed, "render_formation_inset_perturbed"),
      "candidate written to");
  EXPECT_TRUE(std::filesystem::exists(candidate_dir() / "render_formation_inset_perturbed.png"));
}

}  // namespace
}  // namespace ff::render::test

// Golden images of the overlay on the renderer's frame (OSMesa, llvmpipe): the status window
// (date, time, time-scale, the pairs' theta, etilde and Delta, the theta strip chart) and the
// parameter window. Same metric and threshold as the renderer's goldens (test_render_support.hpp);
// refresh with FORMFLIGHT_UPDATE_GOLDEN=1 and review the images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "render/gl_context.hpp"
#include "support/overlay_support.hpp"

namespace ff::render::test {
namespace {

// 640 x 360: small and fast, and big enough that the two windows (at the 10 px minimum font)
// do not overlap each other, so every widget is visible in the baseline.
constexpr int width = 640, height = 360;

class OverlayGolden : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = make_gl_context(GlBackend::osmesa, width, height).release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static GlContext* context_;
};
GlContext* OverlayGolden::context_ = nullptr;

TEST_F(OverlayGolden, FrameWithTheOverlay) {
  OverlayScene scene(*context_, width, height);
  EXPECT_TRUE(scene.overlay().warnings().empty()) << scene.overlay().warnings().front();
  std::optional<ParameterChange> change;
  const RgbaImage frame = scene.frame(&change);
  EXPECT_FALSE(change.has_value());  // no input, no change
  expect_matches_golden("overlay_frame", frame);
}

TEST_F(OverlayGolden, SameInputGivesTheSamePixels) {
  OverlayScene a(*context_, width, height), b(*context_, width, height);
  const RgbaImage first = a.frame(), second = b.frame();
  ASSERT_EQ(first.rgba.size(), second.rgba.size());
  EXPECT_EQ(std::memcmp(first.rgba.data(), second.rgba.data(), first.rgba.size()), 0);
  // A second frame of the same scene is the same too: ImGui's clock does not change the picture.
  const RgbaImage again = a.frame();
  EXPECT_EQ(std::memcmp(first.rgba.data(), again.rgba.data(), first.rgba.size()), 0);
}

// Blanks the pixels a window covers (with one pixel around it for the anti-aliased border).
void blank(RgbaImage& image, const WidgetRect& r) {
  for (int y = std::max(0, static_cast<int>(r.y_min) - 1); y < std::min(image.height, static_cast<int>(r.y_max) + 2);
       ++y)
    for (int x = std::max(0, static_cast<int>(r.x_min) - 1); x < std::min(image.width, static_cast<int>(r.x_max) + 2);
         ++x)
      std::memset(&image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4], 0, 4);
}

// The overlay really is drawn, and only where its two windows are: outside them the frame is the
// renderer's, bit for bit.
TEST_F(OverlayGolden, TheOverlayChangesOnlyItsWindows) {
  OverlayScene scene(*context_, width, height);
  RgbaImage with = scene.frame();
  RgbaImage without = render(scene.renderer());
  EXPECT_GT(worst_tile_rms(with, without), 50.0);
  for (const char* window : {"Status", "Parameters"}) {
    const auto r = scene.overlay().widget_rect(window);
    ASSERT_TRUE(r.has_value()) << window;
    std::printf("%s window: x %.0f..%.0f, y %.0f..%.0f\n", window, r->x_min, r->x_max, r->y_min, r->y_max);
    blank(with, *r);
    blank(without, *r);
  }
  EXPECT_EQ(std::memcmp(with.rgba.data(), without.rgba.data(), with.rgba.size()), 0);
}

// Designed to fail: another epsilon in force (2e-6 instead of 1e-6) changes only the slider's
// text, and the golden comparison must reject it.
TEST_F(OverlayGolden, AnotherEpsilonShownFailsTheComparison) {
  OverlayScene reference(*context_, width, height, 1e-6), other(*context_, width, height, 2e-6);
  const RgbaImage a = reference.frame(), b = other.frame();
  const double rms = worst_tile_rms(a, b);
  std::printf("epsilon 2e-6 instead of 1e-6: worst tile RMS %.1f levels\n", rms);
  EXPECT_FALSE(matches_golden(b, a));
  if (golden_update_requested()) return;  // never store the perturbed frame as the baseline
  EXPECT_NONFATAL_FAILURE(expect_matches_golden("overlay_frame", b, "overlay_frame_epsilon_2e-6"),
                          "candidate written to");
}

// The fallback: without the font the overlay still draws, with ImGui's built-in font and a warning.
TEST_F(OverlayGolden, MissingFontFallsBackToTheBuiltInFont) {
  RenderAssets assets = default_render_assets();
  assets.font = "/nonexistent/font.ttf";
  Overlay overlay(*context_, OverlaySettings{width, height, 30.0, 1.0, 600}, assets);
  ASSERT_EQ(overlay.warnings().size(), 1u);
  EXPECT_NE(overlay.warnings()[0].find("/nonexistent/font.ttf"), std::string::npos) << overlay.warnings()[0];
  FrameRenderer renderer(*context_, overlay_render_settings(width, height), default_render_assets());
  renderer.push(overlay_snapshot(20.0));
  overlay.push(overlay_snapshot(20.0));
  const RgbaImage without = render(renderer);
  renderer.draw();
  overlay.draw(renderer.framebuffer());
  RgbaImage with{width, height, {}};
  renderer.read_rgba(with.rgba);
  EXPECT_GT(worst_tile_rms(with, without), 50.0);
  EXPECT_TRUE(overlay.widget_rect("Epsilon").has_value());
}

// The overlay draws through the context's own entry points, so it works alike on both backends:
// here (both Mesa llvmpipe) the frames are bit-identical, as the renderer's own.
TEST(OverlayBackends, EglGivesTheSameFrameAsOsmesa) {
  std::unique_ptr<GlContext> egl;
  try {
    egl = make_gl_context(GlBackend::egl, width, height);
  } catch (const std::runtime_error& e) {
    GTEST_SKIP() << "no EGL here: " << e.what();
  }
  auto osmesa = make_gl_context(GlBackend::osmesa, width, height);
  OverlayScene on_egl(*egl, width, height), on_osmesa(*osmesa, width, height);
  const RgbaImage a = on_egl.frame(), b = on_osmesa.frame();
  ASSERT_EQ(a.rgba.size(), b.rgba.size());
  EXPECT_EQ(std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size()), 0);
  EXPECT_GT(worst_tile_rms(a, render(on_egl.renderer())), 50.0);  // and the overlay is there
}

}  // namespace
}  // namespace ff::render::test

// What replays change in the renderer and the overlay mid-run: FrameRenderer::set_view gives
// the frame a renderer built with those settings gives, and refuses what it cannot change; the
// overlay's chapter caption and time-scale follow set_chapter and set_time_scale.
#include <gtest/gtest.h>

#include <cstring>

#include "render/gl_context.hpp"
#include "support/overlay_support.hpp"

namespace ff::render::test {
namespace {

constexpr int width = 320, height = 180;

bool same_pixels(const RgbaImage& a, const RgbaImage& b) {
  return a.rgba.size() == b.rgba.size() && std::memcmp(a.rgba.data(), b.rgba.data(), a.rgba.size()) == 0;
}

RenderSettings base() {
  RenderSettings s;
  s.width_px = width;
  s.height_px = height;
  return s;
}

TEST(ReplayView, SetViewDrawsAsARendererBuiltWithTheNewSettings) {
  auto context = make_gl_context(GlBackend::osmesa, width, height);
  RenderSettings changed = base();
  changed.camera_target = CameraTarget::earth;
  changed.camera_azimuth_deg = 10.0;
  changed.camera_elevation_deg = -30.0;
  changed.camera_zoom = 1.7;
  changed.hill_layout = HillLayout::split;
  const auto history = formation_history(20.0, 7.3, 120);

  FrameRenderer switched(*context, base(), default_render_assets());
  for (const Snapshot& s : history) switched.push(s);
  const RgbaImage before = render(switched);
  switched.set_view(changed);
  const RgbaImage after = render(switched);

  FrameRenderer built(*context, changed, default_render_assets());
  for (const Snapshot& s : history) built.push(s);
  const RgbaImage reference = render(built);
  EXPECT_TRUE(same_pixels(after, reference));
  EXPECT_FALSE(same_pixels(before, reference));  // designed to fail: the change shows
  EXPECT_EQ(switched.view_rect().width, width / 2);

  RenderSettings bigger = changed;
  bigger.width_px = 640;
  EXPECT_THROW(switched.set_view(bigger), std::invalid_argument);
  RenderSettings bad = changed;
  bad.camera_zoom = 0.0;
  EXPECT_THROW(switched.set_view(bad), std::invalid_argument);
}

TEST(ReplayView, ChapterCaptionAndTimeScale) {
  auto context = make_gl_context(GlBackend::osmesa, width, height);
  OverlayScene scene(*context, width, height);
  const RgbaImage plain = scene.frame();
  EXPECT_FALSE(scene.overlay().widget_rect("Chapter"));
  scene.overlay().set_chapter("Thruster failure");
  scene.overlay().set_time_scale(2.5e6);
  scene.frame();  // ImGui measures a new window in its first frame
  const RgbaImage captioned = scene.frame();
  const auto rect = scene.overlay().widget_rect("Chapter");
  ASSERT_TRUE(rect);
  EXPECT_GT(rect->x_max - rect->x_min, 20.0f);
  EXPECT_LT(rect->y_min, 20.0f);  // at the top
  EXPECT_EQ(scene.overlay().time_scale(), 2.5e6);
  EXPECT_FALSE(matches_golden(
      crop(captioned, {static_cast<int>(rect->x_min), static_cast<int>(rect->y_min),
                       static_cast<int>(rect->x_max - rect->x_min), static_cast<int>(rect->y_max - rect->y_min)}),
      crop(plain, {static_cast<int>(rect->x_min), static_cast<int>(rect->y_min),
                   static_cast<int>(rect->x_max - rect->x_min), static_cast<int>(rect->y_max - rect->y_min)})));
  scene.overlay().set_chapter("");
  scene.frame();
  EXPECT_FALSE(scene.overlay().widget_rect("Chapter"));
  EXPECT_THROW(scene.overlay().set_time_scale(0.0), std::invalid_argument);
}

}  // namespace
}  // namespace ff::render::test

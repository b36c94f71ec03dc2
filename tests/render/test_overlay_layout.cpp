// Where the overlay's windows go: within the 3D view. In the split layout the Status and
// Parameters windows stay in the left half (Overlay::set_area with FrameRenderer::view_rect),
// clear of the Hill panel and of each other, from 1280x720 down to 640x360; the variant that must
// fail: without set_area the Status window covers the Hill panel. A view too narrow for both
// windows (320x180 split) gives way to the whole frame. Columns outside the frame are refused.
#include <gtest/gtest.h>

#include <stdexcept>

#include "render/gl_context.hpp"
#include "support/overlay_support.hpp"

namespace ff::render::test {
namespace {

bool overlaps(const WidgetRect& w, const PixelRect& r) {
  return w.x_min < r.x + r.width && w.x_max > r.x && w.y_min < r.y + r.height && w.y_max > r.y;
}

bool overlaps(const WidgetRect& a, const WidgetRect& b) {
  return a.x_min < b.x_max && a.x_max > b.x_min && a.y_min < b.y_max && a.y_max > b.y_min;
}

struct SplitFrame {
  WidgetRect status, parameters;
  PixelRect view, panel;
};

SplitFrame split_frame(int width, int height, bool keep_to_view) {
  auto context = make_gl_context(GlBackend::osmesa, width, height);
  OverlayScene scene(*context, width, height);
  RenderSettings s = overlay_render_settings(width, height);
  s.hill_layout = HillLayout::split;
  scene.renderer().set_view(s);
  if (keep_to_view) scene.overlay().set_area(scene.renderer().view_rect());
  scene.frame();
  scene.frame();  // auto-sized windows take their size from the frame before
  return {*scene.overlay().widget_rect("Status"), *scene.overlay().widget_rect("Parameters"),
          scene.renderer().view_rect(), scene.renderer().hill_panel_rect()};
}

TEST(OverlayLayout, SplitLayoutWindowsStayInTheThreeDView) {
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{960, 540}, std::pair{640, 360}}) {
    const SplitFrame f = split_frame(w, h, true);
    for (const WidgetRect& window : {f.status, f.parameters}) {
      EXPECT_GE(window.x_min, f.view.x) << w << "x" << h;
      EXPECT_LE(window.x_max, f.view.x + f.view.width) << w << "x" << h;
      EXPECT_FALSE(overlaps(window, f.panel)) << w << "x" << h;
    }
    EXPECT_FALSE(overlaps(f.status, f.parameters)) << w << "x" << h;
  }
}

TEST(OverlayLayout, ATooNarrowViewGivesWayToTheWholeFrame) {
  const SplitFrame f = split_frame(320, 180, true);  // 160 px: under two windows of 14 em
  EXPECT_GT(f.status.x_max, static_cast<float>(f.view.x + f.view.width));
  EXPECT_FALSE(overlaps(f.status, f.parameters));
}

TEST(OverlayLayout, WithoutTheAreaTheStatusWindowCoversTheHillPanel) {
  const SplitFrame f = split_frame(1280, 720, false);
  EXPECT_TRUE(overlaps(f.status, f.panel));
}

// The inset layout: the Status window ends above the Hill panel, leaving out its strip chart and
// theory line where they do not fit (480x270), and everything where they do (1280x720). The
// variant that must fail: without the panel given, it covers the panel at 480x270.
TEST(OverlayLayout, TheStatusWindowEndsAboveAnInsetHillPanel) {
  const auto status = [](int width, int height, bool keep_clear) {
    auto context = make_gl_context(GlBackend::osmesa, width, height);
    OverlayScene scene(*context, width, height);
    if (keep_clear) scene.overlay().set_area(scene.renderer().view_rect(), scene.renderer().hill_panel_rect());
    scene.frame();
    scene.frame();
    return std::make_pair(*scene.overlay().widget_rect("Status"), scene.renderer().hill_panel_rect());
  };
  for (const auto& [w, h] : {std::pair{1280, 720}, std::pair{960, 540}, std::pair{480, 270}}) {
    const auto [window, panel] = status(w, h, true);
    EXPECT_FALSE(overlaps(window, panel)) << w << "x" << h;
  }
  const WidgetRect full = status(1280, 720, false).first;
  EXPECT_EQ(status(1280, 720, true).first.y_max, full.y_max);  // the chart fits: nothing left out
  EXPECT_TRUE(overlaps(status(480, 270, false).first, status(480, 270, false).second));
}

TEST(OverlayLayout, AnAreaOutsideTheFrameIsRefused) {
  auto context = make_gl_context(GlBackend::osmesa, 320, 180);
  OverlayScene scene(*context, 320, 180);
  EXPECT_THROW(scene.overlay().set_area({200, 0, 160, 180}), std::invalid_argument);
  EXPECT_THROW(scene.overlay().set_area({-1, 0, 100, 180}), std::invalid_argument);
  EXPECT_THROW(scene.overlay().set_area({0, 0, 0, 180}), std::invalid_argument);
  EXPECT_NO_THROW(scene.overlay().set_area({160, 0, 160, 180}));
}

}  // namespace
}  // namespace ff::render::test

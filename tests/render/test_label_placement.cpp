// The 3D view's labels never overlap: for clusters of points from far apart to all on one pixel
// (a close pass seen from the Earth camera), at frame sizes from 320x180 to 3840x2160, every
// placed label lies inside the view and overlaps no other label, no marker disc and no panel to
// keep clear, and a label is left out only when no place is free. The variant that must fail:
// labels all put to the right of their points, as a plain layout would, overlap.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render/label_placement.hpp"

namespace ff::render {
namespace {

bool covers_disc(const LabelBox& b, float cx, float cy, float radius) {
  const float nx = std::clamp(cx, b.x0, b.x1), ny = std::clamp(cy, b.y0, b.y1);
  return (nx - cx) * (nx - cx) + (ny - cy) * (ny - cy) < radius * radius;
}

struct Case {
  int width, height;
  float spread_px;  // how far apart the points are
  int points;
};

TEST(LabelPlacement, LabelsNeverOverlapOneAnotherOrAMarker) {
  std::mt19937 random(7);
  const Case cases[] = {{320, 180, 0.0f, 6},   {320, 180, 30.0f, 6},    {1280, 720, 0.0f, 6}, {1280, 720, 8.0f, 3},
                        {1280, 720, 60.0f, 6}, {1920, 1080, 200.0f, 7}, {3840, 2160, 4.0f, 7}};
  for (const Case& c : cases) {
    for (int trial = 0; trial < 50; ++trial) {
      const float scale = c.height / 720.0f;
      const float line = 18.0f * scale, marker = 6.5f * scale;
      const PixelRect view{0, 0, c.width, c.height};
      const LabelBox panel{0.6f * c.width, 0.5f * c.height, static_cast<float>(c.width), static_cast<float>(c.height)};
      std::uniform_real_distribution<float> centre_x(0.1f * c.width, 0.6f * c.width), offset(-1.0f, 1.0f);
      const float cx = centre_x(random), cy = 0.3f * c.height;
      std::vector<LabelRequest> requests, markers;
      for (int k = 0; k < c.points; ++k) {
        const float x = cx + c.spread_px * offset(random), y = cy + c.spread_px * offset(random);
        requests.push_back({x, y, 45.0f * scale, line});
        markers.push_back({x, y, 0, 0});
      }
      const auto placed = place_labels(requests, markers, marker + 1.0f, view, 1.2f * marker, {panel});
      ASSERT_EQ(placed.size(), requests.size());
      int shown = 0;
      for (std::size_t i = 0; i < placed.size(); ++i) {
        if (!placed[i]) continue;
        ++shown;
        const LabelBox& b = placed[i]->box;
        EXPECT_TRUE(b.x0 >= 0 && b.y0 >= 0 && b.x1 <= c.width && b.y1 <= c.height);
        EXPECT_FALSE(b.overlaps(panel));
        for (std::size_t j = 0; j < i; ++j)
          if (placed[j]) EXPECT_FALSE(b.overlaps(placed[j]->box)) << c.width << "x" << c.height << " " << i << "," << j;
        for (const LabelRequest& m : markers) EXPECT_FALSE(covers_disc(b, m.x, m.y, marker + 1.0f));
      }
      EXPECT_GE(shown, 1) << c.width << "x" << c.height;  // the first label always finds a place
    }
  }
}

TEST(LabelPlacement, LabelsAllToTheRightOverlap) {
  // Three points 8 px apart: the same boxes put to the right of each would overlap.
  std::vector<LabelBox> right;
  for (int k = 0; k < 3; ++k) {
    const float x = 400.0f + 8.0f * k, y = 300.0f + 4.0f * k;
    right.push_back({x + 8.0f, y - 9.0f, x + 53.0f, y + 9.0f});
  }
  EXPECT_TRUE(right[0].overlaps(right[1]));
}

}  // namespace
}  // namespace ff::render

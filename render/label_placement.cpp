#include "render/label_placement.hpp"

#include <algorithm>
#include <cmath>

namespace ff::render {

namespace {

bool covers_disc(const LabelBox& b, float cx, float cy, float radius) {
  const float nx = std::clamp(cx, b.x0, b.x1), ny = std::clamp(cy, b.y0, b.y1);
  return (nx - cx) * (nx - cx) + (ny - cy) * (ny - cy) < radius * radius;
}

}  // namespace

std::vector<std::optional<PlacedLabel>> place_labels(const std::vector<LabelRequest>& requests,
                                                     const std::vector<LabelRequest>& markers, float marker_radius_px,
                                                     const PixelRect& bounds, float gap_px,
                                                     const std::vector<LabelBox>& keep_clear, int max_rings) {
  // The eight directions, best first: to the right (text reads away from the point), left,
  // above, below, then the diagonals.
  constexpr float kDirections[8][2] = {{1, 0}, {-1, 0}, {0, -1}, {0, 1}, {1, -1}, {-1, -1}, {1, 1}, {-1, 1}};
  std::vector<LabelBox> taken = keep_clear;
  std::vector<std::optional<PlacedLabel>> placed;
  for (const LabelRequest& r : requests) {
    std::optional<PlacedLabel> found;
    for (int ring = 0; ring < max_rings && !found; ++ring) {
      const float reach = gap_px + static_cast<float>(ring) * (r.height + gap_px);
      for (const auto& d : kDirections) {
        // The box's near edge or corner at `reach` from the point in direction d.
        const float x0 = d[0] > 0 ? r.x + reach : d[0] < 0 ? r.x - reach - r.width : r.x - 0.5f * r.width;
        const float y0 = d[1] > 0 ? r.y + reach : d[1] < 0 ? r.y - reach - r.height : r.y - 0.5f * r.height;
        const LabelBox box{x0, y0, x0 + r.width, y0 + r.height};
        if (box.x0 < bounds.x || box.y0 < bounds.y || box.x1 > bounds.x + bounds.width ||
            box.y1 > bounds.y + bounds.height)
          continue;
        if (std::any_of(taken.begin(), taken.end(), [&](const LabelBox& t) { return t.overlaps(box); })) continue;
        if (std::any_of(markers.begin(), markers.end(),
                        [&](const LabelRequest& m) { return covers_disc(box, m.x, m.y, marker_radius_px); }))
          continue;
        found = PlacedLabel{box, ring > 0};
        break;
      }
    }
    if (found) taken.push_back(found->box);
    placed.push_back(found);
  }
  return placed;
}

}  // namespace ff::render

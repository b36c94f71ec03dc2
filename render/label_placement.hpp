#pragma once
// Where the 3D view's labels go: next to the point they name (a satellite's marker, the middle of
// an inter-satellite line), never on one another, never on a marker, inside the view. Labels are
// placed in order (the first gets the best place): each tries eight places round its point
// (right, left, above, below and the diagonals) at a growing distance, and takes the first that
// is free; a label that finds no free place within max_rings is not drawn, so a crowded frame (a
// 320 x 180 one, a close pass seen from far) stays legible. A label pushed out beyond the first
// ring gets a leader line back to its point.
#include <optional>
#include <vector>

#include "render/pixel_rect.hpp"

namespace ff::render {

struct LabelBox {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // frame pixels, top-down
  bool overlaps(const LabelBox& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

struct LabelRequest {
  float x = 0, y = 0;           // the point named
  float width = 0, height = 0;  // the label's size
};

struct PlacedLabel {
  LabelBox box;
  bool leader = false;  // beyond the first ring: draw a line from the point to the box
};

// markers: the discs (centre, radius_px) no label may cover; keep_clear: boxes no label may
// overlap (a panel drawn over the view). gap_px: the distance between a point and its label on
// the first ring. One result per request, empty when it found no place.
std::vector<std::optional<PlacedLabel>> place_labels(const std::vector<LabelRequest>& requests,
                                                     const std::vector<LabelRequest>& markers, float marker_radius_px,
                                                     const PixelRect& bounds, float gap_px,
                                                     const std::vector<LabelBox>& keep_clear = {}, int max_rings = 4);

}  // namespace ff::render

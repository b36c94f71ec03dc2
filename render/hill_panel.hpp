#pragma once
// The co-rotating frame panel: the satellites in satellite 1's Hill frame (x radial, y
// along-track, z cross-track), seen from +z: along-track to the right, radial up (the paper's
// Fig. 1 convention, whose axes are named x along-track, y radial). The origin is satellite 1 or
// the barycentre (HillCentre).
//
// The scale is equal on both axes (km per pixel) and fits the current positions and the trails
// with a margin; a grid and a scale bar use a round length (1, 2 or 5 x 10^k km).
//
// With cross-track on (and a panel at least kCrossTrackMinPanelPx tall), a second plot below the
// first shows the cross-track motion: along-track to the right on the first plot's scale and
// columns (a satellite is straight below itself), cross-track up on a scale of its own that fits
// the cross-track offsets, with its own vertical scale bar. The cross-track motion of a formation
// is often far smaller or larger than its radial motion, which one equal scale would flatten.
#include <Eigen/Core>
#include <vector>

#include "render/label_batch.hpp"
#include "render/line_batch.hpp"
#include "render/marker_batch.hpp"
#include "render/pixel_rect.hpp"
#include "render/render_settings.hpp"
#include "render/text_renderer.hpp"
#include "render/trail_buffer.hpp"
#include "sim/snapshot.hpp"

namespace ff::render {

// Position of every satellite in satellite 1's Hill frame, km, relative to the centre:
// satellite1 uses snapshot.pairs[k - 2].hill (satellite 1 itself is at 0); barycentre computes
// the frame from r[0], v[0] and projects r_k - barycentre.
std::vector<Vec3> hill_positions_km(const Snapshot& snapshot, HillCentre centre);

// Sizes of the frame's graphics in pixels, scaled with the frame height.
struct FrameStyle {
  float font_px, line_px, trail_px, marker_px, marker_outline_px, pad_px;
  static FrameStyle for_height(int height_px);
};

// The renderer's 2D batches that the Hill panel writes its primitives into (frame pixels, top-down),
// drawn by FrameRenderer after the 3D view. Not the Dear ImGui overlay (overlay.hpp), drawn on top after draw().
struct OverlayLayers {
  LabelBatch& backgrounds;  // drawn first
  LineBatch& lines;
  MarkerBatch& markers;
  LabelBatch& labels;  // drawn last
  const TextRenderer& text;
};

// The smallest panel height (px) that holds both plots; below it the panel shows the first plot
// and says "cross-track not shown".
inline constexpr int kCrossTrackMinPanelPx = 200;

class HillPanel {
 public:
  HillPanel(HillCentre centre, double trail_length_tu) : centre_(centre), trail_length_tu_(trail_length_tu) {}

  // Takes the snapshot's positions and extends the trails.
  void push(const Snapshot& snapshot);
  // Places the panel in the frame (with the cross-track plot when asked and there is room) and
  // fits the scales to the current content.
  void layout(const PixelRect& panel, const FrameStyle& style, float title_height_px, bool cross_track = false);
  // Frame pixel (top-down, pixel centres at +0.5) of a point given in Hill components (km).
  Eigen::Vector2d to_pixel(const Vec3& hill_km) const;
  // Its pixel in the cross-track plot (along-track as to_pixel, cross-track up); only meaningful
  // while cross_track_shown().
  Eigen::Vector2d to_cross_track_pixel(const Vec3& hill_km) const;
  bool cross_track_shown() const { return cross_track_shown_; }
  const PixelRect& cross_track_plot() const { return cross_plot_; }
  double cross_track_km_per_px() const { return cross_km_per_px_; }
  double cross_track_grid_km() const { return cross_grid_km_; }

  const PixelRect& panel() const { return panel_; }
  const PixelRect& plot() const { return plot_; }
  double km_per_px() const { return km_per_px_; }
  double grid_km() const { return grid_km_; }
  const std::vector<Vec3>& positions_km() const { return positions_km_; }

  // Background, grid, axes, trails, markers, scale bar and labels. opaque: a split-view panel
  // (no 3D view behind it).
  void emit(OverlayLayers& layers, const FrameStyle& style, bool opaque) const;

 private:
  template <class ToPixel>
  void emit_motion(OverlayLayers& layers, const FrameStyle& style, ToPixel to_px) const;
  void emit_cross_track(OverlayLayers& layers, const FrameStyle& style) const;

  HillCentre centre_;
  double trail_length_tu_;
  std::vector<Vec3> positions_km_;
  std::vector<TrailBuffer> trails_;
  PixelRect panel_, plot_, cross_plot_;
  bool cross_track_shown_ = false;
  double km_per_px_ = 1.0, grid_km_ = 1.0, cross_km_per_px_ = 1.0, cross_grid_km_ = 1.0;
};

}  // namespace ff::render

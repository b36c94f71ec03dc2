#include "render/hill_panel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/palette.hpp"
#include "render/scale_bar.hpp"
#include "sim/units.hpp"

namespace ff::render {
namespace {

// The content fills at most 1 / fit_margin of the plot's half-width and half-height.
constexpr double fit_margin = 1.2;
// The plot spans at least +-0.5 km, so a single satellite or a collapsed formation has a scale.
constexpr double min_half_span_km = 0.5;

constexpr Colour panel_colour{0.035f, 0.045f, 0.08f, 1.0f};
constexpr Colour border_colour{0.45f, 0.5f, 0.6f, 0.9f};
constexpr Colour grid_colour{1.0f, 1.0f, 1.0f, 0.08f};
constexpr Colour axis_colour{1.0f, 1.0f, 1.0f, 0.4f};
constexpr Colour label_colour{0.9f, 0.92f, 0.95f, 1.0f};
constexpr Colour dim_label_colour{0.75f, 0.78f, 0.84f, 1.0f};

glm::vec3 at(const Eigen::Vector2d& p) { return {static_cast<float>(p.x()), static_cast<float>(p.y()), 0.0f}; }

// Grid lines step_x_px and step_y_px apart through `origin` within `plot`, the axes brighter.
void emit_grid(LineBatch& lines, const PixelRect& plot, const Eigen::Vector2d& origin, double step_x_px,
               double step_y_px) {
  const float px0 = static_cast<float>(plot.x), py0 = static_cast<float>(plot.y);
  const float px1 = px0 + static_cast<float>(plot.width), py1 = py0 + static_cast<float>(plot.height);
  const int nx = static_cast<int>(std::ceil(plot.width / step_x_px)),
            ny = static_cast<int>(std::ceil(plot.height / step_y_px));
  for (int i = -nx; i <= nx; ++i) {
    const float x = static_cast<float>(origin.x() + i * step_x_px);
    const Colour c = i == 0 ? axis_colour : grid_colour;
    if (x > px0 && x < px1) lines.add_segment({x, py0, 0}, c, {x, py1, 0}, c);
  }
  for (int j = -ny; j <= ny; ++j) {
    const float y = static_cast<float>(origin.y() + j * step_y_px);
    const Colour c = j == 0 ? axis_colour : grid_colour;
    if (y > py0 && y < py1) lines.add_segment({px0, y, 0}, c, {px1, y, 0}, c);
  }
}

}  // namespace

std::vector<Vec3> hill_positions_km(const Snapshot& snapshot, HillCentre centre) {
  const std::size_t n = snapshot.r.size();
  std::vector<Vec3> out(n, Vec3::Zero());
  if (centre == HillCentre::satellite1) {
    for (std::size_t k = 1; k < n; ++k) out[k] = units::earth_radius_km * snapshot.pairs[k - 1].hill;
    return out;
  }
  Vec3 barycentre = Vec3::Zero();
  for (const Vec3& r : snapshot.r) barycentre += r;
  barycentre /= static_cast<double>(n);
  const HillFrame frame = HillFrame::of(snapshot.r[0], snapshot.v[0]);
  for (std::size_t k = 0; k < n; ++k) out[k] = units::earth_radius_km * frame.components(snapshot.r[k] - barycentre);
  return out;
}

FrameStyle FrameStyle::for_height(int height_px) {
  const float s = static_cast<float>(height_px) / 720.0f;
  return {std::max(10.0f, std::round(15.0f * s)),
          std::max(1.0f, 1.25f * s),
          std::max(1.25f, 2.0f * s),
          std::max(3.5f, 6.5f * s),
          std::max(1.0f, 1.5f * s),
          std::max(3.0f, std::round(8.0f * s))};
}

void HillPanel::push(const Snapshot& snapshot) {
  positions_km_ = hill_positions_km(snapshot, centre_);
  if (trails_.size() != positions_km_.size()) trails_.assign(positions_km_.size(), TrailBuffer(trail_length_tu_));
  for (std::size_t k = 0; k < positions_km_.size(); ++k) trails_[k].push(snapshot.t_tu, positions_km_[k]);
}

void HillPanel::layout(const PixelRect& panel, const FrameStyle& style, float title_height_px, bool cross_track) {
  panel_ = panel;
  const int pad = static_cast<int>(style.pad_px);
  // Title row above the plot, scale-bar row below it, so neither covers the content.
  const int row = static_cast<int>(std::ceil(title_height_px));
  const int plots_height = std::max(1, panel.height - 2 * row), width = std::max(1, panel.width - 2 * pad);
  cross_track_shown_ = cross_track && panel.height >= kCrossTrackMinPanelPx;
  if (cross_track_shown_) {
    // Two thirds for the radial plot; then a row for the cross-track plot's axis label and the
    // plot. Both leave a column on the right for the cross-track scale bar and its length, so
    // that neither label nor bar covers a satellite, and both keep the same along-track axis.
    const int column = 4 * row;
    const int narrow = std::max(1, width - column);
    const int main_height = static_cast<int>(std::lround(0.64 * std::max(1, plots_height - row)));
    plot_ = {panel.x + pad, panel.y + row, narrow, std::max(1, main_height)};
    cross_plot_ = {panel.x + pad, plot_.y + plot_.height + row, narrow, std::max(1, plots_height - plot_.height - row)};
  } else {
    plot_ = {panel.x + pad, panel.y + row, width, plots_height};
    cross_plot_ = {};
  }
  double along = 0.0, radial = 0.0, cross = 0.0;
  const auto extend = [&](const Vec3& p) {
    radial = std::max(radial, std::abs(p.x()));
    along = std::max(along, std::abs(p.y()));
    cross = std::max(cross, std::abs(p.z()));
  };
  for (const Vec3& p : positions_km_) extend(p);
  for (const TrailBuffer& trail : trails_)
    for (const auto& s : trail.samples()) extend(s.p);
  const double half_w = 0.5 * plot_.width, half_h = 0.5 * plot_.height;
  km_per_px_ = fit_margin * std::max({along / half_w, radial / half_h, min_half_span_km / std::min(half_w, half_h)});
  grid_km_ = nice_length_at_most(0.3 * plot_.width * km_per_px_);
  if (cross_track_shown_) {
    const double cross_half_h = 0.5 * cross_plot_.height;
    cross_km_per_px_ = fit_margin * std::max(cross, min_half_span_km) / cross_half_h;
    // At least one grid line on each side of the axis.
    cross_grid_km_ = nice_length_at_most(0.45 * cross_plot_.height * cross_km_per_px_);
  }
}

Eigen::Vector2d HillPanel::to_pixel(const Vec3& hill_km) const {
  const double cx = plot_.x + 0.5 * plot_.width, cy = plot_.y + 0.5 * plot_.height;
  return {cx + hill_km.y() / km_per_px_, cy - hill_km.x() / km_per_px_};
}

Eigen::Vector2d HillPanel::to_cross_track_pixel(const Vec3& hill_km) const {
  const double cy = cross_plot_.y + 0.5 * cross_plot_.height;
  return {to_pixel(hill_km).x(), cy - hill_km.z() / cross_km_per_px_};
}

template <class ToPixel>
void HillPanel::emit_motion(OverlayLayers& layers, const FrameStyle& style, ToPixel to_px) const {
  // Relative-motion trails (fading towards the past) and the satellites.
  for (std::size_t k = 0; k < trails_.size(); ++k) {
    if (centre_ == HillCentre::satellite1 && k == 0) continue;  // satellite 1 stays at the origin
    const auto& samples = trails_[k].samples();
    const Rgb8 rgb = satellite_colour(k);
    for (std::size_t i = 1; i < samples.size(); ++i) {
      const Colour a = to_colour(rgb, 0.9f * static_cast<float>(trails_[k].freshness(samples[i - 1])));
      const Colour b = to_colour(rgb, 0.9f * static_cast<float>(trails_[k].freshness(samples[i])));
      layers.lines.add_segment(at(to_px(samples[i - 1].p)), a, at(to_px(samples[i].p)), b);
    }
  }
  if (centre_ == HillCentre::barycentre) {  // a small cross marks the barycentre
    const float c = 0.8f * style.marker_px;
    const Eigen::Vector2d o = to_px(Vec3::Zero());
    const float ox = static_cast<float>(o.x()), oy = static_cast<float>(o.y());
    layers.lines.add_segment({ox - c, oy, 0}, label_colour, {ox + c, oy, 0}, label_colour);
    layers.lines.add_segment({ox, oy - c, 0}, label_colour, {ox, oy + c, 0}, label_colour);
  }
  for (std::size_t k = 0; k < positions_km_.size(); ++k)
    layers.markers.add(at(to_px(positions_km_[k])), to_colour(satellite_colour(k)));
}

// The cross-track plot: its grid (the along-track lines of the plot above, cross-track lines at
// its own round length), axis label, motion, and a vertical scale bar at its right edge.
void HillPanel::emit_cross_track(OverlayLayers& layers, const FrameStyle& style) const {
  const PixelRect& r = cross_plot_;
  const Eigen::Vector2d origin = to_cross_track_pixel(Vec3::Zero());
  const double cross_grid_px = cross_grid_km_ / cross_km_per_px_;
  emit_grid(layers.lines, r, origin, grid_km_ / km_per_px_, cross_grid_px);
  // The axis label in the row above the plot, over a hairline that separates the plots.
  const float line_h = layers.text.line_height_px();
  const float top = static_cast<float>(r.y);
  layers.lines.add_segment({static_cast<float>(r.x), top - line_h, 0}, grid_colour,
                           {static_cast<float>(r.x + r.width), top - line_h, 0}, grid_colour);
  layers.text.add_text(layers.labels, static_cast<float>(origin.x()) + 4.0f, top - line_h, "\u2191 cross-track (km)",
                       dim_label_colour);
  emit_motion(layers, style, [this](const Vec3& p) { return to_cross_track_pixel(p); });

  // The vertical scale bar in the column right of the plot, centred on the axis, its length beside it.
  const float tick = 0.3f * line_h;
  const float bar_x = static_cast<float>(r.x + r.width) + 0.5f * style.pad_px + tick;
  const float half = 0.5f * static_cast<float>(cross_grid_px), mid = static_cast<float>(origin.y());
  layers.lines.add_segment({bar_x, mid - half, 0}, label_colour, {bar_x, mid + half, 0}, label_colour);
  layers.lines.add_segment({bar_x - tick, mid - half, 0}, label_colour, {bar_x + tick, mid - half, 0}, label_colour);
  layers.lines.add_segment({bar_x - tick, mid + half, 0}, label_colour, {bar_x + tick, mid + half, 0}, label_colour);
  layers.text.add_text(layers.labels, bar_x + tick + 0.5f * style.pad_px, mid - 0.5f * line_h,
                       format_km(cross_grid_km_), label_colour);
}

void HillPanel::emit(OverlayLayers& layers, const FrameStyle& style, bool opaque) const {
  const glm::vec2 white = layers.text.white_uv();
  const float x0 = static_cast<float>(panel_.x), y0 = static_cast<float>(panel_.y);
  const float x1 = x0 + static_cast<float>(panel_.width), y1 = y0 + static_cast<float>(panel_.height);
  Colour background = panel_colour;
  background.a = opaque ? 1.0f : 0.85f;
  layers.backgrounds.add_rect({x0, y0}, {x1, y1}, white, background);
  if (!opaque) {  // a hairline frame separates the inset from the 3D view
    const float w = 1.0f;
    layers.backgrounds.add_rect({x0, y0}, {x1, y0 + w}, white, border_colour);
    layers.backgrounds.add_rect({x0, y1 - w}, {x1, y1}, white, border_colour);
    layers.backgrounds.add_rect({x0, y0}, {x0 + w, y1}, white, border_colour);
    layers.backgrounds.add_rect({x1 - w, y0}, {x1, y1}, white, border_colour);
  }
  const float pad = style.pad_px;
  layers.text.add_text(layers.labels, x0 + pad, y0 + 0.5f * pad,
                       centre_ == HillCentre::satellite1 ? "Hill frame: sat 1" : "Hill frame: barycentre",
                       label_colour);

  // Grid at the scale-bar length, and the axes through the origin.
  const Eigen::Vector2d origin = to_pixel(Vec3::Zero());
  const double grid_px = grid_km_ / km_per_px_;
  const float px0 = static_cast<float>(plot_.x), py0 = static_cast<float>(plot_.y);
  const float px1 = px0 + static_cast<float>(plot_.width), py1 = py0 + static_cast<float>(plot_.height);
  emit_grid(layers.lines, plot_, origin, grid_px, grid_px);
  const float line_h = layers.text.line_height_px();
  layers.text.add_text(layers.labels, px1 - 2.0f, static_cast<float>(origin.y()) - line_h - 1.0f,
                       "along-track (km) \u2192", dim_label_colour, HAlign::right);
  layers.text.add_text(layers.labels, static_cast<float>(origin.x()) + 4.0f, py0 + 1.0f, "\u2191 radial (km)",
                       dim_label_colour);

  emit_motion(layers, style, [this](const Vec3& p) { return to_pixel(p); });
  if (cross_track_shown_) emit_cross_track(layers, style);

  // Scale bar in the row below the plot, its length to the right of it.
  const float bar_x0 = px0, bar_x1 = bar_x0 + static_cast<float>(grid_px);
  const float plots_bottom = cross_track_shown_ ? static_cast<float>(cross_plot_.y + cross_plot_.height) : py1;
  const float bar_y = std::round(plots_bottom + 0.5f * (y1 - plots_bottom)) + 0.5f;
  const float tick = 0.3f * line_h;
  layers.lines.add_segment({bar_x0, bar_y, 0}, label_colour, {bar_x1, bar_y, 0}, label_colour);
  layers.lines.add_segment({bar_x0, bar_y - tick, 0}, label_colour, {bar_x0, bar_y + tick, 0}, label_colour);
  layers.lines.add_segment({bar_x1, bar_y - tick, 0}, label_colour, {bar_x1, bar_y + tick, 0}, label_colour);
  const std::string bar_label = format_km(grid_km_);
  layers.text.add_text(layers.labels, bar_x1 + pad, bar_y - 0.5f * line_h, bar_label, label_colour);
  const char* note = "cross-track not shown";
  if (!cross_track_shown_ && bar_x1 + 3.0f * pad + layers.text.width_px(bar_label) + layers.text.width_px(note) < x1)
    layers.text.add_text(layers.labels, x1 - pad, bar_y - 0.5f * line_h, note, dim_label_colour, HAlign::right);
}

}  // namespace ff::render

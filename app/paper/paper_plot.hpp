#pragma once
// Figures of `formflight paper`, described as data (PlotSpec) and drawn with PLplot's cairo
// drivers: pngcairo for PNG, svgcairo for the vector copy. PLplot keeps global stream state and
// is not thread-safe: call render_figure from one thread only (the paper command plots on its
// main thread after the simulations).
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ff::paper {

struct Rgb {
  std::uint8_t r, g, b;
};

// One curve or cloud of points.
struct Series {
  explicit Series(std::string label_ = {}, Rgb color_ = {0, 0, 0}, bool points_ = false, double width_ = 1.5)
      : label(std::move(label_)), color(color_), points(points_), width(width_) {}
  std::string label;  // empty: not in the legend
  Rgb color{0, 0, 0};
  bool points = false;  // true: a symbol at each point, false: a polyline
  double width = 1.5;   // line width (points: symbol scale factor)
  bool dashed = false;
  std::vector<double> x, y;
  // Points only: a per-point symbol scale (empty: all `width`).
  std::vector<double> sizes;
  // Lines only: NaN in x or y breaks the polyline (so many curves can share one series).
};

// One panel: axes, labels with units, ticks and a legend.
struct PlotSpec {
  PlotSpec(std::string x, std::string y, std::string title_, std::vector<Series> series_ = {})
      : x_label(std::move(x)), y_label(std::move(y)), title(std::move(title_)), series(std::move(series_)) {}
  std::string x_label, y_label, title;
  std::vector<Series> series;
  bool equal_aspect = false;  // same scale on both axes (orbits)
  bool log_y = false;         // logarithmic y axis (lines only; y <= 0 breaks the line)
  // Axis limits; when x_min >= x_max (default) the range is the data's, padded by 4 %.
  double x_min = 0.0, x_max = 0.0, y_min = 0.0, y_max = 0.0;
  bool legend = true;
  bool legend_outside = false;
  double legend_headroom = 0.0;  // automatic y range: this fraction of it added on top, for the legend  // legend right
                                 // of the axes instead of inside the top-right corner
  bool zero_line = false;        // a thin horizontal line at y = 0
};

// A figure: one or more panels side by side.
struct Figure {
  Figure(std::string name_, std::string caption_, int width, int height)
      : name(std::move(name_)), caption(std::move(caption_)), width_px(width), height_px(height) {}
  std::string name;     // file stem: NAME.png and NAME.svg
  std::string caption;  // for the report (not drawn: the report holds the captions)
  int width_px = 1200, height_px = 700;
  std::vector<PlotSpec> panels;
};

// Throws std::runtime_error naming the driver and PLPLOT_DRV_DIR when PLplot lacks pngcairo or
// svgcairo (Debian package plplot-driver-cairo).
void require_plot_drivers();

// Draws the figure into dir/NAME.png (width_px x height_px) and dir/NAME.svg, each written to a
// temporary name and renamed when complete. Throws std::runtime_error (or IoError) on failure.
void render_figure(const Figure& figure, const std::filesystem::path& dir);

}  // namespace ff::paper

// PLplot rendering of the paper's figures (see paper_plot.hpp).
//
// Drivers. Debian's PLplot loads its device drivers at run time from
// /usr/lib/<triplet>/plplot5.15.0/drivers (cairo.so with cairo.driver_info, package
// plplot-driver-cairo), or from $PLPLOT_DRV_DIR when that is set. A missing driver would make
// plinit() prompt on stdin or exit the process, so require_plot_drivers() asks plgDevs() for the
// device list first and throws a clear error instead.
#include "app/paper/paper_plot.hpp"

#include <plplot/plplot.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

#include "app/io/atomic_file.hpp"

namespace ff::paper {
namespace {

bool device_available(const char* device) {
  // plgDevs fills caller-owned arrays; *count is their capacity on input, the device count on output.
  constexpr int kMaxDevices = 128;
  const char* menu_buf[kMaxDevices] = {};
  const char* name_buf[kMaxDevices] = {};
  const char** menu = menu_buf;
  const char** names = name_buf;
  int count = kMaxDevices;
  plgDevs(&menu, &names, &count);
  for (int k = 0; k < count; ++k)
    if (names[k] != nullptr && std::string(names[k]) == device) return true;
  return false;
}

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // Empty: [0, 1]; a single value: +-5 %; else 4 % of the range on each side.
  void pad() {
    if (!(lo <= hi)) lo = 0.0, hi = 1.0;
    if (hi - lo <= 0.0) {
      const double d = std::abs(lo) > 0.0 ? 0.05 * std::abs(lo) : 1.0;
      lo -= d, hi += d;
      return;
    }
    const double d = 0.04 * (hi - lo);
    lo -= d, hi += d;
  }
};

// Colour-map-0 indices: 0 background, 1 axes and text, 2 grid, 16 + k series k.
constexpr int kSeriesColorBase = 16;

double log_or_nan(double v) { return v > 0.0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN(); }

void draw_polyline(const Series& s, bool log_y) {
  std::vector<PLFLT> xs, ys;
  auto flush = [&] {
    if (xs.size() >= 2) plline(static_cast<PLINT>(xs.size()), xs.data(), ys.data());
    xs.clear(), ys.clear();
  };
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    const double x = s.x[k], y = log_y ? log_or_nan(s.y[k]) : s.y[k];
    if (!std::isfinite(x) || !std::isfinite(y)) {
      flush();
      continue;
    }
    xs.push_back(x), ys.push_back(y);
  }
  flush();
}

void draw_points(const Series& s) {
  for (std::size_t k = 0; k < s.x.size(); ++k) {
    if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
    plssym(0.0, s.sizes.empty() ? s.width : s.sizes[k]);
    PLFLT x = s.x[k], y = s.y[k];
    plpoin(1, &x, &y, 17);  // Hershey 17: a filled dot
  }
}

void draw_panel(const PlotSpec& p, int first_color) {
  Range xr, yr;
  for (const Series& s : p.series) {
    for (double x : s.x) xr.add(x);
    for (double y : s.y) yr.add(p.log_y ? log_or_nan(y) : y);
  }
  if (p.x_min < p.x_max) xr.lo = p.x_min, xr.hi = p.x_max;
  else xr.pad();
  if (p.y_min < p.y_max)
    yr.lo = p.log_y ? std::log10(p.y_min) : p.y_min, yr.hi = p.log_y ? std::log10(p.y_max) : p.y_max;
  else {
    yr.pad();
    yr.hi += p.legend_headroom * (yr.hi - yr.lo);
  }

  pladv(0);
  plschr(0.0, 0.95);
  // Plain numeric tick labels (up to 8 digits) rather than a separate "x10^k" factor.
  plsxax(8, 0);
  plsyax(8, 0);
  // The viewport leaves room for labels, and on the right for an outside legend.
  const double vx0 = 0.10, vx1 = p.legend_outside ? 0.68 : 0.97, vy0 = 0.15, vy1 = 0.90;
  plvpor(vx0, vx1, vy0, vy1);
  if (p.equal_aspect) {
    // Same km per mm on both axes: widen the data range of the axis that has room to spare, so
    // the axes still fill the viewport.
    PLFLT sx0, sx1, sy0, sy1;  // subpage in mm
    plgspa(&sx0, &sx1, &sy0, &sy1);
    const double w_mm = (vx1 - vx0) * (sx1 - sx0), h_mm = (vy1 - vy0) * (sy1 - sy0);
    const double per_mm = std::max((xr.hi - xr.lo) / w_mm, (yr.hi - yr.lo) / h_mm);
    const double xc = 0.5 * (xr.lo + xr.hi), yc = 0.5 * (yr.lo + yr.hi);
    xr.lo = xc - 0.5 * per_mm * w_mm, xr.hi = xc + 0.5 * per_mm * w_mm;
    yr.lo = yc - 0.5 * per_mm * h_mm, yr.hi = yc + 0.5 * per_mm * h_mm;
  }
  plwind(xr.lo, xr.hi, yr.lo, yr.hi);
  plcol0(2);
  plwidth(0.5);
  pllsty(1);
  plbox("g", 0.0, 0, p.log_y ? "gl" : "g", 0.0, 0);  // light grid first, under the data
  if (p.zero_line) {
    plcol0(1);
    plwidth(0.8);
    pljoin(xr.lo, 0.0, xr.hi, 0.0);
  }
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Series& s = p.series[k];
    plcol0(first_color + static_cast<int>(k));
    pllsty(s.dashed ? 2 : 1);
    if (s.points) {
      draw_points(s);
    } else {
      plwidth(s.width);
      draw_polyline(s, p.log_y);
    }
  }
  pllsty(1);
  plcol0(1);
  plwidth(1.2);
  plbox("bcnst", 0.0, 0, p.log_y ? "bcnstvl" : "bcnstv", 0.0, 0);
  pllab(p.x_label.c_str(), p.y_label.c_str(), p.title.c_str());

  std::vector<int> legend_series;
  for (std::size_t k = 0; k < p.series.size(); ++k)
    if (!p.series[k].label.empty()) legend_series.push_back(static_cast<int>(k));
  if (!p.legend || legend_series.empty()) return;
  const PLINT n = static_cast<PLINT>(legend_series.size());
  std::vector<PLINT> opts(n), text_colors(n, 1), line_colors(n), line_styles(n), symbol_colors(n), symbol_numbers(n, 1),
      box_colors(n, 0), box_patterns(n, 0);
  std::vector<PLFLT> line_widths(n), symbol_scales(n), box_scales(n, 0.0), box_line_widths(n, 0.0);
  std::vector<const char*> texts(n), symbols(n);
  for (PLINT j = 0; j < n; ++j) {
    const Series& s = p.series[legend_series[j]];
    const int color = first_color + legend_series[j];
    opts[j] = s.points ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE;
    texts[j] = s.label.c_str();
    line_colors[j] = symbol_colors[j] = color;
    line_styles[j] = s.dashed ? 2 : 1;
    line_widths[j] = std::max(2.0, s.width);
    symbol_scales[j] = 1.2;
    symbols[j] = "\u25cf";  // a filled circle (the cairo drivers draw Unicode text)
  }
  PLFLT legend_w = 0.0, legend_h = 0.0;
  plschr(0.0, 1.0);
  const PLINT position = p.legend_outside ? PL_POSITION_RIGHT | PL_POSITION_OUTSIDE
                                          : PL_POSITION_TOP | PL_POSITION_RIGHT | PL_POSITION_INSIDE;
  pllegend(&legend_w, &legend_h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, position,
           p.legend_outside ? 0.02 : 0.015, 0.015, 0.045, 0, 1, 1, 0, 0, n, opts.data(), 0.6, 1.0, 2.0, 0.0,
           text_colors.data(), texts.data(), box_colors.data(), box_patterns.data(), box_scales.data(),
           box_line_widths.data(), line_colors.data(), line_styles.data(), line_widths.data(), symbol_colors.data(),
           symbol_scales.data(), symbol_numbers.data(), symbols.data());
}

void render_with_device(const Figure& f, const char* device, const std::filesystem::path& temp_path) {
  PLINT stream = 0;
  plmkstrm(&stream);
  if (stream < 0) throw std::runtime_error("PLplot: no free plot stream");
  plsdev(device);
  plsfnam(temp_path.c_str());
  plspage(0.0, 0.0, f.width_px, f.height_px, 0, 0);
  plsetopt("drvopt", "text_anti_aliasing=2,graphics_anti_aliasing=2");  // pngcairo: smooth text and lines

  std::size_t colors = kSeriesColorBase;
  for (const PlotSpec& p : f.panels) colors += p.series.size();
  plscmap0n(static_cast<PLINT>(colors));
  plscol0(0, 255, 255, 255);
  plscol0(1, 0, 0, 0);
  plscol0(2, 215, 215, 215);
  for (PLINT k = 3; k < kSeriesColorBase; ++k) plscol0(k, 0, 0, 0);
  int next = kSeriesColorBase;
  for (const PlotSpec& p : f.panels)
    for (const Series& s : p.series) plscol0(next++, s.color.r, s.color.g, s.color.b);

  plssub(static_cast<PLINT>(f.panels.size()), 1);
  plinit();
  plfontld(1);
  plfont(1);
  int first = kSeriesColorBase;
  for (const PlotSpec& p : f.panels) {
    draw_panel(p, first);
    first += static_cast<int>(p.series.size());
  }
  plend1();
}

// cairo names each SVG surface "surfaceN" from a process-wide counter, so the same figure drawn
// later in a process would get other ids; renumber them in order of appearance (1, 2, ...).
std::string renumber_svg_surfaces(const std::string& svg) {
  static const std::string kPrefix = "surface";
  std::string out;
  std::vector<std::string> seen;
  std::size_t k = 0;
  while (k < svg.size()) {
    const std::size_t at = svg.find(kPrefix, k);
    if (at == std::string::npos) break;
    std::size_t end = at + kPrefix.size();
    while (end < svg.size() && svg[end] >= '0' && svg[end] <= '9') ++end;
    out.append(svg, k, end - k);
    if (end > at + kPrefix.size()) {
      const std::string id = svg.substr(at + kPrefix.size(), end - at - kPrefix.size());
      auto it = std::find(seen.begin(), seen.end(), id);
      if (it == seen.end()) it = seen.insert(seen.end(), id);
      out.resize(out.size() - id.size());
      out += std::to_string(it - seen.begin() + 1);
    }
    k = end;
  }
  out.append(svg, k, std::string::npos);
  return out;
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read the plot " + path.string());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

void require_plot_drivers() {
  for (const char* device : {"pngcairo", "svgcairo"}) {
    if (device_available(device)) continue;
    const char* dir = std::getenv("PLPLOT_DRV_DIR");
    throw std::runtime_error(std::string("PLplot has no '") + device +
                             "' device: install the Debian package plplot-driver-cairo" +
                             (dir ? std::string(" (PLPLOT_DRV_DIR is set to ") + dir + ")" : std::string()));
  }
}

void render_figure(const Figure& figure, const std::filesystem::path& dir) {
  struct Format {
    const char* device;
    const char* extension;
  };
  for (const Format format : {Format{"pngcairo", ".png"}, Format{"svgcairo", ".svg"}}) {
    // PLplot writes the file itself; it goes to a hidden temporary name, and its bytes are then
    // committed through AtomicFile (fsync + rename), so a final name only ever holds a whole plot.
    const auto temp = dir / ("." + figure.name + format.extension + ".plplot");
    render_with_device(figure, format.device, temp);
    std::string bytes = read_all(temp);
    std::filesystem::remove(temp);
    if (std::string(format.extension) == ".svg") bytes = renumber_svg_surfaces(bytes);
    if (bytes.empty()) throw IoError("PLplot wrote an empty " + std::string(format.extension) + " for " + figure.name);
    write_file_atomically(dir / (figure.name + format.extension), bytes);
  }
}

}  // namespace ff::paper

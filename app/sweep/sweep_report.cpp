#include "app/sweep/sweep_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "app/io/atomic_file.hpp"
#include "app/io/number_format.hpp"
#include "app/paper/paper_plot.hpp"
#include "app/paper/paper_report.hpp"
#include "app/sweep/sweep_plan.hpp"
#include "app/sweep/sweep_run.hpp"

namespace ff::sweep {

namespace {

using paper::Figure;
using paper::PlotSpec;
using paper::Rgb;
using paper::Series;

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(cell);
  return out;
}

// The metric columns by name, from the header of sweep_run.hpp.
std::size_t metric_column(const std::string& name) {
  const std::vector<std::string> header = split(metrics_header());
  return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
}

double number_or_nan(const std::string& text) {
  if (text.empty()) return std::nan("");
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  return *end == '\0' ? x : std::nan("");
}

const std::vector<std::string>& status_names() {
  static const std::vector<std::string> names{"bounded", "escaped", "collided", "impact", "integration_failed",
                                              "failed",  "missing"};
  return names;
}

const Rgb kPalette[] = {{31, 119, 180}, {214, 39, 40},  {44, 160, 44},   {148, 103, 189},
                        {255, 127, 14}, {23, 190, 207}, {127, 127, 127}, {188, 189, 34}};

struct MapAxis {
  std::string key;
  std::size_t column = 0;
  bool log = false;
  std::string label() const { return log ? "log10 " + key : key; }
};

std::string file_stem(const std::string& text) {
  std::string out;
  for (char c : text) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

// Whether every value of this column is a number and they are not all the same (maps need a
// numeric range), and, if so, whether a logarithmic axis suits it (positive, spanning more than
// a factor of 100).
bool numeric_axis(const CampaignResults& results, MapAxis& axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (const ResultRow& row : results.rows) {
    const toml::node& v = *row.values.get(axis.column);
    if (!v.is_number()) return false;
    const double x = v.value<double>().value_or(0.0);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  axis.log = lo > 0 && hi / lo > 100;
  return hi > lo;  // a single value is no axis (and an empty range would stall the plot's ticks)
}

double axis_value(const ResultRow& row, const MapAxis& axis) {
  const double x = row.values.get(axis.column)->value<double>().value_or(0.0);
  return axis.log ? std::log10(x) : x;
}

// Figures over one axis (x), with one curve per value of a second (y) when given.
std::vector<Figure> line_figures(const CampaignResults& results, const MapAxis& x, const MapAxis* y,
                                 const std::string& stem) {
  std::map<double, std::vector<const ResultRow*>> groups;  // by y value (one group without y)
  for (const ResultRow& row : results.rows) groups[y ? axis_value(row, *y) : 0.0].push_back(&row);
  struct Metric {
    const char* column;
    const char* label;
    const char* overlay;  // a theory column drawn dashed, or nullptr
  };
  const Metric metrics[] = {
      {"theta_amplitude_rad", "theta amplitude (rad)", nullptr},
      {"theta_period_tu", "theta period (tu); dashed: averaged theory", "theta_period_analytic_tu"},
      {"distance_min_km", "minimum separation (km)", nullptr},
      {"distance_max_km", "maximum separation (km)", nullptr},
      {"delta_v_mps_per_year", "thrust delta-v (m/s per year)", nullptr}};
  std::vector<Figure> out;
  for (const Metric& metric : metrics) {
    PlotSpec panel(x.label(), metric.label, metric.label);
    std::size_t g = 0;
    for (const auto& [y_value, rows] : groups) {
      const Rgb color = kPalette[g++ % std::size(kPalette)];
      std::string label = y ? y->label() + " = " + format_number(y_value) : "";
      Series s(label, color, false, 1.5);
      std::map<double, int> seen;
      for (const ResultRow* row : rows) ++seen[axis_value(*row, x)];
      s.points = std::any_of(seen.begin(), seen.end(), [](const auto& p) { return p.second > 1; });
      if (s.points) s.width = 0.6;
      Series theory(g == 1 ? "theory" : "", color, false, 1.0);
      theory.dashed = true;
      for (const ResultRow* row : rows) {
        const std::vector<std::string> cells = split(row->metrics);
        s.x.push_back(axis_value(*row, x));
        s.y.push_back(number_or_nan(cells[metric_column(metric.column)]));
        if (metric.overlay) {
          theory.x.push_back(axis_value(*row, x));
          theory.y.push_back(number_or_nan(cells[metric_column(metric.overlay)]));
        }
      }
      panel.series.push_back(std::move(s));
      if (metric.overlay) panel.series.push_back(std::move(theory));
    }
    panel.legend = groups.size() > 1 || metric.overlay;
    Figure f(stem + "__" + metric.column, metric.label, 900, 600);
    f.panels.push_back(std::move(panel));
    out.push_back(std::move(f));
  }
  return out;
}

// The status map: one symbol per run at (x, y) (or (x, status code) over one axis), coloured by status.
Figure status_figure(const CampaignResults& results, const MapAxis& x, const MapAxis* y, const std::string& stem) {
  PlotSpec panel(x.label(), y ? y->label() : "status (0 bounded, 1 escaped, 2 collided, 3 impact, 4+ failed)",
                 "status");
  const std::size_t column = metric_column("status");
  for (std::size_t s = 0; s < status_names().size(); ++s) {
    Series series(status_names()[s], kPalette[s % std::size(kPalette)], true, 1.0);
    for (const ResultRow& row : results.rows) {
      if (split(row.metrics)[column] != status_names()[s]) continue;
      series.x.push_back(axis_value(row, x));
      series.y.push_back(y ? axis_value(row, *y) : static_cast<double>(s));
    }
    if (!series.x.empty()) panel.series.push_back(std::move(series));
  }
  panel.legend_outside = true;
  Figure f(stem + "__status", "status of each run", 1000, 600);
  f.panels.push_back(std::move(panel));
  return f;
}

}  // namespace

std::string results_csv(const CampaignResults& results) {
  // Appended piece by piece (GCC 12 warns falsely, -Wrestrict, about "," + std::string at -O2).
  const auto cell = [](std::string& out, const std::string& text) {
    out += ',';
    out += text;
  };
  std::string out = "index,seed";
  for (const auto& key : results.keys) cell(out, csv_cell(key));
  cell(out, metrics_header());
  out += '\n';
  for (const ResultRow& row : results.rows) {
    out += std::to_string(row.index);
    cell(out, std::to_string(row.seed));
    for (std::size_t c = 0; c < results.keys.size(); ++c) cell(out, csv_cell(value_text(*row.values.get(c))));
    cell(out, row.metrics);
    out += '\n';
  }
  return out;
}

std::vector<std::string> write_maps(const SweepSpec& spec, const CampaignResults& results,
                                    const std::filesystem::path& maps_dir) {
  std::vector<MapSpec> maps = spec.maps;
  if (maps.empty() && !spec.table) {
    std::vector<std::string> grid;
    for (const Axis& a : spec.axes)
      if (is_grid(a.kind) && (a.kind == AxisKind::values ? a.values.size() : static_cast<std::size_t>(a.count)) > 1)
        grid.push_back(a.key);
    if (!grid.empty()) maps.push_back({grid[0], grid.size() > 1 ? grid[1] : ""});
  }
  std::vector<std::string> names;
  if (maps.empty() || results.rows.empty()) return names;
  paper::require_plot_drivers();
  std::error_code ec;
  std::filesystem::create_directories(maps_dir, ec);
  if (ec) throw IoError("cannot create " + maps_dir.string() + ": " + ec.message());
  for (const MapSpec& map : maps) {
    const auto column_of = [&](const std::string& key) {
      return static_cast<std::size_t>(std::find(results.keys.begin(), results.keys.end(), key) - results.keys.begin());
    };
    MapAxis x{map.x, column_of(map.x)}, y{map.y, map.y.empty() ? 0 : column_of(map.y)};
    if (!numeric_axis(results, x) || (!map.y.empty() && !numeric_axis(results, y))) continue;  // text axes: no map
    const std::string stem = file_stem(map.x) + (map.y.empty() ? "" : "__" + file_stem(map.y));
    std::vector<Figure> figures = line_figures(results, x, map.y.empty() ? nullptr : &y, stem);
    figures.push_back(status_figure(results, x, map.y.empty() ? nullptr : &y, stem));
    for (const Figure& f : figures) {
      paper::render_figure(f, maps_dir);
      names.push_back(f.name);
    }
  }
  return names;
}

void write_reports(const SweepSpec& spec, const CampaignResults& results, const std::vector<std::string>& maps,
                   const std::filesystem::path& dir) {
  std::map<std::string, long long> counts;
  const std::size_t column = metric_column("status");
  for (const ResultRow& row : results.rows) ++counts[split(row.metrics)[column]];
  std::string md = "# Campaign " + spec.file.filename().string() + "\n\n";
  md += "Base scenario: `" + spec.base.filename().string() + "`; " + std::to_string(results.rows.size()) +
        " runs; parameters: ";
  for (std::size_t k = 0; k < results.keys.size(); ++k) md += (k ? ", `" : "`") + results.keys[k] + "`";
  md += ".\n\n| status | runs |\n| --- | --- |\n";
  for (const auto& name : status_names())
    if (counts.count(name)) md += "| " + name + " | " + std::to_string(counts[name]) + " |\n";
  md += "\nEvery run's parameters and metrics: `results.csv`.\n";
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>Campaign " +
                     spec.file.filename().string() + "</title></head><body>\n<h1>Campaign " +
                     spec.file.filename().string() + "</h1>\n<p>" + std::to_string(results.rows.size()) +
                     " runs.</p>\n<table border=\"1\"><tr><th>status</th><th>runs</th></tr>\n";
  for (const auto& name : status_names())
    if (counts.count(name)) html += "<tr><td>" + name + "</td><td>" + std::to_string(counts[name]) + "</td></tr>\n";
  html += "</table>\n";
  if (!maps.empty()) md += "\n## Maps\n\n";
  for (const auto& name : maps) {
    md += "![" + name + "](maps/" + name + ".png)\n\n";
    std::ifstream in(dir / "maps" / (name + ".png"), std::ios::binary);
    std::ostringstream png;
    png << in.rdbuf();
    html += "<h2>" + name + "</h2>\n<img alt=\"" + name + "\" src=\"data:image/png;base64," + paper::base64(png.str()) +
            "\">\n";
  }
  html += "</body></html>\n";
  write_file_atomically(dir / "report.md", md);
  write_file_atomically(dir / "report.html", html);
}

}  // namespace ff::sweep

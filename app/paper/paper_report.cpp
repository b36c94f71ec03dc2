// The report writers (see paper_report.hpp). One list of blocks (headings, paragraphs, tables,
// figures) is rendered twice, as Markdown and as HTML, so the two reports cannot disagree.
#include "app/paper/paper_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "app/io/atomic_file.hpp"
#include "app/io/json_writer.hpp"

namespace ff::paper {
namespace {

struct Block {
  enum Kind { heading, paragraph, table, figure } kind;
  std::string text;                 // heading / paragraph / figure caption
  std::vector<std::string> header;  // table
  std::vector<std::vector<std::string>> rows;
  std::string figure_name;  // figure: file stem under figures/
};

Block text_block(Block::Kind kind, std::string text) {
  Block b;
  b.kind = kind;
  b.text = std::move(text);
  return b;
}

Block table_block(std::vector<std::string> header) {
  Block b = text_block(Block::table, "");
  b.header = std::move(header);
  return b;
}

Block figure_block(std::string caption, std::string name) {
  Block b = text_block(Block::figure, std::move(caption));
  b.figure_name = std::move(name);
  return b;
}

std::string fmt(const char* format, double v) {
  char text[64];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

std::string value_text(double v) {
  if (!std::isfinite(v)) return "n/a";
  return fmt("%.6g", v);
}

std::string difference_text(const Comparison& c) {
  if (!std::isfinite(c.difference)) return "n/a";
  return c.relative ? fmt("%+.2f %%", 100.0 * c.difference) : fmt("%+.3g", c.difference);
}

std::string tolerance_text(const Comparison& c) {
  if (std::isinf(c.tolerance)) return "none (contrast)";
  return c.relative ? fmt("%g %%", 100.0 * c.tolerance) : fmt("%g", c.tolerance);
}

std::string reference_text(const Comparison& c) {
  const std::string number = value_text(c.reference);
  return c.paper_text == number ? number : c.paper_text + " (" + number + ")";
}

std::vector<Block> blocks(const ReportInput& in) {
  std::vector<Block> b;
  b.push_back(text_block(Block::heading,
                         "formflight paper: Mikkola & Prioroc, \"Quasi-satellite dynamics in formation flight\""));
  b.push_back(text_block(
      Block::paragraph,
      std::string(in.quick ? "Quick run (--quick): the long experiments are shortened to 1e4 tu (3.4 months) "
                             "instead of the paper's 1e5 tu (2.6 years); every figure is still drawn. "
                           : "Full run: the paper's experiments over 1e5 tu (2.6 years). ") +
          "All runs: a = 7000 km, delta_a = 1 km, e = 0.01, omega of satellite k + (k-1) 360/N deg and M - "
          "(k-1) 360/N deg (mean longitudes equal at the start), constant repulsive thrusters eps = 1e-6 g "
          "(R12 = eps Delta) unless stated. Units: R_E = 6378.137 km, 1 tu = 806.811 s, 1 day = 107.088 tu. "
          "Wall times are in timings.json (they vary from run to run; this file does not)."));

  b.push_back(text_block(Block::heading, "The paper's numbers against this tool's"));
  Block t = table_block({"quantity", "paper", "this tool", "difference", "tolerance", "within", "why this tolerance",
                         "integrator, tolerance, model, span"});
  int failed = 0;
  for (const Comparison& c : in.comparisons) {
    if (!c.pass) ++failed;
    t.rows.push_back({c.quantity, reference_text(c), value_text(c.ours), difference_text(c), tolerance_text(c),
                      c.pass ? "yes" : "NO", c.tolerance_reason, c.basis});
  }
  b.push_back(t);
  b.push_back(text_block(Block::paragraph, failed == 0
                                               ? "Every number is within its tolerance."
                                               : fmt("%.0f number(s) outside their tolerance (marked NO).", failed)));

  b.push_back(text_block(Block::heading, "Inclinations (36x36 + Sun + Moon, two thrusters)"));
  Block inc = table_block({"i (deg)", "status", "theta period (tu)", "analytic (tu)", "difference",
                           "theta amplitude (rad)", "max abs theta (rad)", "etilde mean", "etilde (max-min)/mean",
                           "separation min..max (km)", "integrator, tolerance, model, span"});
  for (const InclinationRow& r : in.inclinations)
    inc.rows.push_back({fmt("%.0f", r.i_deg), r.status, fmt("%.2f", r.period_tu), fmt("%.2f", r.period_analytic_tu),
                        fmt("%+.2f %%", 100.0 * r.period_difference), fmt("%.5f", r.amplitude_rad),
                        fmt("%.5f", r.theta_max_abs_rad), fmt("%.6f", r.etilde_mean), fmt("%.4f", r.etilde_variation),
                        fmt("%.1f", r.distance_min_km) + " .. " + fmt("%.1f", r.distance_max_km), r.basis});
  b.push_back(inc);

  b.push_back(text_block(Block::heading, "Experiments: cost"));
  Block cost = table_block({"experiment", "what", "integrator", "tolerance", "span (tu)", "status", "force evaluations",
                            "steps", "relative-orbit curves"});
  for (const ExperimentResult& r : in.results)
    cost.rows.push_back({r.spec.id, r.spec.title, r.integrator, fmt("%.0e", r.spec.tolerance),
                         fmt("%.0f", r.spec.duration_tu), r.status,
                         fmt("%.0f", static_cast<double>(r.force_evaluations)),
                         fmt("%.0f", static_cast<double>(r.steps)), fmt("%.0f", static_cast<double>(r.curves.size()))});
  b.push_back(cost);
  b.push_back(
      text_block(Block::paragraph,
                 "One force evaluation is the accelerations of all satellites of a run at one instant. Run times (wall "
                 "seconds per experiment and in total) are in timings.json."));

  b.push_back(text_block(Block::heading, "Figures"));
  for (const Figure& f : in.figures) b.push_back(figure_block(f.caption, f.name));
  return b;
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read " + path.string());
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 3 <= bytes.size(); k += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[k]) << 16) | (static_cast<unsigned char>(bytes[k + 1]) << 8) |
                       static_cast<unsigned char>(bytes[k + 2]);
    out += kAlphabet[(v >> 18) & 63], out += kAlphabet[(v >> 12) & 63], out += kAlphabet[(v >> 6) & 63],
        out += kAlphabet[v & 63];
  }
  const std::size_t rest = bytes.size() - k;
  if (rest > 0) {
    unsigned v = static_cast<unsigned char>(bytes[k]) << 16;
    if (rest == 2) v |= static_cast<unsigned char>(bytes[k + 1]) << 8;
    out += kAlphabet[(v >> 18) & 63], out += kAlphabet[(v >> 12) & 63];
    out += rest == 2 ? kAlphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string report_markdown(const ReportInput& in) {
  std::string out;
  bool first_heading = true;
  for (const Block& b : blocks(in)) {
    switch (b.kind) {
      case Block::heading:
        out += (first_heading ? "# " : "\n## ") + b.text + "\n\n";
        first_heading = false;
        break;
      case Block::paragraph: out += b.text + "\n\n"; break;
      case Block::table: {
        auto row = [&out](const std::vector<std::string>& cells) {
          out += "|";
          for (const std::string& c : cells) {
            out += ' ';
            out += md_cell(c);
            out += " |";
          }
          out += "\n";
        };
        row(b.header);
        out += "|";
        for (std::size_t k = 0; k < b.header.size(); ++k) out += "---|";
        out += "\n";
        for (const auto& r : b.rows) row(r);
        out += "\n";
        break;
      }
      case Block::figure:
        out += "![" + b.figure_name + "](figures/" + b.figure_name + ".png)\n\n" + b.text + " Vector copy: [figures/" +
               b.figure_name + ".svg](figures/" + b.figure_name + ".svg).\n\n";
        break;
    }
  }
  return out;
}

std::string report_html(const ReportInput& in) {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>formflight paper</title>\n"
      "<style>\nbody{font-family:sans-serif;max-width:1400px;margin:2em auto;padding:0 1em;line-height:1.4}\n"
      "table{border-collapse:collapse;margin:1em 0;font-size:0.9em}\n"
      "th,td{border:1px solid #bbb;padding:0.3em 0.5em;text-align:left;vertical-align:top}\nth{background:#eee}\n"
      "figure{margin:2em 0}\nimg{max-width:100%;border:1px solid #ddd}\nfigcaption{max-width:60em}\n</style>\n"
      "</head>\n<body>\n";
  bool first_heading = true;
  for (const Block& b : blocks(in)) {
    switch (b.kind) {
      case Block::heading:
        out += (first_heading ? "<h1>" : "<h2>") + html_escape(b.text) + (first_heading ? "</h1>\n" : "</h2>\n");
        first_heading = false;
        break;
      case Block::paragraph: out += "<p>" + html_escape(b.text) + "</p>\n"; break;
      case Block::table:
        out += "<table>\n<tr>";
        for (const std::string& h : b.header) out += "<th>" + html_escape(h) + "</th>";
        out += "</tr>\n";
        for (const auto& r : b.rows) {
          out += "<tr>";
          for (const std::string& c : r) out += "<td>" + html_escape(c) + "</td>";
          out += "</tr>\n";
        }
        out += "</table>\n";
        break;
      case Block::figure:
        out += "<figure id=\"" + b.figure_name + "\">\n<img alt=\"" + b.figure_name +
               "\" src=\"data:image/png;base64," + base64(read_file(in.figures_dir / (b.figure_name + ".png"))) +
               "\">\n<figcaption>" + html_escape(b.text) + "</figcaption>\n</figure>\n";
        break;
    }
  }
  return out + "</body>\n</html>\n";
}

std::string timings_json(const ReportInput& in, double total_wall_seconds, int jobs) {
  JsonWriter w;
  w.begin_object()
      .value("quick", in.quick)
      .value("jobs", static_cast<long long>(jobs))
      .value("wall_seconds", total_wall_seconds);
  w.begin_array("experiments");
  for (const ExperimentResult& r : in.results)
    w.begin_object()
        .value("id", r.spec.id)
        .value("wall_seconds", r.wall_seconds)
        .value("force_evaluations", static_cast<unsigned long long>(r.force_evaluations))
        .value("steps", static_cast<unsigned long long>(r.steps))
        .value("duration_tu", r.spec.duration_tu)
        .end_object();
  w.end_array().end_object();
  return w.str();
}

}  // namespace ff::paper

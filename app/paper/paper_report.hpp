#pragma once
// The report of `formflight paper`: report.md (figures linked), report.html (figures embedded as
// base64 data URIs, so the file stands alone) and timings.json (wall times, the only part that
// changes from run to run; report.md and report.html are byte-for-byte deterministic).
#include <filesystem>
#include <string>
#include <vector>

#include "app/paper/paper_experiments.hpp"
#include "app/paper/paper_findings.hpp"
#include "app/paper/paper_plot.hpp"

namespace ff::paper {

struct ReportInput {
  bool quick = false;
  std::vector<ExperimentResult> results;
  std::vector<Comparison> comparisons;
  std::vector<InclinationRow> inclinations;
  std::vector<Figure> figures;        // already rendered into figures_dir
  std::filesystem::path figures_dir;  // DIR/figures
};

std::string report_markdown(const ReportInput& in);
// Reads the PNGs from in.figures_dir. Throws IoError when one cannot be read.
std::string report_html(const ReportInput& in);
std::string timings_json(const ReportInput& in, double total_wall_seconds, int jobs);

// RFC 4648 base64 of bytes (for the data URIs).
std::string base64(std::string_view bytes);

}  // namespace ff::paper

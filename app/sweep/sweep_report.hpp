#pragma once
// What `collect` writes from the finished runs: results.csv (one row per run in index order:
// index, seed, the parameter values, then the metrics of sweep_run.hpp), the stability maps in
// maps/ (PLplot, as `formflight paper` draws) and report.md / report.html. Every byte follows
// from the plan and the runs' row files: no dates, no wall times.
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "app/sweep/sweep_spec.hpp"

namespace ff::sweep {

struct ResultRow {
  long long index = 0;
  std::uint64_t seed = 0;
  toml::array values;
  std::string metrics;  // the metric cells (sweep_run.hpp), without a newline
};

struct CampaignResults {
  std::vector<std::string> keys;
  std::vector<ResultRow> rows;
};

std::string results_csv(const CampaignResults& results);
// Draws the maps of spec.maps (or, when it has none, over the first one or two grid axes).
// Returns the figure names (maps/NAME.png, maps/NAME.svg). Throws std::runtime_error.
std::vector<std::string> write_maps(const SweepSpec& spec, const CampaignResults& results,
                                    const std::filesystem::path& maps_dir);
// report.md and report.html (the maps embedded) in dir.
void write_reports(const SweepSpec& spec, const CampaignResults& results, const std::vector<std::string>& maps,
                   const std::filesystem::path& dir);

}  // namespace ff::sweep

#pragma once
// One run of a campaign, in process: the same loop as `formflight run` without its checkpoints
// (a campaign's unit of restart is the run), writing runs/NNNNNN/summary.json (and
// timeseries.csv when the sweep asks) and returning the row of results.csv.
#include <filesystem>
#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"
#include "app/sweep/sweep_spec.hpp"
#include "sim/diagnostics/run_statistics.hpp"

namespace ff::sweep {

struct RunMetrics {
  std::string status;      // the status column: classify_run
  std::string sim_status;  // summary.json's status: ok, impact, non_finite, step_collapse, hyperbolic
  double t_end_tu = 0;
  double theta_amplitude_rad = 0, theta_period_tu = 0, theta_period_analytic_tu = 0;
  double distance_min_km = 0, distance_max_km = 0;  // over every pair (1, k)
  double delta_v_mps_per_year = 0;                  // thrust delta-v of all thrusters, per Julian year
  unsigned long long steps = 0;
};

// The status column, from summary.json's status and the pairs' separations (the one place that
// maps them): impact (a satellite hit the Earth), escaped (an orbit became hyperbolic or a
// separation exceeded escape_km), collided (the run's collision event, or a separation below
// collide_km), bounded (none of these), integration_failed (non-finite state or step-size
// collapse).
std::string classify_run(const std::string& sim_status, const std::vector<PairSummary>& pairs, const SweepSpec& spec);

// Runs `scenario` and writes its outputs into run_dir (created). Throws IoError or
// std::invalid_argument (a set-up the simulation refuses).
RunMetrics execute_run(const Scenario& scenario, const SweepSpec& spec, const std::filesystem::path& run_dir);

// results.csv's metric columns, and one run's cells (shortest round-trip numbers).
std::string metrics_header();
std::string metrics_cells(const RunMetrics& m);
// The cells of a run that has no result (missing or failed): status, then empty metrics.
std::string empty_metrics_cells(const std::string& status);

}  // namespace ff::sweep

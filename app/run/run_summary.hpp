#pragma once
// summary.json of a run (docs/OUTPUTS.md), shared by `formflight run` and the runs of a campaign.
#include <cstddef>
#include <string>
#include <vector>

#include "app/run/run_end.hpp"
#include "app/scenario/scenario.hpp"
#include "sim/diagnostics/run_statistics.hpp"
#include "sim/simulation.hpp"

namespace ff {

// The pair statistics with the prediction from the initial states beside them.
std::vector<PairSummary> pair_summaries(const RunStatistics& stats, const SimulationSetup& setup);

std::string summary_json(const Scenario& scenario, const Simulation& sim, const RunEnd& end,
                         const std::vector<PairSummary>& pairs, double wall_seconds, std::size_t samples,
                         double t_end_tu);

}  // namespace ff

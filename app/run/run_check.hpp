#pragma once
// `formflight run --check`: reruns a scenario at a tighter tolerance and with the other
// integrator and reports how far the answer moved (app/run/run_check.cpp, docs/OUTPUTS.md).
#include <filesystem>

#include "app/scenario/scenario.hpp"

namespace ff {

// Prints the table, writes out_dir/check.json; returns kExitOk when converged within the stated
// bounds, kExitNotConverged when not, kExitBadInput or kExitFailure as `run` does.
int run_check(const Scenario& scenario, const std::filesystem::path& out_dir, bool quiet, bool force);

}  // namespace ff

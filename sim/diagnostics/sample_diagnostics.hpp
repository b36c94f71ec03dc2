#pragma once
// The diagnostics of one sample of a run: each satellite's elements and each pair (1, k)'s
// theta, etilde, distance and Hill-frame position (the rows of timeseries.csv).
#include <vector>

#include "sim/diagnostics/relative_motion.hpp"
#include "sim/formation_state.hpp"

namespace ff {

// The diagnostics of one sample: every satellite, and every pair (1, k), k >= 2.
struct SampleDiagnostics {
  double t_tu = 0.0;
  std::vector<SatelliteDiagnostics> satellites;
  std::vector<PairDiagnostics> pairs;  // pairs[k - 2] is the pair (1, k)
};

// Throws std::domain_error when a satellite is not on an elliptic orbit.
SampleDiagnostics diagnose(const FormationState& state);

}  // namespace ff

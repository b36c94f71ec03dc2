#include "sim/diagnostics/sample_diagnostics.hpp"

namespace ff {

SampleDiagnostics diagnose(const FormationState& state) {
  SampleDiagnostics d;
  d.t_tu = state.t_tu;
  d.satellites.reserve(state.size());
  for (std::size_t k = 0; k < state.size(); ++k) d.satellites.push_back(satellite_diagnostics(state.r[k], state.v[k]));
  for (std::size_t k = 1; k < state.size(); ++k)
    d.pairs.push_back(pair_diagnostics(state.r[0], state.v[0], d.satellites[0], state.r[k], d.satellites[k]));
  return d;
}

}  // namespace ff

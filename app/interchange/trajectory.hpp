#pragma once
// The sampled states of a run, kept for the trajectory files (OEM, CZML): for each sample time
// the inertial (GCRF-aligned, sim/ephemeris/reference_frame.hpp) positions and velocities of all
// satellites in paper units. A 1e5 tu run sampled at 0.5 tu keeps 2e5 samples, 9.6 MB per
// satellite; runs keep one only when a trajectory file was asked for.
#include <cstddef>
#include <vector>

#include "sim/formation_state.hpp"
#include "sim/model_config.hpp"

namespace ff {

struct Trajectory {
  Epoch epoch;  // the scenario epoch, t_tu = 0
  std::size_t satellites = 0;
  std::vector<double> t_tu;
  std::vector<Vec3> r;  // r[sample * satellites + k], R_E
  std::vector<Vec3> v;  // R_E / tu

  std::size_t samples() const { return t_tu.size(); }
  const Vec3& position(std::size_t sample, std::size_t k) const { return r[sample * satellites + k]; }
  const Vec3& velocity(std::size_t sample, std::size_t k) const { return v[sample * satellites + k]; }

  // Appends a state; the first fixes the satellite count. Times must increase (a repeated time,
  // as when a run ends on a sample, is dropped).
  void add(const FormationState& state) {
    if (t_tu.empty()) satellites = state.size();
    if (!t_tu.empty() && !(state.t_tu > t_tu.back())) return;
    t_tu.push_back(state.t_tu);
    r.insert(r.end(), state.r.begin(), state.r.end());
    v.insert(v.end(), state.v.begin(), state.v.end());
  }
};

}  // namespace ff

#pragma once
// The coupled state of all satellites of a formation at one instant.
// Positions and velocities are in the inertial geocentric frame (axes of the J2000/GCRS
// equator and equinox; precession and nutation are not modelled), paper units.
#include <cstddef>
#include <vector>

#include "sim/vec3.hpp"

namespace ff {

struct FormationState {
  double t_tu = 0.0;    // time since the scenario epoch (TT)
  std::vector<Vec3> r;  // r[k]: position of satellite k (R_E)
  std::vector<Vec3> v;  // v[k]: velocity of satellite k (R_E / tu)

  std::size_t size() const { return r.size(); }
};

}  // namespace ff

#pragma once
// The paper's relative-motion diagnostics of a pair of satellites (1, k).
#include "sim/formation_state.hpp"
#include "sim/vec3.hpp"

namespace ff {

// Orthonormal co-rotating (Hill, RSW) frame of a satellite: x radial (along r), z along the
// orbit normal r x v, y = z x x (along-track, in the direction of motion for a circular orbit).
struct HillFrame {
  Vec3 x_radial, y_along_track, z_cross_track;
  static HillFrame of(const Vec3& r, const Vec3& v);
  // Components of an inertial vector in this frame.
  Vec3 components(const Vec3& vec_inertial) const {
    return {x_radial.dot(vec_inertial), y_along_track.dot(vec_inertial), z_cross_track.dot(vec_inertial)};
  }
};

struct PairDiagnostics {
  double theta_rad = 0.0;    // lambda_k - lambda_1 wrapped to (-pi, pi]
  double etilde = 0.0;       // |e_k - e_1|
  double distance = 0.0;     // |r_k - r_1| (R_E)
  Vec3 hill = Vec3::Zero();  // r_k - r_1 in satellite 1's Hill frame (R_E)
};

struct SatelliteDiagnostics {
  double a = 0.0;           // osculating semi-major axis (R_E), from vis-viva with mu = 1
  double e = 0.0;           // |e| of the eccentricity vector
  double lambda_rad = 0.0;  // mean longitude in [0, 2 pi)
  Vec3 e_vec = Vec3::Zero();
};

// Osculating two-body quantities (mu = 1). Throws std::domain_error for a non-elliptic state.
SatelliteDiagnostics satellite_diagnostics(const Vec3& r, const Vec3& v);
PairDiagnostics pair_diagnostics(const Vec3& r1, const Vec3& v1, const SatelliteDiagnostics& d1, const Vec3& rk,
                                 const SatelliteDiagnostics& dk);

// The position of satellite k relative to `centre` in the Hill frame of satellite `frame_of`.
Vec3 hill_position(const FormationState& s, std::size_t frame_of, const Vec3& centre, std::size_t k);
// The barycentre of all satellites (equal masses), for the paper's Fig. 12 view.
Vec3 barycentre(const FormationState& s);

}  // namespace ff

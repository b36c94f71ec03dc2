#include "sim/diagnostics/relative_motion.hpp"

#include "sim/kepler.hpp"

namespace ff {

HillFrame HillFrame::of(const Vec3& r, const Vec3& v) {
  HillFrame f;
  f.x_radial = r.normalized();
  f.z_cross_track = r.cross(v).normalized();
  f.y_along_track = f.z_cross_track.cross(f.x_radial);
  return f;
}

SatelliteDiagnostics satellite_diagnostics(const Vec3& r, const Vec3& v) {
  SatelliteDiagnostics d;
  d.e_vec = eccentricity_vector(r, v);
  d.e = d.e_vec.norm();
  d.a = semi_major_axis(r, v);
  d.lambda_rad = mean_longitude(r, v);  // checks that the orbit is elliptic
  return d;
}

PairDiagnostics pair_diagnostics(const Vec3& r1, const Vec3& v1, const SatelliteDiagnostics& d1, const Vec3& rk,
                                 const SatelliteDiagnostics& dk) {
  PairDiagnostics p;
  p.theta_rad = wrap_pi(dk.lambda_rad - d1.lambda_rad);
  p.etilde = (dk.e_vec - d1.e_vec).norm();
  const Vec3 dr = rk - r1;
  p.distance = dr.norm();
  p.hill = HillFrame::of(r1, v1).components(dr);
  return p;
}

Vec3 hill_position(const FormationState& s, std::size_t frame_of, const Vec3& centre, std::size_t k) {
  return HillFrame::of(s.r[frame_of], s.v[frame_of]).components(s.r[k] - centre);
}

Vec3 barycentre(const FormationState& s) {
  Vec3 sum = Vec3::Zero();
  for (const auto& r : s.r) sum += r;
  return sum / static_cast<double>(s.r.size());
}

}  // namespace ff

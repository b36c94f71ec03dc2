#pragma once
// The two-satellite J2 comparison of gauss_jackson8 against dop853 (tight).
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "sim/force_model.hpp"
#include "sim/gravity/j2_gravity.hpp"
#include "sim/gravity/point_mass.hpp"
#include "support/integrator_test_support.hpp"

namespace ff::test {

inline std::unique_ptr<ForceSum> earth_j2() {
  auto model = std::make_unique<ForceSum>();
  model->add(std::make_unique<PointMass>());
  model->add(std::make_unique<J2Gravity>());
  return model;
}

// The paper's recipe for two satellites: a = 7000 / 7001 km, e = 0.01, i = 30 deg, the second
// with omega + 180 deg and M - 180 deg.
inline FormationState paper_pair() {
  KeplerElements a;
  a.a = units::km_to_re(7000.0);
  a.e = 0.01;
  a.i_rad = 30.0 * units::deg;
  KeplerElements b = a;
  b.a = units::km_to_re(7001.0);
  b.argp_rad += units::pi;
  b.mean_anomaly_rad -= units::pi;
  return state_from_elements({a, b});
}

struct Agreement {
  double position_m = 0.0;     // max over satellites of |r - r_ref|
  double along_track_m = 0.0;  // max over satellites of the component along v_ref
  double separation_m = 0.0;   // |(r_2 - r_1) - (r_2 - r_1)_ref|
};

inline Agreement agreement(const FormationState& x, const FormationState& ref) {
  Agreement a;
  const double m = units::earth_radius_km * 1000.0;
  for (std::size_t k = 0; k < x.r.size(); ++k) {
    const Vec3 d = x.r[k] - ref.r[k];
    a.position_m = std::max(a.position_m, d.norm() * m);
    a.along_track_m = std::max(a.along_track_m, std::abs(d.dot(ref.v[k].normalized())) * m);
  }
  a.separation_m = ((x.r[1] - x.r[0]) - (ref.r[1] - ref.r[0])).norm() * m;
  return a;
}

// Runs `method` at `tolerance` (or with gauss_jackson8's step fixed to steps_per_rev per
// revolution of the first satellite) on the paper pair with J2 to t_tu. Empty on failure.
inline FormationState run_pair(const std::string& method, double tolerance, double t_tu,
                               std::uint64_t* evaluations = nullptr, double steps_per_rev = 0.0) {
  const auto model = earth_j2();
  Acceleration f(*model);
  IntegratorOptions options;
  options.tolerance = tolerance;
  if (steps_per_rev > 0.0) options.initial_step_tu = period_tu(units::km_to_re(7000.0)) / steps_per_rev;
  auto integrator = make_integrator(method, f, paper_pair(), options);
  FormationState out;
  if (integrator->advance_to(t_tu, out) != RunStatus::ok) out.r.clear();
  if (evaluations) *evaluations = f.evaluations();
  return out;
}

}  // namespace ff::test

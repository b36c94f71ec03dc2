#pragma once
// Helpers shared by the integrator tests: analytic two-body references, error measures and
// the checking functions that both the real tests and their deliberately-failing variants use.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/acceleration.hpp"
#include "sim/formation_state.hpp"
#include "sim/gravity/point_mass.hpp"
#include "sim/integrators/integrator.hpp"
#include "sim/kepler.hpp"
#include "sim/units.hpp"

namespace ff::test {

inline FormationState state_from(const std::vector<CartesianState>& satellites, double t_tu = 0.0) {
  FormationState s;
  s.t_tu = t_tu;
  for (const CartesianState& c : satellites) {
    s.r.push_back(c.r);
    s.v.push_back(c.v);
  }
  return s;
}

inline FormationState state_from_elements(const std::vector<KeplerElements>& elements, double mu = 1.0) {
  std::vector<CartesianState> c;
  for (const KeplerElements& el : elements) c.push_back(elements_to_state(el, mu));
  return state_from(c);
}

// The analytic two-body state after dt_tu: advance the mean anomaly by n dt.
inline CartesianState kepler_after(const KeplerElements& el, double dt_tu, double mu = 1.0) {
  KeplerElements later = el;
  later.mean_anomaly_rad += std::sqrt(mu / (el.a * el.a * el.a)) * dt_tu;
  return elements_to_state(later, mu);
}

inline double period_tu(double a, double mu = 1.0) { return units::two_pi * std::sqrt(a * a * a / mu); }

// |x - reference| <= tolerance * scale: the check shared by tests and their failing variants.
inline bool within(const Vec3& x, const Vec3& reference, double tolerance, double scale = 1.0) {
  return (x - reference).norm() <= tolerance * scale;
}

// Least-squares slope of log(y) against log(x).
inline double log_log_slope(std::span<const double> x, std::span<const double> y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Two states are bitwise identical (time, every component of r and v).
inline bool bitwise_equal(const FormationState& a, const FormationState& b) {
  if (a.r.size() != b.r.size() || a.v.size() != b.v.size()) return false;
  if (std::memcmp(&a.t_tu, &b.t_tu, sizeof(double)) != 0) return false;
  for (std::size_t k = 0; k < a.r.size(); ++k)
    if (std::memcmp(a.r[k].data(), b.r[k].data(), 3 * sizeof(double)) != 0 ||
        std::memcmp(a.v[k].data(), b.v[k].data(), 3 * sizeof(double)) != 0)
      return false;
  return true;
}

// Specific orbital energy and angular momentum (mu = 1).
inline double energy(const Vec3& r, const Vec3& v) { return 0.5 * v.squaredNorm() - 1.0 / r.norm(); }
inline Vec3 angular_momentum(const Vec3& r, const Vec3& v) { return r.cross(v); }

// Relative drift of the two-body invariants of satellite 0 between two states.
struct Drift {
  double energy = 0.0, angular_momentum = 0.0;
};
inline Drift two_body_drift(const FormationState& first, const FormationState& last) {
  const double e0 = energy(first.r[0], first.v[0]);
  const Vec3 h0 = angular_momentum(first.r[0], first.v[0]);
  return {std::abs(energy(last.r[0], last.v[0]) - e0) / std::abs(e0),
          (angular_momentum(last.r[0], last.v[0]) - h0).norm() / h0.norm()};
}
inline bool drift_below(const Drift& d, double bound) { return d.energy < bound && d.angular_momentum < bound; }

// |r - r_Kepler(t)| / a for satellite 0 of `out` started from the elements `el` at t = 0.
inline double kepler_position_error(const FormationState& out, const KeplerElements& el, double t_tu) {
  return (out.r[0] - kepler_after(el, t_tu).r).norm() / el.a;
}

// Vallado, Fundamentals of Astrodynamics and Applications (4th ed.), example 2-4 (KEPLER):
// r0, v0 propagated 40 min with GM = 398600.4418 km^3/s^2, printed to 4 decimals of km and
// 6 of km/s.
namespace vallado {
inline const Vec3 r0_km(1131.340, -2282.343, 6672.423);
inline const Vec3 v0_kms(-5.64305, 4.30333, 2.42879);
inline const Vec3 r_km(-4219.7527, 4363.0292, -3958.7666);
inline const Vec3 v_kms(3.689866, -1.916735, -6.112511);
inline constexpr double gm_km3_s2 = 398600.4418;
inline constexpr double dt_s = 2400.0;
inline CartesianState initial_state() { return {r0_km / units::earth_radius_km, v0_kms / units::velocity_unit_kmps}; }
// Within half a unit of the last printed digit (the rounding; Vallado's own solution is good
// to that level).
inline bool matches_printed(const Vec3& r_km_computed, const Vec3& v_kms_computed, const Vec3& r_km_printed = r_km,
                            const Vec3& v_kms_printed = v_kms) {
  return (r_km_computed - r_km_printed).cwiseAbs().maxCoeff() <= 0.5e-4 &&
         (v_kms_computed - v_kms_printed).cwiseAbs().maxCoeff() <= 0.5e-6;
}
}  // namespace vallado

// A random elliptic orbit with perigee above 1.05 R_E and apogee below 8 R_E.
inline KeplerElements random_orbit(std::mt19937_64& rng, double max_e) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  KeplerElements el;
  for (;;) {
    el.a = 1.1 + 4.0 * unit(rng);
    el.e = max_e * unit(rng);
    if (el.a * (1.0 - el.e) > 1.05 && el.a * (1.0 + el.e) < 8.0) break;
  }
  el.i_rad = units::pi * unit(rng);
  el.raan_rad = units::two_pi * unit(rng);
  el.argp_rad = units::two_pi * unit(rng);
  el.mean_anomaly_rad = units::two_pi * unit(rng);
  return el;
}

// The conservation experiment shared by the integrator tests: a LEO orbit (a = 7000 km,
// e = 0.01, i = 0.9 rad) for 1e4 revolutions of the point mass, first and last state.
struct ConservationRun {
  FormationState first, last;
};

inline ConservationRun run_1e4_orbits(std::string_view method, double tolerance) {
  KeplerElements el;
  el.a = units::km_to_re(7000.0);
  el.e = 0.01;
  el.i_rad = 0.9;
  ConservationRun run{state_from_elements({el}), {}};
  const PointMass model;
  Acceleration f(model);
  IntegratorOptions options;
  options.tolerance = tolerance;
  const auto integrator = make_integrator(method, f, run.first, options);
  EXPECT_EQ(integrator->advance_to(1e4 * period_tu(el.a), run.last), RunStatus::ok);
  return run;
}

}  // namespace ff::test

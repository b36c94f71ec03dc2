#include "sim/theory/theta_prediction.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include "sim/det_math.hpp"
#include "sim/diagnostics/relative_motion.hpp"
#include "sim/force_model.hpp"
#include "sim/gravity/j2_gravity.hpp"
#include "sim/gravity/point_mass.hpp"
#include "sim/integrators/integrator.hpp"
#include "sim/kepler.hpp"
#include "sim/theory/theory.hpp"
#include "sim/units.hpp"

namespace ff::theory {
namespace {

// Samples of the w-periodic functions on which the zero-mean antiderivative is taken. The integrands
// are analytic in w for |t| < 2 (sim/theory/theory.hpp), so their Fourier coefficients fall geometrically:
// 1024 nodes reach rounding for |t| up to about 1.9.
constexpr int kPhaseNodes = 1024;

// The zero-mean periodic antiderivative of the samples g_j = g(2 pi j / N) at w0:
// sum over m != 0 of g_m e^(i m w0) / (i m), g_m the discrete Fourier coefficients (the Nyquist
// term is dropped: it has no antiderivative on the grid).
double zero_mean_antiderivative(const std::vector<double>& g, double w0) {
  const int n = static_cast<int>(g.size());
  std::vector<double> cos_table(n), sin_table(n);
  for (int j = 0; j < n; ++j) {
    const double angle = units::two_pi * (static_cast<double>(j) / n);
    cos_table[j] = det::cos(angle);
    sin_table[j] = det::sin(angle);
  }
  double sum = 0.0;
  for (int m = 1; m < n / 2; ++m) {
    std::complex<double> coefficient = 0.0;
    for (int j = 0; j < n; ++j) {
      const int k = static_cast<int>((static_cast<long>(m) * j) % n);
      coefficient += g[j] * std::complex<double>(cos_table[k], -sin_table[k]);
    }
    coefficient /= static_cast<double>(n);
    const std::complex<double> phase(det::cos(m * w0), det::sin(m * w0));
    // The m and -m terms together: 2 Re(g_m e^(i m w0) / (i m)).
    sum += 2.0 * (coefficient * phase / std::complex<double>(0.0, m)).real();
  }
  return sum;
}

// Samples per orbit of the averaging of mean_relative_eccentricity: the short-period terms have
// harmonics up to about 3 per orbit (e^(i 2u) times e^(+-i M)), so 64 samples average them to rounding.
constexpr int kAveragingSamples = 64;

ThetaPrediction invalid(ThetaPrediction p, std::string reason, std::string flag) {
  p.valid = false;
  p.reason = std::move(reason);
  p.flag = std::move(flag);
  return p;
}

}  // namespace

double j2_short_period_semi_major_axis(const Vec3& r, const Vec3& v, double j2, double radius) {
  const double a = semi_major_axis(r, v);
  const double e = eccentricity_vector(r, v).norm();
  if (!(a > 0.0) || !(e < 1.0)) throw std::domain_error("theory: the state is not on an elliptic orbit");
  const double rn = r.norm();
  const Vec3 h = r.cross(v);
  const double sin2_i = 1.0 - (h.z() * h.z()) / h.squaredNorm();
  const double sin2_latitude = (r.z() * r.z()) / (rn * rn);
  const double a_over_r = a / rn;
  return j2 * radius * radius / a *
         (a_over_r * a_over_r * a_over_r * (1.0 - 3.0 * sin2_latitude) -
          det::pow(1.0 - e * e, -1.5) * (1.0 - 1.5 * sin2_i));
}

double thrust_short_period_delta_a(const ThetaPotential& p, bool thruster_1, bool thruster_2, double t0, double w0) {
  const double s1 = thruster_1 ? 1.0 : 0.0, s2 = thruster_2 ? 1.0 : 0.0;
  // With f = Delta / (a etilde) and u = t + 2 sin w: dR/dtheta = (1/etilde) sum c_n (a etilde)^n n f^(n-2) u,
  // and the dR/dt term integrates to R itself: (s2 - s1) a^2 (R(w0) - <R>).
  std::vector<double> d_by_theta(kPhaseNodes), r12(kPhaseNodes);
  for (int j = 0; j < kPhaseNodes; ++j) {
    const double w = units::two_pi * (static_cast<double>(j) / kPhaseNodes);
    const double c = det::cos(w), u = t0 + 2.0 * det::sin(w);
    const double f2 = c * c + u * u;
    double dr = 0.0, r = 0.0;
    for (const PowerTerm& term : p.terms) {
      const double scale = term.coefficient * det::pow(p.a * p.etilde, term.power);
      dr += scale * term.power * det::pow(f2, 0.5 * term.power - 1.0) * u / p.etilde;
      r += scale * det::pow(f2, 0.5 * term.power);
    }
    d_by_theta[j] = dr;
    r12[j] = r;
  }
  double r12_mean = 0.0;
  for (double x : r12) r12_mean += x;
  r12_mean /= kPhaseNodes;
  const double c0 = det::cos(w0), u0 = t0 + 2.0 * det::sin(w0);
  double r12_at_start = 0.0;
  for (const PowerTerm& term : p.terms)
    r12_at_start +=
        term.coefficient * det::pow(p.a * p.etilde, term.power) * det::pow(c0 * c0 + u0 * u0, 0.5 * term.power);
  const double a2 = p.a * p.a;
  return 2.0 * a2 * (s1 + s2) * zero_mean_antiderivative(d_by_theta, w0) + (s2 - s1) * a2 * (r12_at_start - r12_mean);
}

Vec3 mean_relative_eccentricity(const PairStart& s) {
  const Vec3 osculating = eccentricity_vector(s.r2, s.v2) - eccentricity_vector(s.r1, s.v1);
  if (s.j2 == 0.0) return osculating;  // two-body: the osculating elements are the mean ones
  ForceSum forces;
  forces.add(std::make_unique<PointMass>());
  forces.add(std::make_unique<J2Gravity>(s.j2));
  Acceleration acceleration(forces);
  FormationState state{0.0, {s.r1, s.r2}, {s.v1, s.v2}};
  const double period_tu = units::two_pi * det::pow(semi_major_axis(s.r1, s.v1), 1.5);
  IntegratorOptions options;
  options.tolerance = 1e-13;
  options.output_step_tu = period_tu / kAveragingSamples;
  const auto integrator = make_integrator("dop853", acceleration, state, options);
  // Trapezoid rule over [0, P] (end points at half weight).
  Vec3 sum = 0.5 * osculating;
  for (int j = 1; j <= kAveragingSamples; ++j) {
    if (integrator->advance_to(period_tu * j / kAveragingSamples, state) != RunStatus::ok)
      throw std::domain_error("theory: the J2 orbit of the pair does not complete one revolution");
    const Vec3 delta_e = eccentricity_vector(state.r[1], state.v[1]) - eccentricity_vector(state.r[0], state.v[0]);
    sum += (j == kAveragingSamples ? 0.5 : 1.0) * delta_e;
  }
  return sum / kAveragingSamples;
}

ThetaPrediction predict_theta(const PairStart& s) {
  ThetaPrediction out;
  const double a1 = semi_major_axis(s.r1, s.v1), a2 = semi_major_axis(s.r2, s.v2);
  const double a1_mean = a1 - j2_short_period_semi_major_axis(s.r1, s.v1, s.j2);
  const double a2_mean = a2 - j2_short_period_semi_major_axis(s.r2, s.v2, s.j2);
  out.a_mean = 0.5 * (a1_mean + a2_mean);
  out.delta_a_osculating = a2 - a1;
  out.delta_a_j2_offset = (a2_mean - a1_mean) - out.delta_a_osculating;
  const Vec3 delta_e = mean_relative_eccentricity(s);
  out.etilde = delta_e.norm();
  out.theta0_rad = wrap_pi(mean_longitude(s.r2, s.v2) - mean_longitude(s.r1, s.v1));
  const Vec3 h = s.r1.cross(s.v1);
  out.inclination_rad = det::acos(std::clamp(h.z() / h.norm(), -1.0, 1.0));
  out.thrusters_factor = (s.thruster_1 && s.thruster_2) ? kBothThrustersFactor : kOneThrusterFactor;
  if (s.terms.empty() || !(s.thruster_1 || s.thruster_2))
    return invalid(out, "no thruster acts on the pair", "no thruster");
  if (!(out.etilde >= kMinimumEtilde))
    return invalid(out, "etilde below 1e-4: the first-order pair model does not hold", "etilde < 1e-4");
  // The phase w of the relative ellipse: x = -a etilde cos w radial, y = a (theta + 2 etilde sin w)
  // along-track, i.e. cos w = delta_e . r_hat / etilde and sin w = -delta_e . t_hat / etilde.
  const HillFrame frame = HillFrame::of(s.r1, s.v1);
  out.phase_w0_rad = det::atan2(-delta_e.dot(frame.y_along_track), delta_e.dot(frame.x_radial));
  const double t0 = out.theta0_rad / out.etilde;
  if (!(std::abs(t0) < kMaximumAmplitudeRatio))
    return invalid(out, "the start is at |theta| >= 1.95 etilde, near the collision limit", "near collision");

  const ThetaPotential potential{out.a_mean, out.etilde, s.terms, out.thrusters_factor};
  const double omega_squared = theta_omega_squared(out.a_mean, out.etilde, s.terms, out.thrusters_factor);
  if (!(omega_squared > 0.0))
    return invalid(out, "omega^2 <= 0: the averaged thrust does not restore theta", "omega^2 <= 0");
  out.harmonic_period_tu = units::two_pi / std::sqrt(omega_squared);
  const double n_mean = det::pow(out.a_mean, -1.5);
  if (out.harmonic_period_tu < kMinimumPeriodInOrbits * units::two_pi / n_mean)
    return invalid(out, "thrust too strong: the theta period is under 20 orbits, averaging does not hold",
                   "thrust too strong");

  out.delta_a_thrust_offset = -thrust_short_period_delta_a(potential, s.thruster_1, s.thruster_2, t0, out.phase_w0_rad);
  out.delta_a_mean = out.delta_a_osculating + out.delta_a_j2_offset + out.delta_a_thrust_offset;
  out.theta_rate0_rad_per_tu = -1.5 * n_mean * out.delta_a_mean / out.a_mean;
  try {
    out.amplitude_ratio = theta_amplitude_ratio(potential, t0, out.theta_rate0_rad_per_tu / out.etilde);
  } catch (const std::domain_error&) {
    return invalid(out, "the energy reaches theta = 2 etilde: the pair would collide, no bounded oscillation",
                   "would collide");
  }
  out.amplitude_rad = out.amplitude_ratio * out.etilde;
  if (out.amplitude_ratio > kMaximumAmplitudeRatio)
    return invalid(out, "amplitude above 1.95 etilde, near the collision limit", "near collision");
  out.anharmonic_factor = anharmonic_period_factor(potential, out.amplitude_ratio);
  const double cos_i = det::cos(out.inclination_rad);
  out.j2_period_factor = 1.0 + (kJ2PeriodConstant + kJ2PeriodCos2 * cos_i * cos_i) * s.j2 / (out.a_mean * out.a_mean);
  out.period_tu = out.harmonic_period_tu * out.anharmonic_factor * out.j2_period_factor;
  out.valid = true;
  return out;
}

}  // namespace ff::theory

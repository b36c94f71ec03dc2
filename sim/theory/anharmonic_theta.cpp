#include "sim/theory/anharmonic_theta.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/det_math.hpp"
#include "sim/theory/theory.hpp"
#include "sim/units.hpp"

namespace ff::theory {
namespace {

void require_potential(const ThetaPotential& p) {
  if (!(std::isfinite(p.a) && p.a > 0.0 && std::isfinite(p.etilde) && p.etilde > 0.0))
    throw std::invalid_argument("theory: a and etilde must be finite and > 0");
  if (p.terms.empty()) throw std::invalid_argument("theory: at least one power term is needed");
  if (!(std::isfinite(p.thrusters_factor) && p.thrusters_factor > 0.0))
    throw std::invalid_argument("theory: thrusters factor must be finite and > 0");
}

// Gauss-Legendre nodes and weights on [-1, 1]: Newton on P_n from Tricomi's initial guess; the
// recurrence (k P_k = (2k - 1) x P_(k-1) - (k - 1) P_(k-2)) is stable, the nodes good to rounding.
struct GaussLegendre {
  std::vector<double> x, w;
  explicit GaussLegendre(int n) {
    for (int i = 1; i <= n; ++i) {
      double xi = det::cos(units::pi * (i - 0.25) / (n + 0.5));
      double derivative = 1.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p_prev = 1.0, p = xi;
        for (int k = 2; k <= n; ++k) {
          const double p_next = ((2.0 * k - 1.0) * xi * p - (k - 1.0) * p_prev) / k;
          p_prev = p;
          p = p_next;
        }
        derivative = n * (xi * p - p_prev) / (xi * xi - 1.0);
        const double step = p / derivative;
        xi -= step;
        if (std::abs(step) <= 1e-16) break;
      }
      x.push_back(xi);
      w.push_back(2.0 / ((1.0 - xi * xi) * derivative * derivative));
    }
  }
};

// V(t_a) - V(t_b), term by term from theory::scaled_mean_distance_power_difference.
double potential_drop(const ThetaPotential& p, double t_a, double t_b) {
  double sum = 0.0;
  for (const PowerTerm& term : p.terms)
    sum += term.coefficient * det::pow(p.a * p.etilde, term.power - 2.0) *
           scaled_mean_distance_power_difference(term.power, t_a, t_b);
  return p.thrusters_factor * sum;
}

// 4 Int_0^(pi/2) t_max cos(phi) / sqrt(2 (V(t_max) - V(t_max sin phi))) dphi with n nodes.
double period_estimate(const ThetaPotential& p, double t_max, int n) {
  const GaussLegendre rule(n);
  const double half_width = 0.25 * units::pi;  // [0, pi/2] = pi/4 (x + 1)
  double sum = 0.0;
  for (int j = 0; j < n; ++j) {
    const double phi = half_width * (rule.x[j] + 1.0);
    const double drop = potential_drop(p, t_max, t_max * det::sin(phi));
    if (!(drop > 0.0)) throw std::domain_error("theory: the potential is not increasing up to the amplitude");
    sum += rule.w[j] * t_max * det::cos(phi) / std::sqrt(2.0 * drop);
  }
  return 4.0 * half_width * sum;
}

}  // namespace

double theta_potential(const ThetaPotential& p, double t) {
  require_potential(p);
  double sum = 0.0;
  for (const PowerTerm& term : p.terms)
    sum += term.coefficient * det::pow(p.a * p.etilde, term.power - 2.0) * scaled_mean_distance_power(term.power, t);
  return p.thrusters_factor * sum;
}

double theta_amplitude_ratio(const ThetaPotential& p, double t0, double t0_rate_per_tu) {
  require_potential(p);
  if (!(std::isfinite(t0) && std::isfinite(t0_rate_per_tu) && std::abs(t0) < kCollisionAmplitudeRatio))
    throw std::invalid_argument("theory: the start t0 must be finite with |t0| < 2");
  const double energy = 0.5 * t0_rate_per_tu * t0_rate_per_tu + theta_potential(p, t0);
  double low = std::abs(t0);
  // The search stops short of the collision, where the quadrature of F_n still converges quickly.
  double high = kAmplitudeSearchLimit;
  if (!(theta_potential(p, high) > energy))
    throw std::domain_error("theory: the energy reaches the collision limit theta = 2 etilde");
  while (high - low > 1e-13) {
    const double mid = 0.5 * (low + high);
    (theta_potential(p, mid) < energy ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double anharmonic_period_tu(const ThetaPotential& p, double t_max) {
  require_potential(p);
  const double omega_squared = theta_omega_squared(p.a, p.etilde, p.terms, p.thrusters_factor);
  if (!(omega_squared > 0.0)) throw std::domain_error("theory: omega^2 <= 0, theta is not restored");
  if (!(std::isfinite(t_max) && t_max >= 0.0 && t_max < kCollisionAmplitudeRatio))
    throw std::invalid_argument("theory: the amplitude ratio t_max must be in [0, 2)");
  if (t_max == 0.0) return units::two_pi / std::sqrt(omega_squared);
  double estimate = period_estimate(p, t_max, 32);
  for (int n = 64; n <= 1024; n *= 2) {
    const double refined = period_estimate(p, t_max, n);
    if (std::abs(refined - estimate) <= 1e-12 * std::abs(refined)) return refined;
    estimate = refined;
  }
  throw std::domain_error("theory: the period quadrature did not converge (amplitude too close to 2 etilde)");
}

double anharmonic_period_factor(const ThetaPotential& p, double t_max) {
  const double omega = std::sqrt(theta_omega_squared(p.a, p.etilde, p.terms, p.thrusters_factor));
  return anharmonic_period_tu(p, t_max) * omega / units::two_pi;
}

}  // namespace ff::theory

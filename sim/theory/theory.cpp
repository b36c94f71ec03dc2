#include "sim/theory/theory.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/det_math.hpp"
#include "sim/units.hpp"

namespace ff::theory {
namespace {

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("theory: ") + what);
}

void require_power(double n) { require(std::isfinite(n) && n != 0.0, "power n must be finite and != 0"); }

void require_orbit(double a, double etilde) {
  require(std::isfinite(a) && a > 0.0, "semi-major axis a must be finite and > 0");
  require(std::isfinite(etilde) && etilde > 0.0, "relative eccentricity etilde must be finite and > 0");
}

// Neumaier's compensated sum: the rounding error of the running sum is carried separately,
// so the sum of N terms is good to about one ulp instead of N ulps.
class CompensatedSum {
 public:
  void add(double x) {
    const double t = sum_ + x;
    compensation_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0.0;
  double compensation_ = 0.0;
};

// (1/2pi) Int_0^2pi g(w) dw by the trapezoid rule, doubling the node count (each level adds
// the midpoints of the previous one) until two successive estimates differ by at most
// 1e-15 <|g|>. For analytic periodic g the error falls geometrically with N, so the returned
// (finer) estimate is exact to rounding. See the header for the failure modes.
template <class Integrand>
double periodic_mean(const Integrand& g) {
  constexpr long kStartNodes = 32;
  constexpr long kMaxNodes = 1L << 20;
  constexpr double kRelativeTolerance = 1e-15;
  CompensatedSum sum, abs_sum;
  auto add_node = [&](double w) {
    const double value = g(w);
    if (!std::isfinite(value))
      throw std::domain_error("theory: integrand not finite (collision at |theta/etilde| = 2, or overflow)");
    sum.add(value);
    abs_sum.add(std::abs(value));
  };
  // Node j of N sits at w = 2pi j / N; j / N is exact in binary since N is a power of two.
  for (long j = 0; j < kStartNodes; ++j)
    add_node(units::two_pi * (static_cast<double>(j) / static_cast<double>(kStartNodes)));
  long nodes = kStartNodes;
  double estimate = sum.value() / static_cast<double>(nodes);
  while (nodes < kMaxNodes) {
    const long finer = 2 * nodes;
    for (long j = 1; j < finer; j += 2) add_node(units::two_pi * (static_cast<double>(j) / static_cast<double>(finer)));
    nodes = finer;
    const double refined = sum.value() / static_cast<double>(nodes);
    const double scale = abs_sum.value() / static_cast<double>(nodes);
    if (std::abs(refined - estimate) <= kRelativeTolerance * scale) return refined;
    estimate = refined;
  }
  throw std::domain_error("theory: quadrature did not converge (|theta/etilde| too close to 2)");
}

}  // namespace

double scaled_mean_distance_power(double n, double t) {
  require_power(n);
  require(std::isfinite(t), "t = theta/etilde must be finite");
  const double half_n = 0.5 * n;
  return periodic_mean([t, half_n](double w) {
    const double c = det::cos(w);
    const double u = t + 2.0 * det::sin(w);
    return det::pow(c * c + u * u, half_n);
  });
}

double scaled_mean_distance_power_d2(double n, double t) {
  require_power(n);
  require(std::isfinite(t), "t = theta/etilde must be finite");
  // d^2/dt^2 f^n = n f^(n-4) (f^2 + (n-2) u^2) with u = t + 2 sin w = d(f^2/2)/dt.
  const double exponent = 0.5 * n - 2.0;
  return periodic_mean([n, t, exponent](double w) {
    const double c = det::cos(w);
    const double u = t + 2.0 * det::sin(w);
    const double f2 = c * c + u * u;
    return n * det::pow(f2, exponent) * (f2 + (n - 2.0) * u * u);
  });
}

double scaled_mean_distance_power_difference(double n, double t_a, double t_b) {
  require_power(n);
  require(std::isfinite(t_a) && std::isfinite(t_b), "t = theta/etilde must be finite");
  const double half_n = 0.5 * n;
  return periodic_mean([t_a, t_b, half_n](double w) {
    const double c = det::cos(w), s = det::sin(w);
    const double ub = t_b + 2.0 * s;
    const double fb2 = c * c + ub * ub;
    // f_a^2 - f_b^2 = (t_a - t_b)(t_a + t_b + 4 sin w) without cancellation; then
    // f_a^n - f_b^n = f_b^n expm1((n/2) log1p((f_a^2 - f_b^2) / f_b^2)).
    const double relative = (t_a - t_b) * (t_a + t_b + 4.0 * s) / fb2;
    return det::pow(fb2, half_n) * det::expm1(half_n * det::log1p(relative));
  });
}

double mean_distance_power(double n, double a, double etilde, double theta_rad) {
  require_power(n);
  require_orbit(a, etilde);
  require(std::isfinite(theta_rad), "theta must be finite");
  return det::pow(a * etilde, n) * scaled_mean_distance_power(n, theta_rad / etilde);
}

double mean_delta_coeff() { return scaled_mean_distance_power(1.0, 0.0); }

double theta2_coeff() { return 0.5 * scaled_mean_distance_power_d2(1.0, 0.0); }

double theta_ddot_coeff() { return kBothThrustersFactor * scaled_mean_distance_power_d2(1.0, 0.0); }

double d2_by_power(double n) { return scaled_mean_distance_power_d2(n, 0.0); }

double theta_omega_squared(double a, double etilde, std::span<const PowerTerm> terms, double thrusters_factor) {
  require_orbit(a, etilde);
  require(!terms.empty(), "at least one power term is needed");
  require(std::isfinite(thrusters_factor) && thrusters_factor > 0.0, "thrusters factor must be finite and > 0");
  CompensatedSum sum;
  for (const PowerTerm& term : terms) {
    require_power(term.power);
    require(std::isfinite(term.coefficient), "term coefficient must be finite");
    sum.add(term.coefficient * det::pow(a * etilde, term.power - 2.0) * d2_by_power(term.power));
  }
  return thrusters_factor * sum.value();
}

double theta_angular_frequency(double a, double etilde, std::span<const PowerTerm> terms, double thrusters_factor) {
  const double omega_squared = theta_omega_squared(a, etilde, terms, thrusters_factor);
  if (!(omega_squared > 0.0)) throw std::domain_error("theory: omega^2 <= 0, theta is not restored");
  return std::sqrt(omega_squared);
}

double theta_period_tu(double a, double etilde, std::span<const PowerTerm> terms, double thrusters_factor) {
  return units::two_pi / theta_angular_frequency(a, etilde, terms, thrusters_factor);
}

double theta_angular_frequency_km(double a_km, double etilde, std::span<const PowerTerm> terms,
                                  double thrusters_factor) {
  return theta_angular_frequency(units::km_to_re(a_km), etilde, terms, thrusters_factor);
}

double theta_period_tu_km(double a_km, double etilde, std::span<const PowerTerm> terms, double thrusters_factor) {
  return theta_period_tu(units::km_to_re(a_km), etilde, terms, thrusters_factor);
}

}  // namespace ff::theory

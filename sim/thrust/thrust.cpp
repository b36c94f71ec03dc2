#include "sim/thrust/thrust.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sim/det_math.hpp"
#include "sim/thrust/thrust_noise.hpp"
#include "sim/thrust/thrust_pairs.hpp"

namespace ff {

namespace {

// Pairs closer than this (R_E) count as coincident: 6 micrometres, far below any satellite's size.
constexpr double kCoincidentDistance = 1e-12;
// Below this |sum of unit vectors| / (N - 1) the mean direction is lost to rounding (each unit
// vector carries ~1e-16 error, so the direction would be uncertain by ~1e-6 rad at the threshold).
constexpr double kCancelledMean = 1e-10;
// Formations up to this size take the pair pass of add_mean_direction (its arrays on the stack: 22 KiB).
constexpr std::size_t kPairPassSatellites = 256;

// x^exponent for x > 0. Integer and half-integer exponents up to 16 in magnitude use binary
// powering and sqrt (IEEE-exact operations, so the bits do not depend on the libm); others std::pow.
double distance_power(double x, double exponent) {
  const double magnitude = std::abs(exponent);
  const double twice = 2.0 * magnitude;
  if (magnitude <= 16.0 && twice == std::floor(twice)) {
    int whole = static_cast<int>(magnitude);
    double value = twice - 2.0 * whole == 1.0 ? std::sqrt(x) : 1.0;
    double base = x;
    while (whole > 0) {
      if (whole & 1) value *= base;
      base *= base;
      whole >>= 1;
    }
    return exponent < 0.0 ? 1.0 / value : value;
  }
  return det::pow(x, exponent);
}

// The paper's direction cosine modification with renormalization, keeping the magnitude of a.
Vec3 biased_direction(const Vec3& a, const Vec3& factors) {
  const double magnitude = a.norm();
  if (magnitude == 0.0) return a;
  const Vec3 biased = a.cwiseProduct(factors);
  return biased * (magnitude / biased.norm());
}

const char* coupling_name(ThrustCoupling coupling) {
  return coupling == ThrustCoupling::pairwise ? "pairwise" : "mean_direction";
}

}  // namespace

ThrustForce::ThrustForce(const ThrustConfig& config, std::size_t satellites)
    : config_terms_(config.terms),
      terms_(prepare_terms(config.terms, config.coupling)),
      coupling_(config.coupling),
      has_thruster_(config.has_thruster.empty() ? std::vector<bool>(satellites, true) : config.has_thruster),
      noise_(config.direction_noise) {
  if (satellites < 1) throw std::invalid_argument("thrust: need at least one satellite");
  if (has_thruster_.size() != satellites) {
    throw std::invalid_argument("thrust: has_thruster lists " + std::to_string(config.has_thruster.size()) +
                                " satellites, the formation has " + std::to_string(satellites));
  }
  if (!(noise_ >= 0.0 && noise_ < 1.0)) {
    throw std::invalid_argument("thrust: direction_noise " + std::to_string(noise_) + " is outside [0, 1)");
  }
  factors_.reserve(satellites);
  for (std::size_t k = 0; k < satellites; ++k) factors_.push_back(thrust_direction_factors(config.seed, k, noise_));
}

std::vector<ThrustForce::Term> ThrustForce::prepare_terms(const std::vector<PowerTerm>& terms,
                                                          ThrustCoupling coupling) {
  std::vector<Term> prepared;
  for (const PowerTerm& term : terms) {
    if (!std::isfinite(term.power) || term.power == 0.0) {
      throw std::invalid_argument("thrust: power " + std::to_string(term.power) + " is not a finite non-zero number");
    }
    if (!std::isfinite(term.coefficient)) throw std::invalid_argument("thrust: a coefficient is not finite");
    prepared.push_back({term.power, term.coefficient, term.power * term.coefficient, term.power - 2.0});
  }
  if (coupling == ThrustCoupling::mean_direction && !(terms.empty() || (terms.size() == 1 && terms[0].power == 1.0))) {
    throw std::invalid_argument(
        "thrust: the mean_direction coupling is defined for the constant law only (one term with power 1, "
        "coefficient epsilon); use the pairwise coupling for other powers or sums of terms");
  }
  return prepared;
}

std::string ThrustForce::description() const {
  std::string law;
  char buffer[128];
  for (const Term& term : terms_) {
    std::snprintf(buffer, sizeof buffer, "%s%.6g Delta^%g", law.empty() ? "" : " + ", term.coefficient, term.power);
    law += buffer;
  }
  std::size_t thrusting = 0;
  for (bool on : has_thruster_) thrusting += on ? 1 : 0;
  std::snprintf(buffer, sizeof buffer, ", %zu of %zu thrusting, direction noise %g", thrusting, has_thruster_.size(),
                noise_);
  return "thrust +grad R12, R12 = " + (law.empty() ? std::string("0") : law) + ", " + coupling_name(coupling_) +
         buffer + " (exact to rounding)";
}

double ThrustForce::radial_factor(double distance) const {
  double factor = 0.0;
  for (const Term& term : terms_)
    factor += term.power_times_coefficient * distance_power(distance, term.gradient_exponent);
  return factor;
}

void ThrustForce::add_acceleration(double /*t_tu*/, std::span<const Vec3> r, std::span<Vec3> a_tu2) const {
  if (r.size() != has_thruster_.size() || a_tu2.size() != r.size()) {
    throw std::invalid_argument("thrust: called with " + std::to_string(r.size()) + " satellites, built for " +
                                std::to_string(has_thruster_.size()));
  }
  if (terms_.empty()) return;
  if (coupling_ == ThrustCoupling::pairwise) {
    add_pairwise(r, a_tu2);
  } else {
    add_mean_direction(r, a_tu2);
  }
}

void ThrustForce::add_pairwise(std::span<const Vec3> r, std::span<Vec3> a_tu2) const {
  // Each pair is evaluated from both ends: the thrust is summed on its own, without the much larger
  // gravity already in a_tu2, and the order of the sum is fixed (j ascending).
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (!has_thruster_[k]) continue;
    Vec3 thrust = Vec3::Zero();
    for (std::size_t j = 0; j < r.size(); ++j) {
      if (j == k) continue;
      const Vec3 away = r[k] - r[j];
      const double distance = away.norm();
      if (distance <= kCoincidentDistance) continue;
      thrust += radial_factor(distance) * away;
    }
    a_tu2[k] += noise_ == 0.0 ? thrust : biased_direction(thrust, factors_[k]);
  }
}

void ThrustForce::add_mean_direction(std::span<const Vec3> r, std::span<Vec3> a_tu2) const {
  const double epsilon = terms_.front().coefficient;
  const std::size_t n = r.size();
  // Each pair's unit vector is computed once and used from both ends: unit(r_j - r_k) is exactly
  // -unit(r_k - r_j) (IEEE subtraction and division are sign-symmetric), and with k ascending in the
  // outer loop every satellite still receives its terms in ascending order of the other's index,
  // so the sums have the bits of the per-satellite loop below. Half the square roots and divisions,
  // and those in SIMD (thrust_pairs.hpp); the sums live on the stack (no heap), hence the limit.
  if (n <= kPairPassSatellites) {
    std::array<double, kPairPassSatellites> x, y, z, ux, uy, uz, distance;
    std::array<Vec3, kPairPassSatellites> sums;
    std::array<std::size_t, kPairPassSatellites> others;
    std::array<unsigned char, kPairPassSatellites> thrusting;  // has_thruster_ as bytes: cheaper to test
    for (std::size_t k = 0; k < n; ++k) {
      others[k] = 0;
      thrusting[k] = has_thruster_[k] ? 1 : 0;
      x[k] = r[k].x();
      y[k] = r[k].y();
      z[k] = r[k].z();
      sums[k].setZero();
    }
    for (std::size_t k = 0; k < n; ++k) {
      thrust_pairs::unit_vectors(x.data(), y.data(), z.data(), k, k + 1, n, ux.data(), uy.data(), uz.data(),
                                 distance.data());
      for (std::size_t j = k + 1; j < n; ++j) {
        if (!(thrusting[k] | thrusting[j]) || distance[j] <= kCoincidentDistance) continue;
        const Vec3 unit(ux[j], uy[j], uz[j]);
        sums[k] += unit;
        sums[j] -= unit;
        ++others[k];
        ++others[j];
      }
    }
    for (std::size_t k = 0; k < n; ++k)
      if (has_thruster_[k]) add_mean_thrust(k, sums[k], others[k], epsilon, a_tu2);
    return;
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!has_thruster_[k]) continue;
    Vec3 sum = Vec3::Zero();
    std::size_t others = 0;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == k) continue;
      const Vec3 away = r[k] - r[j];
      const double distance = away.norm();
      if (distance <= kCoincidentDistance) continue;
      sum += away / distance;
      ++others;
    }
    add_mean_thrust(k, sum, others, epsilon, a_tu2);
  }
}

void ThrustForce::add_mean_thrust(std::size_t k, Vec3 sum, std::size_t others, double epsilon,
                                  std::span<Vec3> a_tu2) const {
  if (others == 0) return;
  const double sum_norm = sum.norm();
  if (sum_norm < kCancelledMean * static_cast<double>(others)) return;
  if (noise_ != 0.0) sum = sum.cwiseProduct(factors_[k]);
  a_tu2[k] += (epsilon / sum.norm()) * sum;
}

double ThrustForce::potential(std::span<const Vec3> r) const {
  double total = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    for (std::size_t j = k + 1; j < r.size(); ++j) {
      const double distance = (r[k] - r[j]).norm();
      if (distance <= kCoincidentDistance) continue;
      for (const Term& term : terms_) total += term.coefficient * distance_power(distance, term.power);
    }
  }
  return total;
}

void ThrustForce::set_terms(const std::vector<PowerTerm>& terms) {
  std::vector<Term> prepared = prepare_terms(terms, coupling_);
  config_terms_ = terms;
  terms_ = std::move(prepared);
}

void ThrustForce::set_thruster(std::size_t k, bool on) {
  if (k >= has_thruster_.size()) {
    throw std::out_of_range("thrust: satellite " + std::to_string(k) + " does not exist (there are " +
                            std::to_string(has_thruster_.size()) + ")");
  }
  has_thruster_[k] = on;
}

void ThrustForce::set_coupling(ThrustCoupling coupling) {
  prepare_terms(config_terms_, coupling);  // validates the current terms against the new coupling
  coupling_ = coupling;
}

double ThrustForce::variation_time_tu(double /*t_tu*/, std::span<const Vec3> r, std::span<const Vec3> v) const {
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (!has_thruster_[k]) continue;
    for (std::size_t j = 0; j < r.size(); ++j) {
      if (j == k) continue;
      const double speed = (v[k] - v[j]).norm();
      if (speed > 0.0) shortest = std::min(shortest, (r[k] - r[j]).norm() / speed);
    }
  }
  return shortest;
}

double ThrustForce::coupling_acceleration(std::span<const Vec3> r) const {
  if (coupling_ == ThrustCoupling::mean_direction) return terms_.empty() ? 0.0 : std::abs(terms_.front().coefficient);
  double largest = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (!has_thruster_[k]) continue;
    for (std::size_t j = 0; j < r.size(); ++j) {
      if (j == k) continue;
      const double distance = (r[k] - r[j]).norm();
      if (distance > kCoincidentDistance) largest = std::max(largest, std::abs(radial_factor(distance)) * distance);
    }
  }
  return largest;
}

}  // namespace ff

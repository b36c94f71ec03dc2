#pragma once
// The thrusters of the formation (Mikkola & Prioroc, section 2): a mutual acceleration derived from
// the "perturbing function" R12(Delta) = sum_n c_n Delta^n of the distance Delta = |r_j - r_k|.
// With the paper's Hamiltonian H = K1 + K2 - R1 - R2 - R12 the acceleration of satellite k is
// +grad_k R12: n = 1, c > 0 is the constant repulsive acceleration of magnitude c (the paper's
// R12 = epsilon Delta), n = -1, c > 0 the attractive c / Delta^2 law.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "sim/force_model.hpp"
#include "sim/model_config.hpp"
#include "sim/units.hpp"

namespace ff {

// The paper's thrust parameter epsilon (GM_E / R_E^2) of an acceleration in m/s^2, and back.
// 1e-6 (the paper's "1e-6 g") is 9.80e-6 m/s^2.
constexpr double epsilon_from_mps2(double accel_mps2) { return accel_mps2 / units::accel_unit_mps2; }
constexpr double epsilon_to_mps2(double epsilon) { return epsilon * units::accel_unit_mps2; }

// Thrust accelerations of N satellites.
//
// Couplings (ThrustCoupling):
// - pairwise: a_k = sum_{j != k} grad_{r_k} R12(Delta_jk)
//                 = sum_{j != k} sum_n n c_n Delta_jk^(n-2) (r_k - r_j).
//   With every satellite thrusting (and no direction noise) this is the gradient of potential(),
//   and the accelerations of a pair are equal and opposite (bitwise: r_k - r_j = -(r_j - r_k)).
// - mean_direction (the paper's N >= 3 experiments): a_k = epsilon * unit(sum_{j != k} unit(r_k - r_j)),
//   magnitude epsilon away from the others. Only for the constant law: terms must be empty or a single
//   term with power 1 (epsilon = its coefficient; epsilon < 0 points towards the others). |a_k| is
//   |epsilon| to 2 eps relative. If the unit vectors cancel (|sum| < 1e-10 m, m the number of others
//   counted, e.g. k exactly between two others) the direction is lost to rounding and the satellite
//   gets no thrust; the acceleration is discontinuous there, as the direction itself is.
// For N = 2 both couplings give epsilon unit(r_k - r_j) for the constant law (they agree to ~2 eps).
//
// Direction noise (the paper modified the direction cosines randomly by 10% and renormalized): here
// a fixed pointing bias per thruster, so that the force stays a smooth function of the positions and
// runs are reproducible. Satellite k gets factors f = (1 + noise u_x, 1 + noise u_y, 1 + noise u_z),
// u uniform in [-1, 1) drawn once from SplitMix64(seed) (thrust_noise.hpp). The direction d of its
// acceleration becomes unit(d .* f) (components in the inertial frame) with the magnitude unchanged.
// noise in [0, 1); noise = 0 leaves every bit as without noise.
//
// Only satellites with has_thruster[k] are accelerated (empty: all); the others still act as
// reference points for the thrusters of the rest (the paper's one-thruster case).
//
// Coincident satellites: a pair closer than 1e-12 R_E (6 micrometres) contributes nothing to the
// accelerations or to the potential. For the gradient of terms with n > 1 and the potential of terms
// with n > 0 that is the limit Delta -> 0; for the singular terms it is a convention that keeps the
// state finite. Results are finite whenever the c_n Delta^(n-1) are representable.
//
// Accuracy: exact to rounding. Integer and half-integer powers with |n - 2| <= 16 are evaluated with
// multiplications, divisions and sqrt only (bitwise the same with every libm); other powers with std::pow.
class ThrustForce final : public ForceModel {
 public:
  // satellites >= 1. Throws std::invalid_argument for has_thruster of the wrong size, a zero or
  // non-finite power, a non-finite coefficient, noise outside [0, 1), or mean_direction with terms
  // other than one power-1 term.
  ThrustForce(const ThrustConfig& config, std::size_t satellites);

  std::string_view name() const override { return "thrust"; }
  std::string description() const override;
  // Throws std::invalid_argument if r.size() differs from the number of satellites.
  void add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const override;
  // The thrust of satellite k turns as fast as the line to another satellite j does: over
  // |r_k - r_j| / |v_k - v_j|, the shortest over the pairs that involve a thruster.
  double variation_time_tu(double t_tu, std::span<const Vec3> r, std::span<const Vec3> v) const override;
  // The largest thrust one pair causes: |sum_n n c_n Delta^(n-1)| over the pairs with a thruster
  // (pairwise), |epsilon| (mean_direction). No noise factors: they change directions only.
  double coupling_acceleration(std::span<const Vec3> r) const override;

  // R12 summed over all pairs (paper units, GM_E / R_E); the energy sum K - potential(r) is conserved
  // when every satellite thrusts with the pairwise coupling and no noise.
  double potential(std::span<const Vec3> r) const;

  // Runtime changes (live mode). They validate first and leave the model unchanged when they throw.
  void set_terms(const std::vector<PowerTerm>& terms);
  void set_thruster(std::size_t k, bool on);  // std::out_of_range for k >= satellites()
  void set_coupling(ThrustCoupling coupling);

  std::size_t satellites() const { return has_thruster_.size(); }
  const std::vector<PowerTerm>& terms() const { return config_terms_; }
  ThrustCoupling coupling() const { return coupling_; }
  bool has_thruster(std::size_t k) const { return has_thruster_.at(k); }
  double direction_noise() const { return noise_; }
  // The fixed factors of satellite k (1, 1, 1 without noise).
  const Vec3& direction_factors(std::size_t k) const { return factors_.at(k); }

 private:
  // One term, prepared for evaluation: c Delta^n in the potential, n c Delta^(n-2) in the gradient.
  struct Term {
    double power;
    double coefficient;
    double power_times_coefficient;
    double gradient_exponent;
  };

  static std::vector<Term> prepare_terms(const std::vector<PowerTerm>& terms, ThrustCoupling coupling);
  double radial_factor(double distance) const;  // sum_n n c_n Delta^(n-2)
  void add_pairwise(std::span<const Vec3> r, std::span<Vec3> a_tu2) const;
  void add_mean_direction(std::span<const Vec3> r, std::span<Vec3> a_tu2) const;
  // Satellite k's share of add_mean_direction from the sum of its unit vectors away from `others` others.
  void add_mean_thrust(std::size_t k, Vec3 sum, std::size_t others, double epsilon, std::span<Vec3> a_tu2) const;

  std::vector<PowerTerm> config_terms_;
  std::vector<Term> terms_;
  ThrustCoupling coupling_;
  std::vector<bool> has_thruster_;
  double noise_;
  std::vector<Vec3> factors_;
};

}  // namespace ff

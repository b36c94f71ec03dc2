#pragma once
// The non-central part of a spherical-harmonic gravity field (degree n >= 2), evaluated in the
// rotating Earth-fixed frame.
//
// Convention (the paper's units, GM_E = R_E = 1): the central term is PointMass with mu = 1, and
// this model adds only the perturbation
//   R(r) = (mu_f / r) sum_{n=2..N} sum_{m=0..min(n,M)} (a_f / r)^n P̄nm(sin lat) (C̄nm cos m lon + S̄nm sin m lon)
// with the field's own constants scaled to paper units: mu_f = GM_field / GM_E (GM_E =
// units::gm_earth_km3_s2) and a_f = a_field / R_E (R_E = units::earth_radius_km). For EGM96,
// mu_f = 0.99999985 and a_f = 0.99999989. The field's GM thus only scales its perturbation terms;
// the central attraction stays exactly 1/r^2 as in the paper.
//
// Frame: r_fixed = Rz(-eta) r_inertial with eta = EarthRotation::angle_rad(t); the gradient is
// rotated back with Rz(eta).
//
// Algorithm (Pines' pole-free formulation, summed order by order): with s, t, u = x/r, y/r, z/r,
// rho = a_f / r and the derived Legendre functions Ā_nm(u) = P̄nm(u) / cos^m(lat) (polynomials in
// u), the potential is (mu_f / r) sum_m [Re(s + i t)^m G_m + Im(s + i t)^m H_m] with per-order sums
// G_m = sum_n C̄nm rho^n Ā_nm(u) and H_m = sum_n S̄nm rho^n Ā_nm(u). The Ā_nm follow the stable
// three-term recursion in n at fixed m, seeded by constants on the diagonal, so nothing divides by
// cos(lat): the poles are ordinary points. The gradient comes from three more pairs of per-order
// sums in the same pass (weighted by n + m + 1, and by dĀ_nm/du = k_nm Ā_{n,m+1}, which is the next
// order's recursion value). All recursion factors (square roots) and the coefficient products are
// precomputed in the constructor, in the order the evaluation reads them.
//
// Many satellites: add_acceleration and evaluate_fixed_batch evaluate the satellites in groups of
// 8 (AVX-512F with VL) or 4 (AVX2), one satellite per SIMD lane with the coefficients shared
// (spherical_harmonics_lanes.hpp), when the processor has those instructions; each lane's result
// is bitwise the single-satellite result (tests/sim/test_gravity_batch.cpp), so the choice of kernel
// never changes a trajectory. A group that is not full is padded with copies of its last
// satellite; a group of two takes the single-satellite layout with both satellites in one AVX2
// register (two orders each), a group of one the single-satellite path, and groups of three or
// four the 4-lane kernel (the fastest for each count; all give the same bits). Without AVX2 (or with
// set_lanes(GravityLanes::scalar)) each satellite is evaluated alone.
//
// Memory and speed: each order is a chain of two recursion values and six sums held in registers;
// there is no scratch array and no heap allocation, and the evaluation is const and thread-safe.
// Orders are recurred two at a time in the lanes of a 16-byte SIMD pack (GCC/Clang vector
// extensions, lane-wise IEEE arithmetic), and two such pairs side by side to hide the latency of
// the recursion (for one satellite, at 16 bytes, this beats one satellite per lane; from three
// satellites on, 32- and 64-byte lanes of satellites win: bench_gravity). Results do not depend on
// the packing: each order's rows are summed in increasing n
// and the orders are added in increasing m, so the bits are those of a plain scalar loop.
//
// Accuracy: agrees with GeographicLib's Clenshaw summation to 5e-15 relative (EGM96 36x36, LEO
// radii 1.0..1.3, all latitudes including the exact poles; tests/sim/test_spherical_harmonics.cpp).
// Range: r > 0 (the series converges for r >= a_f); degree 2 <= N <= kMaxDegree, where the
// Ā_nm(+-1) stay far from overflow (they grow like 10^(0.21 N)).
#include <span>
#include <string>
#include <vector>

#include "sim/ephemeris/earth_rotation.hpp"
#include "sim/force_model.hpp"
#include "sim/gravity/gravity_field.hpp"
#include "sim/gravity/spherical_harmonics_lanes.hpp"

namespace ff {

// Which kernel evaluates groups of satellites: automatic = the widest the processor has.
enum class GravityLanes { automatic, scalar, avx2, avx512 };

class SphericalHarmonicGravity final : public ForceModel {
 public:
  static constexpr int kMaxDegree = 1000;

  // The perturbation of `field` truncated to degree N = `degree` and order M = `order`:
  // requires 2 <= degree <= min(field.max_degree, kMaxDegree) and 0 <= order <= degree,
  // field.gm_m3_s2 > 0, field.radius_m > 0; otherwise throws std::invalid_argument.
  // The field is copied into precomputed tables; it need not outlive the model.
  SphericalHarmonicGravity(const GravityField& field, int degree, int order, EarthRotation rotation);

  // Potential and gradient in the Earth-fixed frame: potential in GM_E / R_E, gradient
  // (= acceleration) in GM_E / R_E^2. Perturbation part only (degree >= 2).
  struct FixedValue {
    double potential = 0.0;
    Vec3 gradient = Vec3::Zero();
  };
  FixedValue evaluate_fixed(const Vec3& r_fixed) const;
  // evaluate_fixed for every point (out.size() == r_fixed.size()), in groups of lane_count(): the
  // same bits as evaluate_fixed point by point. No heap allocation.
  void evaluate_fixed_batch(std::span<const Vec3> r_fixed, std::span<FixedValue> out) const;

  // The kernel used for groups of satellites (the constructor picks automatic). set_lanes selects
  // one: automatic the widest supported, scalar one satellite at a time; asking for one the
  // processor lacks throws std::invalid_argument. All give the same bits.
  static bool lanes_supported(GravityLanes lanes);
  void set_lanes(GravityLanes lanes);
  GravityLanes lanes() const { return lanes_; }
  int lane_count() const { return lanes_ == GravityLanes::avx512 ? 8 : lanes_ == GravityLanes::avx2 ? 4 : 1; }

  // The perturbing potential at time t_tu for an inertial position (R_E), in GM_E / R_E.
  double potential(double t_tu, const Vec3& r_inertial) const;

  std::string_view name() const override { return "harmonics"; }
  std::string description() const override;
  void add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const override;

  int degree() const { return degree_; }
  int order() const { return order_; }
  double mu() const { return mu_; }          // GM_field / GM_E
  double radius() const { return radius_; }  // a_field / R_E
  const EarthRotation& rotation() const { return rotation_; }

 private:
  using PairRow = gravity_lanes::PairRow;  // two orders side by side (spherical_harmonics_lanes.hpp)
  const PairRow* pair_rows(int p) const {
    // Pair p follows pairs i = 0..p-1 of N + 1 - 2i rows each: p (N + 2 - p) rows in all.
    const auto pp = static_cast<std::size_t>(p);
    return rows_.data() + pp * (static_cast<std::size_t>(degree_) + 2 - pp);
  }
  // One satellite (Earth-fixed x, y, z), the two orders of each pair in the two lanes of a SIMD pack.
  void evaluate_one(const double* r_fixed, double* potential, double* gradient) const;
  // 1..lane_count() points through the cheapest kernel for that count; x, y, z hold lane_count() values.
  void evaluate_group(std::size_t count, double* x, double* y, double* z, double* potential, double* gx, double* gy,
                      double* gz) const;

  std::string model_name_;
  int degree_, order_;
  int last_column_;  // min(M + 1, N): column M + 1 feeds only the u-derivative of order M
  double mu_, radius_;
  EarthRotation rotation_;
  int pairs_;                     // (last_column_ + 2) / 2
  std::vector<double> diagonal_;  // Ā_jj, j = 0..last_column_
  std::vector<PairRow> rows_;     // pairs 0..pairs_ - 1
  // The same factors order by order, for the satellite-lane kernels.
  std::vector<gravity_lanes::OrderRow> order_rows_;
  std::vector<std::size_t> order_start_;
  GravityLanes lanes_ = GravityLanes::scalar;
};

}  // namespace ff

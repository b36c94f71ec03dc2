// SphericalHarmonicGravity against independent references: GeographicLib's Clenshaw summation
// (EGM96 36x36 and a synthetic degree-150 field), finite differences of its own potential, the
// closed-form J2 model, and the Earth-rotation bookkeeping.
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

#include <Eigen/Geometry>
#include <GeographicLib/SphericalHarmonic.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "sim/gravity/j2_gravity.hpp"
#include "sim/gravity/spherical_harmonics.hpp"
#include "sim/units.hpp"

namespace {

using ff::SphericalHarmonicGravity;
using ff::Vec3;

const std::string kEgm96Path = std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc";

const ff::GravityField& egm96() {
  static const ff::GravityField field = ff::read_gfc(kEgm96Path);
  return field;
}

ff::EarthRotation frozen(double eta0_rad = 0.0) { return ff::EarthRotation(eta0_rad, false); }

// Uniform doubles in [lo, hi) from the standard-specified mt19937_64 bit stream (the standard's
// distributions differ between libraries; this does not).
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : engine_(seed) {}
  double operator()(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(engine_() >> 11) * 0x1.0p-53);
  }

 private:
  std::mt19937_64 engine_;
};

Vec3 from_spherical(double r, double lat_deg, double lon_deg) {
  const double lat = lat_deg * ff::units::deg, lon = lon_deg * ff::units::deg;
  return {r * std::cos(lat) * std::cos(lon), r * std::cos(lat) * std::sin(lon), r * std::sin(lat)};
}

// Earth-fixed test points: radii 1.0..1.3 R_E; latitudes on a grid that contains the equator,
// the exact poles (x = y = 0) and points 1e-9, 1e-6 and 1e-3 degrees from them; longitudes on a
// grid; plus uniformly random points in the shell.
std::vector<Vec3> test_points() {
  std::vector<Vec3> points;
  const double radii[] = {1.0, 1.05, 1.12, 1.3};
  const double latitudes[] = {-90.0, -89.999, -89.999999, -89.999999999, -75.0, -54.7,        -35.26,    -10.0, 0.0,
                              3.0,   22.5,    35.26,      60.0,          80.0,  89.999999999, 89.999999, 89.999};
  for (double r : radii) {
    points.emplace_back(0.0, 0.0, r);  // the poles, exactly
    points.emplace_back(0.0, 0.0, -r);
    for (double lat : latitudes)
      for (int k = 0; k < 8; ++k) points.push_back(from_spherical(r, lat, -180.0 + 45.0 * k + 7.5));
  }
  Uniform uniform(20240611);
  for (int k = 0; k < 300; ++k) {
    const double r = uniform(1.0, 1.3);
    const double sin_lat = uniform(-1.0, 1.0);
    points.push_back(from_spherical(r, std::asin(sin_lat) / ff::units::deg, uniform(-180.0, 180.0)));
  }
  return points;
}

// GeographicLib evaluates the same perturbation: the coefficients of degree >= 2 only (C00, and
// the degree-1 terms, zero), full normalization. Its sum is V = sum (a/r)^(n+1) ..., so our
// potential is (mu / a) V and our gradient (mu / a) grad V.
class GeographicReference {
 public:
  // The tables hold degree `degree`; the sum is truncated to degree nmx and order mmx.
  GeographicReference(const ff::GravityField& field, int degree, double mu, double radius, int nmx = -1, int mmx = -1)
      : mu_over_a_(mu / radius) {
    for (int m = 0; m <= degree; ++m)
      for (int n = m; n <= degree; ++n) {
        c_.push_back(n >= 2 ? field.c_nm(n, m) : 0.0);
        if (m > 0) s_.push_back(n >= 2 ? field.s_nm(n, m) : 0.0);
      }
    harmonic_ = GeographicLib::SphericalHarmonic(c_, s_, degree, nmx < 0 ? degree : nmx, mmx < 0 ? degree : mmx, radius,
                                                 GeographicLib::SphericalHarmonic::FULL);
  }
  SphericalHarmonicGravity::FixedValue operator()(const Vec3& r) const {
    double gx = 0.0, gy = 0.0, gz = 0.0;
    const double v = harmonic_(r.x(), r.y(), r.z(), gx, gy, gz);
    return {mu_over_a_ * v, mu_over_a_ * Vec3(gx, gy, gz)};
  }

 private:
  double mu_over_a_;
  std::vector<double> c_, s_;
  GeographicLib::SphericalHarmonic harmonic_;
};

struct Agreement {
  double max_potential = 0.0;  // max |dU| / |U|_scale
  double max_gradient = 0.0;   // max |dg| / |g|
  bool within(double tolerance) const { return max_potential <= tolerance && max_gradient <= tolerance; }
};

// The comparison shared by the real tests and the deliberately failing one. The potential error is
// relative to the size of the degree-2 term at that radius, mu (a/r)^2 |C̄20| sqrt(5) / r: the
// perturbing potential itself passes through zero near latitude +-35.26 deg (where P2 vanishes),
// so |U| there would be no scale for a rounding error. The gradient never vanishes.
template <class Reference>
Agreement compare(const SphericalHarmonicGravity& model, const Reference& reference, const std::vector<Vec3>& points,
                  double c20_scale) {
  Agreement agreement;
  for (const Vec3& p : points) {
    const auto ours = model.evaluate_fixed(p);
    const auto theirs = reference(p);
    const double r = p.norm();
    const double rho = model.radius() / r;
    const double potential_scale = model.mu() / r * rho * rho * c20_scale;
    agreement.max_potential =
        std::max(agreement.max_potential, std::abs(ours.potential - theirs.potential) / potential_scale);
    agreement.max_gradient =
        std::max(agreement.max_gradient, (ours.gradient - theirs.gradient).norm() / theirs.gradient.norm());
  }
  return agreement;
}

double c20_scale(const ff::GravityField& field) { return std::abs(field.c_nm(2, 0)) * std::sqrt(5.0); }

// Both evaluations sum ~700 terms; each rounding is ~1.1e-16 of a partial sum that is at most a
// few times the result (the C20 term dominates), so a few 1e-15 is the expected disagreement
// (measured: 4.7e-15 at most over 2e5 random points of the shell). 2e-14 leaves a factor 4.
constexpr double kGeographicTolerance = 2e-14;

TEST(SphericalHarmonics, Egm96AgreesWithGeographicLib) {
  const SphericalHarmonicGravity model(egm96(), 36, 36, frozen());
  const GeographicReference reference(egm96(), 36, model.mu(), model.radius());
  const std::vector<Vec3> points = test_points();
  const Agreement agreement = compare(model, reference, points, c20_scale(egm96()));
  std::printf("EGM96 36x36 vs GeographicLib at %zu points: max rel. error potential %.3g, gradient %.3g\n",
              points.size(), agreement.max_potential, agreement.max_gradient);
  RecordProperty("max_rel_error_potential", std::to_string(agreement.max_potential));
  RecordProperty("max_rel_error_gradient", std::to_string(agreement.max_gradient));
  EXPECT_TRUE(agreement.within(kGeographicTolerance));
}

TEST(SphericalHarmonics, ExactPolesAreOrdinaryPoints) {
  // No division by cos(lat): the exact pole gives finite values (its horizontal gradient comes
  // from the order-1 terms), continuous with points 1e-9 deg away.
  const SphericalHarmonicGravity model(egm96(), 36, 36, frozen());
  for (double sign : {1.0, -1.0}) {
    const auto pole = model.evaluate_fixed(Vec3(0.0, 0.0, sign * 1.1));
    EXPECT_TRUE(std::isfinite(pole.potential));
    EXPECT_TRUE(pole.gradient.allFinite());
    const auto near = model.evaluate_fixed(from_spherical(1.1, sign * (90.0 - 1e-9), 30.0));
    // The offset is 1.7e-11 rad; the field changes by about 36 * offset relative.
    EXPECT_NEAR(near.potential, pole.potential, 1e-9 * std::abs(pole.potential));
    EXPECT_NEAR((near.gradient - pole.gradient).norm(), 0.0, 1e-9 * pole.gradient.norm());
  }
}

TEST(SphericalHarmonics, HighDegreeSyntheticFieldAgreesWithGeographicLib) {
  // Degree 150, random coefficients with a Kaula-like decay 1e-5 / n^2: the recursion beyond 36.
  constexpr int kDegree = 150;
  ff::GravityField field = ff::zero_field("synthetic", 3.986004415e14, 6378136.3, kDegree);
  Uniform uniform(7);
  for (int n = 2; n <= kDegree; ++n)
    for (int m = 0; m <= n; ++m) {
      field.c[ff::GravityField::index(n, m)] = uniform(-1.0, 1.0) * 1e-5 / (n * n);
      if (m > 0) field.s[ff::GravityField::index(n, m)] = uniform(-1.0, 1.0) * 1e-5 / (n * n);
    }
  field.c[ff::GravityField::index(2, 0)] = -0.484165371736e-3;
  const SphericalHarmonicGravity model(field, kDegree, kDegree, frozen());
  const GeographicReference reference(field, kDegree, model.mu(), model.radius());
  const Agreement agreement = compare(model, reference, test_points(), c20_scale(field));
  std::printf("synthetic 150x150 vs GeographicLib: max rel. error potential %.3g, gradient %.3g\n",
              agreement.max_potential, agreement.max_gradient);
  // 11000 terms instead of 700, with the same per-term rounding: five times the room.
  EXPECT_TRUE(agreement.within(1e-13));
}

TEST(SphericalHarmonics, GeographicCheckRejectsPerturbedInput) {
  // Deliberately failing inputs for compare(): one small coefficient off by 1e-6 of itself
  // (C̄71 = 2.8e-7, so 3e-13 absolute, 3e-10 of the C20 scale), and the points moved by 1 mm.
  const SphericalHarmonicGravity model(egm96(), 36, 36, frozen());
  ff::GravityField altered = egm96();
  altered.c[ff::GravityField::index(7, 1)] *= 1.0 + 1e-6;
  const GeographicReference perturbed(altered, 36, model.mu(), model.radius());
  const std::vector<Vec3> points = test_points();
  EXPECT_FALSE(compare(model, perturbed, points, c20_scale(egm96())).within(kGeographicTolerance));
  const GeographicReference reference(egm96(), 36, model.mu(), model.radius());
  const auto shifted = [&](const Vec3& p) { return reference(p + Vec3(1.6e-10, 0.0, 0.0)); };
  EXPECT_FALSE(compare(model, shifted, points, c20_scale(egm96())).within(kGeographicTolerance));
}

// ----- gradient against finite differences of the potential -----------------------------------

// 8-point central difference (error O(h^8)) of the potential along each axis.
Vec3 finite_difference_gradient(const SphericalHarmonicGravity& model, const Vec3& p, double h) {
  static constexpr double weights[4] = {4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
  Vec3 gradient;
  for (int axis = 0; axis < 3; ++axis) {
    double sum = 0.0;
    for (int k = 1; k <= 4; ++k) {
      Vec3 plus = p, minus = p;
      plus[axis] += k * h;
      minus[axis] -= k * h;
      sum += weights[k - 1] * (model.evaluate_fixed(plus).potential - model.evaluate_fixed(minus).potential);
    }
    gradient[axis] = sum / h;
  }
  return gradient;
}

double max_finite_difference_error(const SphericalHarmonicGravity& model, const std::vector<Vec3>& points,
                                   const SphericalHarmonicGravity& potential_model) {
  double worst = 0.0;
  for (const Vec3& p : points) {
    const Vec3 fd = finite_difference_gradient(potential_model, p, 1e-3);
    const Vec3 g = model.evaluate_fixed(p).gradient;
    worst = std::max(worst, (g - fd).norm() / g.norm());
  }
  return worst;
}

// h = 1e-3 R_E: truncation ~ h^8 n^9 / 630 relative for the top degree n = 36 terms (~1e-13,
// and those terms are 1e-5 of the total); rounding ~ 1e-16 |U| / h ~ 1e-13 of |grad U|.
constexpr double kFiniteDifferenceTolerance = 1e-11;

TEST(SphericalHarmonics, GradientMatchesFiniteDifferences) {
  const SphericalHarmonicGravity model(egm96(), 36, 36, frozen());
  std::vector<Vec3> points = test_points();
  points.resize(200);
  const double worst = max_finite_difference_error(model, points, model);
  std::printf("gradient vs 8th-order finite difference: max rel. error %.3g\n", worst);
  EXPECT_LE(worst, kFiniteDifferenceTolerance);
}

TEST(SphericalHarmonics, FiniteDifferenceCheckRejectsAnInconsistentPotential) {
  // Deliberately failing input: the potential of a field with C̄22 changed by 1e-7 of itself.
  const SphericalHarmonicGravity model(egm96(), 36, 36, frozen());
  ff::GravityField altered = egm96();
  altered.c[ff::GravityField::index(2, 2)] *= 1.0 + 1e-7;
  const SphericalHarmonicGravity other(altered, 36, 36, frozen());
  std::vector<Vec3> points = test_points();
  points.resize(200);
  EXPECT_GT(max_finite_difference_error(model, points, other), kFiniteDifferenceTolerance);
}

// ----- degree 2 against the closed-form J2 model ----------------------------------------------

double max_j2_error(const SphericalHarmonicGravity& model, const ff::J2Gravity& j2, const std::vector<Vec3>& points) {
  double worst = 0.0;
  for (const Vec3& p : points) {
    Vec3 a_model = Vec3::Zero(), a_j2 = Vec3::Zero();
    model.add_acceleration(0.0, std::span<const Vec3>(&p, 1), std::span<Vec3>(&a_model, 1));
    j2.add_acceleration(0.0, std::span<const Vec3>(&p, 1), std::span<Vec3>(&a_j2, 1));
    worst = std::max(worst, (a_model - a_j2).norm() / a_j2.norm());
    const double potential_scale = std::abs(j2.potential(Vec3(p.norm(), 0.0, 0.0)));
    worst = std::max(worst, std::abs(model.potential(0.0, p) - j2.potential(p)) / potential_scale);
  }
  return worst;
}

// Two exact formulas of ~15 roundings each, the spherical-harmonic one splitting the gradient into
// radial and tangential parts that partly cancel near the poles: measured 2.7e-15 at most over
// 2e4 points; 5e-15 is the bound.
constexpr double kJ2Tolerance = 5e-15;

TEST(SphericalHarmonics, DegreeTwoZonalEqualsClosedFormJ2) {
  ff::GravityField field = ff::zero_field("C20 only", egm96().gm_m3_s2, egm96().radius_m, 2);
  field.c[ff::GravityField::index(2, 0)] = egm96().c_nm(2, 0);
  const SphericalHarmonicGravity model(field, 2, 2, ff::EarthRotation(1.234, true));
  const ff::J2Gravity j2(-std::sqrt(5.0) * field.c_nm(2, 0), model.mu(), model.radius());
  const double worst = max_j2_error(model, j2, test_points());
  std::printf("C20-only field vs closed-form J2: max rel. error %.3g\n", worst);
  EXPECT_LE(worst, kJ2Tolerance);
}

TEST(SphericalHarmonics, J2CheckRejectsAWrongJ2) {
  // Deliberately failing input: J2 off by 1e-13 relative (20 times the tolerance).
  ff::GravityField field = ff::zero_field("C20 only", egm96().gm_m3_s2, egm96().radius_m, 2);
  field.c[ff::GravityField::index(2, 0)] = egm96().c_nm(2, 0);
  const SphericalHarmonicGravity model(field, 2, 2, frozen());
  const ff::J2Gravity j2(-std::sqrt(5.0) * field.c_nm(2, 0) * (1.0 + 1e-13), model.mu(), model.radius());
  EXPECT_GT(max_j2_error(model, j2, test_points()), kJ2Tolerance);
}

// ----- Earth rotation -------------------------------------------------------------------------

std::vector<Vec3> accelerations(const SphericalHarmonicGravity& model, double t_tu, const std::vector<Vec3>& r) {
  std::vector<Vec3> a(r.size(), Vec3::Zero());
  model.add_acceleration(t_tu, r, a);
  return a;
}

double max_relative_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, (a[k] - b[k]).norm() / b[k].norm());
  return worst;
}

// After one turn eta differs from eta + 2 pi by the rounding of eta (~1e-15 rad); the tesseral
// part of the field turns with it, changing the acceleration by <~ m * 1e-15 * |tesseral part|.
constexpr double kPeriodTolerance = 1e-13;
const double kSiderealPeriodTu = ff::units::two_pi / ff::units::earth_rotation_rad_tu;

TEST(SphericalHarmonics, RotatingFieldRepeatsAfterOneTurn) {
  const SphericalHarmonicGravity model(egm96(), 36, 36, ff::EarthRotation(ff::Epoch{}, true));
  std::vector<Vec3> points = test_points();
  points.resize(100);
  const double t0 = 12.345;
  const double worst =
      max_relative_difference(accelerations(model, t0 + kSiderealPeriodTu, points), accelerations(model, t0, points));
  std::printf("rotating field, t and t + 2 pi / n_E: max rel. difference %.3g\n", worst);
  EXPECT_LE(worst, kPeriodTolerance);
}

TEST(SphericalHarmonics, PeriodCheckRejectsHalfATurn) {
  // Deliberately failing input: after half a turn the tesseral terms (C̄21, C̄22, ...) differ.
  const SphericalHarmonicGravity model(egm96(), 36, 36, ff::EarthRotation(ff::Epoch{}, true));
  std::vector<Vec3> points = test_points();
  points.resize(100);
  EXPECT_GT(max_relative_difference(accelerations(model, 12.345 + 0.5 * kSiderealPeriodTu, points),
                                    accelerations(model, 12.345, points)),
            kPeriodTolerance);
}

TEST(SphericalHarmonics, FrozenFieldIsConstantAndEqualsTheEpochField) {
  const ff::Epoch epoch{};
  const SphericalHarmonicGravity frozen_model(egm96(), 36, 36, ff::EarthRotation(epoch, false));
  const SphericalHarmonicGravity rotating_model(egm96(), 36, 36, ff::EarthRotation(epoch, true));
  std::vector<Vec3> points = test_points();
  points.resize(50);
  const auto at_epoch = accelerations(rotating_model, 0.0, points);
  for (double t : {0.0, 1.0, 0.3 * kSiderealPeriodTu, 1e5}) {
    const auto a = accelerations(frozen_model, t, points);
    for (std::size_t k = 0; k < points.size(); ++k) EXPECT_EQ(a[k], at_epoch[k]) << "t = " << t;  // bitwise: same eta
  }
}

TEST(SphericalHarmonics, InertialAccelerationIsTheRotatedFixedField) {
  // A point at rest in the Earth-fixed frame: r_inertial = Rz(eta) r_fixed, a = Rz(eta) grad_fixed.
  const ff::EarthRotation rotation(0.7, true);
  const SphericalHarmonicGravity model(egm96(), 36, 36, rotation);
  const Vec3 r_fixed = from_spherical(1.1, 40.0, 25.0);
  const auto fixed = model.evaluate_fixed(r_fixed);
  for (double t : {0.0, 3.0, 250.0}) {
    const double eta = rotation.angle_rad(t);
    const Eigen::AngleAxisd to_inertial(eta, Vec3::UnitZ());
    const Vec3 r_inertial = to_inertial * r_fixed;
    Vec3 a = Vec3::Zero();
    model.add_acceleration(t, std::span<const Vec3>(&r_inertial, 1), std::span<Vec3>(&a, 1));
    // Rotating there and back costs a few roundings of |r| and |a|.
    EXPECT_LE((a - to_inertial * fixed.gradient).norm(), 1e-14 * fixed.gradient.norm()) << "t = " << t;
    EXPECT_NEAR(model.potential(t, r_inertial), fixed.potential, 1e-14 * std::abs(fixed.potential));
  }
}

// ----- batching and allocation ----------------------------------------------------------------

TEST(SphericalHarmonics, FormationAccelerationIsPerSatellite) {
  const SphericalHarmonicGravity model(egm96(), 36, 30, ff::EarthRotation(0.3, true));
  std::vector<Vec3> points = test_points();
  points.resize(11);
  const auto together = accelerations(model, 5.0, points);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto alone = accelerations(model, 5.0, {points[k]});
    EXPECT_EQ(together[k], alone[0]) << k;  // bitwise
  }
}

// The same formulation as a plain scalar loop over orders and degrees (no SIMD packing, no
// interleaving), operation for operation: the packed evaluation must reproduce it bit for bit.
SphericalHarmonicGravity::FixedValue plain_pines(const ff::GravityField& field, int degree, int order, double mu,
                                                 double radius, const Vec3& p) {
  const auto sqrt_ratio = [](double a, double b) { return std::sqrt(a / b); };
  const auto coefficient = [&](const std::vector<double>& table, int n, int m) {
    return (n >= 2 && m <= order) ? table[ff::GravityField::index(n, m)] : 0.0;
  };
  const double inv_r = 1.0 / std::sqrt(p.x() * p.x() + p.y() * p.y() + p.z() * p.z());
  const double s = p.x() * inv_r, t = p.y() * inv_r, u = p.z() * inv_r;
  const double rho = radius * inv_r, rho_u = rho * u, rho2 = rho * rho;
  double zr = 1.0, zi = 0.0, zr1 = 0.0, zi1 = 0.0, v = 0.0, ds_total = 0.0, dt_total = 0.0, du_total = 0.0,
         radial_total = 0.0;
  double rho_j = 1.0, diagonal = 1.0;
  for (int j = 0; j <= std::min(order + 1, degree); ++j) {
    if (j > 0) {
      rho_j *= rho;
      diagonal *= (j == 1 ? std::sqrt(3.0) : sqrt_ratio(2.0 * j + 1.0, 2.0 * j));
    }
    double gc = 0.0, gs = 0.0, rc = 0.0, rs = 0.0, dc = 0.0, ds = 0.0, q1 = 0.0, q2 = 0.0, w = 2.0 * j + 1.0;
    for (int n = j; n <= degree; ++n) {
      double q;
      if (n == j) {
        q = diagonal * rho_j;
      } else {
        const double dn = n, dj = j;
        const double alpha = sqrt_ratio((2.0 * dn + 1.0) * (2.0 * dn - 1.0), (dn - dj) * (dn + dj));
        const double beta = (n == j + 1) ? 0.0
                                         : sqrt_ratio((2.0 * dn + 1.0) * (dn + dj - 1.0) * (dn - dj - 1.0),
                                                      (dn - dj) * (dn + dj) * (2.0 * dn - 3.0));
        q = (alpha * rho_u) * q1 - (beta * rho2) * q2;
        w += 1.0;
      }
      q2 = q1;
      q1 = q;
      double kc = 0.0, ks = 0.0;
      if (j >= 1) {
        const double m = j - 1;
        const double k = sqrt_ratio((n - m) * (n + m + 1.0), m == 0 ? 2.0 : 1.0);
        kc = k * coefficient(field.c, n, j - 1);
        ks = k * coefficient(field.s, n, j - 1);
      }
      const double cq = coefficient(field.c, n, j) * q, sq = coefficient(field.s, n, j) * q;
      gc += cq;
      gs += sq;
      rc += w * cq;
      rs += w * sq;
      dc += kc * q;
      ds += ks * q;
    }
    v += zr * gc + zi * gs;
    radial_total += zr * rc + zi * rs;
    ds_total += j * (zr1 * gc + zi1 * gs);
    dt_total += j * (zr1 * gs - zi1 * gc);
    du_total += zr1 * dc + zi1 * ds;
    const double next_r = zr * s - zi * t, next_i = zr * t + zi * s;
    zr1 = zr;
    zi1 = zi;
    zr = next_r;
    zi = next_i;
  }
  const double mu_over_r = mu * inv_r, scale = mu_over_r * inv_r;
  const double radial = radial_total + u * du_total;
  return {mu_over_r * v,
          Vec3(scale * (ds_total - s * radial), scale * (dt_total - t * radial), scale * (du_total - u * radial))};
}

// The check shared by the real test and the deliberately failing one: bitwise equality.
bool bitwise_equal(const SphericalHarmonicGravity::FixedValue& a, const SphericalHarmonicGravity::FixedValue& b) {
  return a.potential == b.potential && a.gradient == b.gradient;
}

TEST(SphericalHarmonics, PackedEvaluationIsBitwiseThePlainLoop) {
  // Degree/order pairs that exercise every pairing path: odd and even numbers of orders, order
  // truncation (an extra order M + 1 feeding d/du of order M), degree 2.
  const int cases[][2] = {{36, 36}, {36, 35}, {36, 30}, {36, 29}, {36, 0}, {36, 1}, {2, 2}, {2, 0}, {3, 3}, {5, 2}};
  const std::vector<Vec3> points = test_points();
  for (const auto& [degree, order] : cases) {
    const SphericalHarmonicGravity model(egm96(), degree, order, frozen());
    int mismatches = 0;
    for (const Vec3& p : points)
      mismatches +=
          !bitwise_equal(model.evaluate_fixed(p), plain_pines(egm96(), degree, order, model.mu(), model.radius(), p));
    EXPECT_EQ(mismatches, 0) << degree << "x" << order;
  }
}

TEST(SphericalHarmonics, BitwiseCheckRejectsAOneUlpShift) {
  // Deliberately failing input: the reference evaluated one ulp away in x.
  const SphericalHarmonicGravity model(egm96(), 36, 36, frozen());
  const Vec3 p = from_spherical(1.1, 20.0, 30.0);
  const Vec3 shifted(std::nextafter(p.x(), 2.0), p.y(), p.z());
  EXPECT_FALSE(
      bitwise_equal(model.evaluate_fixed(p), plain_pines(egm96(), 36, 36, model.mu(), model.radius(), shifted)));
}

TEST(SphericalHarmonics, AccelerationDoesNotAllocate) {
  const SphericalHarmonicGravity model(egm96(), 36, 36, ff::EarthRotation(0.3, true));
  std::vector<Vec3> points = test_points();
  points.resize(9);
  std::vector<Vec3> a(points.size(), Vec3::Zero());
  const long before = ff::test::allocations();
  model.add_acceleration(1.0, points, a);
  const double u = model.potential(1.0, points[0]);
  const auto value = model.evaluate_fixed(points[1]);
  EXPECT_EQ(ff::test::allocations(), before);
  EXPECT_TRUE(std::isfinite(u + value.potential));
  // The counter is live: building the description string allocates.
  const std::string text = model.description();
  EXPECT_GT(ff::test::allocations(), before);
  EXPECT_FALSE(text.empty());
}

TEST(SphericalHarmonics, EveryDegreeAndOrderTruncationAgreesWithGeographicLib) {
  // GeographicLib truncates by itself (its nmx, mmx arguments) from the full 36x36 tables.
  std::vector<Vec3> points = test_points();
  points.resize(150);
  double worst = 0.0;
  for (int degree : {2, 3, 4, 5, 8, 36})
    for (int order = 0; order <= degree; ++order) {
      const SphericalHarmonicGravity model(egm96(), degree, order, frozen());
      const GeographicReference reference(egm96(), 36, model.mu(), model.radius(), degree, order);
      const Agreement agreement = compare(model, reference, points, c20_scale(egm96()));
      worst = std::max({worst, agreement.max_potential, agreement.max_gradient});
      EXPECT_TRUE(agreement.within(kGeographicTolerance)) << degree << "x" << order;
    }
  std::printf("all truncations N x M (N = 2, 3, 4, 5, 8, 36) vs GeographicLib: max rel. error %.3g\n", worst);
}

TEST(SphericalHarmonics, ScalesTheFieldConstantsToPaperUnits) {
  const SphericalHarmonicGravity model(egm96(), 36, 36, frozen());
  EXPECT_DOUBLE_EQ(model.mu(), 398600.4415 / ff::units::gm_earth_km3_s2);
  EXPECT_DOUBLE_EQ(model.radius(), 6378.1363 / 6378.137);
}

TEST(SphericalHarmonics, RejectsBadDegreeAndOrder) {
  EXPECT_THROW(SphericalHarmonicGravity(egm96(), 37, 36, frozen()), std::invalid_argument);
  EXPECT_THROW(SphericalHarmonicGravity(egm96(), 1, 1, frozen()), std::invalid_argument);
  EXPECT_THROW(SphericalHarmonicGravity(egm96(), 20, 21, frozen()), std::invalid_argument);
  EXPECT_THROW(SphericalHarmonicGravity(egm96(), 20, -1, frozen()), std::invalid_argument);
}

}  // namespace

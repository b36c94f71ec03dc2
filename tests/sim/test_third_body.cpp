// Third-body (Sun, Moon) tidal acceleration (sim/gravity/third_body.hpp).
#include "sim/gravity/third_body.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "support/allocation_counter.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <vector>

#include "sim/ephemeris/epoch.hpp"
#include "sim/units.hpp"

namespace {

using ff::Body;
using ff::Vec3;

constexpr double eps = std::numeric_limits<double>::epsilon();

// 113-bit reference arithmetic (GCC's __float128; + - * / are exact-rounded in libgcc).
__extension__ typedef __float128 quad;

quad quad_sqrt(quad x) {
  if (x == 0) return 0;
  quad y = std::sqrt(static_cast<double>(x));  // 53 bits; three Newton steps give > 113
  for (int k = 0; k < 3; ++k) y = (y + x / y) / 2;
  return y;
}

struct Quad3 {
  quad x, y, z;
};
Quad3 to_quad(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
quad dot(const Quad3& a, const Quad3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Quad3 minus(const Quad3& a, const Quad3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

// The textbook formula gm ((r_b - r)/|r_b - r|^3 - r_b/|r_b|^3) in 113-bit arithmetic: its
// cancellation costs ~log2(|r_b|/|r|) <= 15 bits, leaving ~1e-29 relative accuracy.
Vec3 tidal_reference(const Vec3& r, const Vec3& r_b, double gm) {
  const Quad3 rq = to_quad(r);
  const Quad3 bq = to_quad(r_b);
  const Quad3 d = minus(bq, rq);
  const quad d2 = dot(d, d);
  const quad b2 = dot(bq, bq);
  const quad inv_d3 = 1 / (d2 * quad_sqrt(d2));
  const quad inv_b3 = 1 / (b2 * quad_sqrt(b2));
  const quad g = gm;
  return Vec3(static_cast<double>(g * (d.x * inv_d3 - bq.x * inv_b3)),
              static_cast<double>(g * (d.y * inv_d3 - bq.y * inv_b3)),
              static_cast<double>(g * (d.z * inv_d3 - bq.z * inv_b3)));
}

// The same textbook formula in double: what the stable form replaces.
Vec3 tidal_naive(const Vec3& r, const Vec3& r_b, double gm) {
  const Vec3 d = r_b - r;
  const double d2 = d.squaredNorm();
  const double b2 = r_b.squaredNorm();
  return gm * (d / (d2 * std::sqrt(d2)) - r_b / (b2 * std::sqrt(b2)));
}

// The tidal potential gm (1/|r_b - r| - r.r_b/|r_b|^3) less the constant gm/|r_b|, in 113-bit
// arithmetic, with 1/|d| - 1/|r_b| = (|r_b|^2 - |d|^2)/(|d| |r_b| (|d| + |r_b|)) and
// |r_b|^2 - |d|^2 = 2 r.r_b - r.r (exact algebra) so that the constant never appears.
quad tidal_potential(const Quad3& r, const Quad3& r_b, quad gm) {
  const Quad3 d = minus(r_b, r);
  const quad d_norm = quad_sqrt(dot(d, d));
  const quad b2 = dot(r_b, r_b);
  const quad b_norm = quad_sqrt(b2);
  const quad r_dot_b = dot(r, r_b);
  return gm * ((2 * r_dot_b - dot(r, r)) / (d_norm * b_norm * (d_norm + b_norm)) - r_dot_b / (b2 * b_norm));
}

// Central-difference gradient of tidal_potential with step h (R_E), in 113-bit arithmetic.
Vec3 potential_gradient(const Vec3& r, const Vec3& r_b, double gm, double h) {
  const Quad3 rq = to_quad(r);
  const Quad3 bq = to_quad(r_b);
  Vec3 gradient;
  for (int axis = 0; axis < 3; ++axis) {
    Quad3 plus = rq;
    Quad3 minus_h = rq;
    quad* plus_component = axis == 0 ? &plus.x : (axis == 1 ? &plus.y : &plus.z);
    quad* minus_component = axis == 0 ? &minus_h.x : (axis == 1 ? &minus_h.y : &minus_h.z);
    *plus_component += h;
    *minus_component -= h;
    gradient[axis] = static_cast<double>((tidal_potential(plus, bq, gm) - tidal_potential(minus_h, bq, gm)) / (2 * h));
  }
  return gradient;
}

// Bodies and satellite positions to test at: the Sun and the Moon of several dates, and
// satellites at 7000 km along, against and across the body direction and in random
// directions, plus farther out (GEO, 6.6 R_E; and 30 R_E, half-way to the Moon, where
// |q| ~ 0.75 is far from small).
struct Case {
  Vec3 r, r_b;
  double gm;
  const char* body;
};

std::vector<Case> cases() {
  const ff::Epoch epoch = ff::parse_epoch("2015-01-01");
  const double r_7000 = ff::units::km_to_re(7000.0);
  std::vector<Case> all;
  std::mt19937_64 generator(42);
  std::normal_distribution<double> normal;
  for (Body body : {Body::sun, Body::moon}) {
    const double gm = body == Body::sun ? ff::units::gm_sun : ff::units::gm_moon;
    for (double day : {0.0, 91.3, 200.7}) {
      const Vec3 r_b = ff::geocentric_position(body, ff::epoch_plus_tu(epoch, ff::units::days_to_tu(day)));
      const Vec3 along = r_b.normalized();
      const Vec3 across = along.cross(Vec3::UnitZ()).normalized();
      for (const Vec3& direction : {along, Vec3(-along), across, Vec3(along.cross(across))}) {
        all.push_back({r_7000 * direction, r_b, gm, body == Body::sun ? "Sun" : "Moon"});
      }
      for (int k = 0; k < 8; ++k) {
        const Vec3 direction = Vec3(normal(generator), normal(generator), normal(generator)).normalized();
        all.push_back({(k < 4 ? r_7000 : 6.6) * direction, r_b, gm, body == Body::sun ? "Sun" : "Moon"});
      }
      all.push_back({30.0 * along, r_b, gm, body == Body::sun ? "Sun" : "Moon"});
    }
  }
  return all;
}

// |a - reference| <= tolerance, as a relative-and-absolute check.
bool close(const Vec3& a, const Vec3& reference, double tolerance) { return (a - reference).norm() <= tolerance; }

// Finite-difference step and its error bound: the central difference errs by h^2/6 times
// the third derivative, and |d^3 (1/|x|)/dx^3| <= 6/|x|^4 along any axis, so each component
// is off by at most h^2 gm/|d|^4 (the linear term of the potential has no third derivative).
// The 113-bit rounding of the potential adds ~1e-34 |r_b|/|r| |U| / h, negligible at h = 1e-6.
constexpr double fd_step = 1e-6;
double fd_tolerance(const Case& c, const Vec3& a) {
  const double d = (c.r_b - c.r).norm();
  return std::sqrt(3.0) * fd_step * fd_step * c.gm / (d * d * d * d) + 16.0 * eps * a.norm();
}

TEST(ThirdBody, EqualsGradientOfTidalPotential) {
  double worst_relative = 0.0;
  for (const Case& c : cases()) {
    const Vec3 a = ff::tidal_acceleration(c.r, c.r_b, c.gm);
    const Vec3 gradient = potential_gradient(c.r, c.r_b, c.gm, fd_step);
    worst_relative = std::max(worst_relative, (a - gradient).norm() / a.norm());
    EXPECT_TRUE(close(a, gradient, fd_tolerance(c, a))) << c.body << " r = " << c.r.transpose();
  }
  std::printf("max |a - grad U|/|a| = %.2e\n", worst_relative);
}

TEST(ThirdBody, GradientCheckRejectsPerturbedAcceleration) {
  // 1e-10 relative is far above the Moon's bound (~2e-14 + 16 eps) and the Sun's.
  for (const Case& c : cases()) {
    const Vec3 a = ff::tidal_acceleration(c.r, c.r_b, c.gm) * (1.0 + 1e-10);
    EXPECT_FALSE(close(a, potential_gradient(c.r, c.r_b, c.gm, fd_step), fd_tolerance(c, a))) << c.body;
  }
}

// The stable form is accurate to a few ulps of |a|: 16 eps |a| allows for the dozen
// roundings of q, F(q), |d|^3 and the final sum.
double stable_tolerance(const Vec3& a) { return 16.0 * eps * a.norm(); }

// The naive double formula rounds each of its two terms, of sizes gm/|r_b - r|^2 and
// gm/|r_b|^2, to a few ulps (the subtraction r_b - r, the norm, the power, the division, the
// product by gm): 16 eps gm (1/|r_b - r|^2 + 1/|r_b|^2) bounds its error.
double naive_tolerance(const Case& c) {
  return 16.0 * eps * c.gm * (1.0 / (c.r_b - c.r).squaredNorm() + 1.0 / c.r_b.squaredNorm());
}

TEST(ThirdBody, StableFormMatches113BitReference) {
  double worst_stable = 0.0;
  double worst_naive[2] = {0.0, 0.0};  // Sun, Moon
  for (const Case& c : cases()) {
    const Vec3 reference = tidal_reference(c.r, c.r_b, c.gm);
    const Vec3 a = ff::tidal_acceleration(c.r, c.r_b, c.gm);
    worst_stable = std::max(worst_stable, (a - reference).norm() / reference.norm());
    double& naive = worst_naive[c.gm == ff::units::gm_sun ? 0 : 1];
    naive = std::max(naive, (tidal_naive(c.r, c.r_b, c.gm) - reference).norm() / reference.norm());
    EXPECT_TRUE(close(a, reference, stable_tolerance(reference))) << c.body << " r = " << c.r.transpose();
  }
  std::printf("stable form: max relative error %.2e; naive double form: Sun %.2e, Moon %.2e\n", worst_stable,
              worst_naive[0], worst_naive[1]);
}

TEST(ThirdBody, StableFormAgreesWithNaiveFormulaForMoon) {
  double worst_fraction_of_bound = 0.0;
  for (const Case& c : cases()) {
    if (c.gm != ff::units::gm_moon) continue;
    const Vec3 a = ff::tidal_acceleration(c.r, c.r_b, c.gm);
    const Vec3 naive = tidal_naive(c.r, c.r_b, c.gm);
    worst_fraction_of_bound = std::max(worst_fraction_of_bound, (a - naive).norm() / naive_tolerance(c));
    EXPECT_TRUE(close(a, naive, naive_tolerance(c))) << c.r.transpose();
  }
  std::printf("Moon: max |stable - naive| = %.2f of the naive rounding bound\n", worst_fraction_of_bound);
}

TEST(ThirdBody, ReferenceChecksRejectPerturbedAcceleration) {
  for (const Case& c : cases()) {
    const Vec3 reference = tidal_reference(c.r, c.r_b, c.gm);
    // 1e-11 relative: above 16 eps (3.6e-15) and above the naive bound for the Moon, at most
    // 16 eps |r_b|/|r| ~ 2e-13 relative (at 7000 km, across the Earth-Moon line).
    const Vec3 perturbed = ff::tidal_acceleration(c.r, c.r_b, c.gm) * (1.0 + 1e-11);
    EXPECT_FALSE(close(perturbed, reference, stable_tolerance(reference))) << c.body;
    if (c.gm == ff::units::gm_moon) {
      EXPECT_FALSE(close(perturbed, tidal_naive(c.r, c.r_b, c.gm), naive_tolerance(c)));
    }
  }
}

// The tide of a body at distance rho on a point at distance r: to first order in r/rho,
// |a| = (gm r/rho^3) sqrt(1 + 3 cos^2 theta), between gm r/rho^3 (across) and 2 gm r/rho^3
// (along); the next order changes it by < 4 r/rho relative. As a fraction of the Earth's
// central acceleration 1/r^2 at 7000 km that is 3e-8..7e-8 for the Sun and 6e-8..2e-7 for the
// Moon: within the brief's "~1e-8..1e-7" decade, which we check as [1e-8, 3e-7].
bool tide_is_sane(const Vec3& a, const Case& c) {
  const double r = c.r.norm();
  const double rho = c.r_b.norm();
  const double first_order = c.gm * r / (rho * rho * rho);
  const double ratio_to_central = a.norm() * r * r;
  return a.norm() >= first_order * (1.0 - 4.0 * r / rho) && a.norm() <= 2.0 * first_order * (1.0 + 4.0 * r / rho) &&
         ratio_to_central >= 1e-8 && ratio_to_central <= 3e-7;
}

TEST(ThirdBody, MagnitudeAt7000KmIsTidal) {
  for (const Case& c : cases()) {
    if (std::abs(c.r.norm() - ff::units::km_to_re(7000.0)) > 1e-12) continue;
    const Vec3 a = ff::tidal_acceleration(c.r, c.r_b, c.gm);
    EXPECT_TRUE(tide_is_sane(a, c)) << c.body << " |a| r^2 = " << a.norm() * c.r.squaredNorm();
  }
}

TEST(ThirdBody, MagnitudeCheckRejectsWrongGm) {
  for (const Case& c : cases()) {
    if (std::abs(c.r.norm() - ff::units::km_to_re(7000.0)) > 1e-12) continue;
    EXPECT_FALSE(tide_is_sane(ff::tidal_acceleration(c.r, c.r_b, 10.0 * c.gm), c)) << c.body;
  }
}

bool is_exactly_zero(const Vec3& a) { return a.x() == 0.0 && a.y() == 0.0 && a.z() == 0.0; }

TEST(ThirdBody, ZeroAtEarthCentre) {
  for (const Case& c : cases()) EXPECT_TRUE(is_exactly_zero(ff::tidal_acceleration(Vec3::Zero(), c.r_b, c.gm)));
}

TEST(ThirdBody, ZeroCheckRejectsOffsetPoint) {
  const Case c = cases().front();
  EXPECT_FALSE(is_exactly_zero(ff::tidal_acceleration(Vec3(1e-3, 0.0, 0.0), c.r_b, c.gm)));
}

TEST(ThirdBody, ForceModelAddsBothBodies) {
  const ff::Epoch epoch = ff::parse_epoch("2015-06-01T12:00:00");
  const ff::ThirdBodyGravity both({.sun = true, .moon = true}, epoch);
  const std::vector<Vec3> r = {Vec3(1.1, 0.2, -0.1), Vec3(0.0, -1.05, 0.3)};
  std::vector<Vec3> a = {Vec3(1.0, 2.0, 3.0), Vec3(-1.0, 0.5, 0.25)};
  const std::vector<Vec3> start = a;
  const double t_tu = 1234.5;
  both.add_acceleration(t_tu, r, a);
  for (std::size_t k = 0; k < r.size(); ++k) {
    Vec3 expected = start[k];
    expected += ff::tidal_acceleration(r[k], both.sun()->position(t_tu), ff::units::gm_sun);
    expected += ff::tidal_acceleration(r[k], both.moon()->position(t_tu), ff::units::gm_moon);
    EXPECT_EQ(a[k], expected);  // same operations in the same order: bitwise
  }
  EXPECT_EQ(both.name(), "sun_moon");
  EXPECT_EQ(ff::ThirdBodyGravity({.sun = true}, epoch).name(), "sun");
  EXPECT_EQ(ff::ThirdBodyGravity({.moon = true}, epoch).name(), "moon");
  EXPECT_FALSE(ff::ThirdBodyGravity({.moon = true}, epoch).sun().has_value());
  EXPECT_THROW(ff::ThirdBodyGravity({}, epoch), std::invalid_argument);
  EXPECT_THROW(ff::ThirdBodyGravity({.sun = true}, ff::parse_epoch("2200-01-01")), std::invalid_argument);
}

template <class Function>
std::size_t allocations_during(Function&& function) {
  const long before = ff::test::allocations();
  function();
  return static_cast<std::size_t>(ff::test::allocations() - before);
}

TEST(ThirdBody, EvaluationNeverAllocates) {
  const ff::ThirdBodyGravity both({.sun = true, .moon = true}, ff::parse_epoch("2015-01-01"));
  const std::vector<Vec3> r(5, Vec3(1.1, 0.1, 0.0));
  std::vector<Vec3> a(5, Vec3::Zero());
  // 40 days in 0.05-day steps: every step a cache hit or, 60 times, a piece build.
  const std::size_t count = allocations_during([&] {
    for (int step = 0; step < 800; ++step) both.add_acceleration(ff::units::days_to_tu(0.05 * step), r, a);
  });
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(both.sun()->pieces_built() + both.moon()->pieces_built(), 20 + 40);
}

TEST(ThirdBody, AllocationCheckSeesAnAllocation) {
  std::vector<int> escaping;
  EXPECT_GT(allocations_during([&] { escaping.resize(1000); }), 0u);
}

}  // namespace

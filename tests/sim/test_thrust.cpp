// The thruster model (sim/thrust/thrust.hpp): magnitudes, gradients against finite differences of the
// potential, momentum bookkeeping, the one-thruster case, the paper's mean-direction coupling,
// the direction noise, runtime setters and validation.
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/force_builder.hpp"
#include "sim/thrust/thrust.hpp"
#include "sim/thrust/thrust_noise.hpp"

namespace ff {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
using LVec = Eigen::Matrix<long double, 3, 1>;

ThrustConfig config(std::vector<PowerTerm> terms, ThrustCoupling coupling, std::vector<bool> has_thruster = {},
                    double noise = 0.0, std::uint64_t seed = 1) {
  ThrustConfig c;
  c.terms = std::move(terms);
  c.coupling = coupling;
  c.has_thruster = std::move(has_thruster);
  c.direction_noise = noise;
  c.seed = seed;
  return c;
}

ThrustConfig constant_law(double epsilon, ThrustCoupling coupling) { return config({{1.0, epsilon}}, coupling); }

std::vector<Vec3> accelerations(const ThrustForce& force, const std::vector<Vec3>& r) {
  std::vector<Vec3> a(r.size(), Vec3::Zero());
  force.add_acceleration(0.0, r, a);
  return a;
}

// A formation near 1.1 R_E with separations of order `scale` (R_E), from a seed.
std::vector<Vec3> random_formation(SplitMix64& generator, std::size_t n, double scale) {
  const Vec3 centre(0.8, -0.7, 0.3);
  std::vector<Vec3> r;
  for (std::size_t k = 0; k < n; ++k) {
    r.push_back(centre + scale * Vec3(generator.uniform_pm1(), generator.uniform_pm1(), generator.uniform_pm1()));
  }
  return r;
}

// The relative error of |a| against |epsilon| in units of the double epsilon (2^-52), with |a|
// evaluated in long double (x86-64: 64-bit mantissa) so that the measurement adds no rounding of
// its own at this resolution.
double magnitude_error_eps(const Vec3& a, double epsilon) {
  const LVec al = a.cast<long double>();
  const long double magnitude = std::sqrt(al.squaredNorm());
  const long double want = std::abs(static_cast<long double>(epsilon));
  return static_cast<double>(std::abs(magnitude - want) / want / static_cast<long double>(kEps));
}

// The constant law is epsilon times a unit vector computed in double, so |a| cannot be epsilon
// bitwise. First-order bounds with u = eps/2 per rounding: mean_direction rounds |s| (2 u: three
// squares, two sums, sqrt), epsilon / |s| (u) and each component product (u): 4 u = 2 eps.
// pairwise (N = 2) rounds Delta (2 u), 1 / Delta, c / Delta and the component products: 5 u = 2.5 eps.
constexpr double kMeanMagnitudeEps = 2.0;
constexpr double kPairwiseMagnitudeEps = 2.5;

TEST(ThrustConstantLaw, MagnitudeIsEpsilonForBothCouplings) {
  SplitMix64 generator(17);
  double worst_mean = 0.0, worst_pairwise = 0.0;
  for (double epsilon : {1e-6, 3.7e-7, -1e-6, 1.0}) {
    for (double scale : {1e-4, 0.3}) {
      for (int trial = 0; trial < 300; ++trial) {
        for (std::size_t n : {2u, 3u, 6u}) {
          const std::vector<Vec3> r = random_formation(generator, n, scale);
          ThrustForce mean(constant_law(epsilon, ThrustCoupling::mean_direction), n);
          for (const Vec3& a : accelerations(mean, r))
            worst_mean = std::max(worst_mean, magnitude_error_eps(a, epsilon));
          if (n == 2) {  // pairwise sums the pair forces; only for N = 2 is the magnitude epsilon
            ThrustForce pairwise(constant_law(epsilon, ThrustCoupling::pairwise), n);
            for (const Vec3& a : accelerations(pairwise, r)) {
              worst_pairwise = std::max(worst_pairwise, magnitude_error_eps(a, epsilon));
            }
          }
        }
      }
    }
  }
  std::printf("constant law | |a| / epsilon - 1 |: mean_direction %.3f eps, pairwise (N = 2) %.3f eps\n", worst_mean,
              worst_pairwise);
  EXPECT_LE(worst_mean, kMeanMagnitudeEps);
  EXPECT_LE(worst_pairwise, kPairwiseMagnitudeEps);
}

TEST(ThrustConstantLaw, MagnitudeCheckRejectsFewUlpError) {
  const double epsilon = 1e-6;
  const Vec3 a = Vec3(0.0, 0.0, epsilon * (1.0 + 3.0 * kEps));
  EXPECT_GT(magnitude_error_eps(a, epsilon), kPairwiseMagnitudeEps);
}

TEST(ThrustConstantLaw, AnalyticTwoSatelliteLaws) {
  // N = 2, all powers: |grad (c Delta^n)| = |n c| Delta^(n-1), repulsive for n c > 0.
  const std::vector<Vec3> r = {Vec3(1.0, 0.0, 0.0), Vec3(1.0, 3e-4, 4e-4)};  // Delta = 5e-4
  const double delta = (r[1] - r[0]).norm();
  for (double n : {1.0, -1.0, 2.0, 0.5, -2.5}) {
    const double c = 1e-6;
    ThrustForce force(config({{n, c}}, ThrustCoupling::pairwise), 2);
    const std::vector<Vec3> a = accelerations(force, r);
    const double expected = std::abs(n * c) * std::pow(delta, n - 1.0);
    EXPECT_NEAR(a[1].norm(), expected, 8.0 * kEps * expected) << n;  // a few roundings of pow and the norm
    EXPECT_EQ((a[1].dot(r[1] - r[0]) > 0.0), n > 0.0) << "repulsive exactly when n c > 0, n = " << n;
    EXPECT_EQ(a[0], -a[1]) << n;  // bitwise equal and opposite
  }
}

// 8th-order central difference of the potential with respect to coordinate `axis` of satellite k.
// Weights 4/5, -1/5, 4/105, -1/280 (Fornberg 1988); truncation error h^8 f^(9) / 630.
double potential_derivative(const ThrustForce& force, std::vector<Vec3> r, std::size_t k, int axis, double h) {
  static constexpr double weights[4] = {4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
  const double x0 = r[k][axis];
  double derivative = 0.0;
  for (int m = 1; m <= 4; ++m) {
    r[k][axis] = x0 + m * h;
    const double plus = force.potential(r);
    r[k][axis] = x0 - m * h;
    const double minus = force.potential(r);
    derivative += weights[m - 1] * (plus - minus);
  }
  return derivative / h;
}

// Error of the accelerations against the finite-difference gradient, relative to the size the
// gradient would have without cancellations, G_k = sum_j sum_n |n c_n| Delta_jk^(n-1) (terms of
// opposite sign can cancel, and the finite differences round at the size of the terms, not of their
// sum). With h = 2e-3 Delta_min the rounding of the potential contributes ~eps |R| / h ~ 1e-13 G /|n|
// and the truncation ~ (h/Delta)^8 * 12!/(3! 630) ~ 3e-17 for n = -4 (the most curved law tested).
constexpr double kGradientTolerance = 5e-12;  // measured 5.6e-13

double gradient_error(const ThrustForce& force, const std::vector<Vec3>& r, const std::vector<Vec3>& a, double h) {
  double worst = 0.0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    Vec3 fd;
    for (int axis = 0; axis < 3; ++axis) fd[axis] = potential_derivative(force, r, k, axis, h);
    double scale = 0.0;
    for (std::size_t j = 0; j < r.size(); ++j) {
      if (j == k) continue;
      const double delta = (r[k] - r[j]).norm();
      for (const PowerTerm& term : force.terms()) {
        scale += std::abs(term.power * term.coefficient) * std::pow(delta, term.power - 1.0);
      }
    }
    worst = std::max(worst, (a[k] - fd).norm() / scale);
  }
  return worst;
}

std::vector<std::vector<PowerTerm>> gradient_laws() {
  std::vector<std::vector<PowerTerm>> laws;
  for (int twice = -8; twice <= 8; ++twice) {
    if (twice != 0) laws.push_back({{0.5 * twice, 1e-6}});
  }
  laws.push_back({{1.0, 1e-6}, {-1.0, 2e-7}});
  laws.push_back({{1.0, 1e-6}, {2.0, 3e-6}, {0.5, -1e-6}, {-3.0, 1e-9}});
  laws.push_back({{0.3, 2e-6}, {-1.7, 5e-7}});  // non-half-integer powers take the std::pow path
  return laws;
}

TEST(ThrustGradient, PowerLawsMatchFiniteDifferencesOfPotential) {
  // Positions near the origin: the force depends on differences only, and small coordinates keep
  // the finite-difference steps exact in floating point.
  const std::vector<Vec3> unit = {Vec3(0.1, 0.2, -0.1), Vec3(0.7, -0.5, 0.4), Vec3(-0.6, 0.9, 0.6)};
  double worst = 0.0;
  for (double scale : {1.0, 1e-4}) {
    std::vector<Vec3> r;
    for (const Vec3& p : unit) r.push_back(scale * p);
    double delta_min = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < r.size(); ++k) {
      for (std::size_t j = k + 1; j < r.size(); ++j) delta_min = std::min(delta_min, (r[k] - r[j]).norm());
    }
    for (const auto& law : gradient_laws()) {
      ThrustForce force(config(law, ThrustCoupling::pairwise), r.size());
      const double error = gradient_error(force, r, accelerations(force, r), 2e-3 * delta_min);
      worst = std::max(worst, error);
      EXPECT_LE(error, kGradientTolerance) << "scale " << scale << " first power " << law.front().power;
    }
  }
  std::printf("gradient vs 8th-order finite differences: worst relative error %.3g\n", worst);
}

TEST(ThrustGradient, CheckRejectsSlightlyWrongGradient) {
  const std::vector<Vec3> r = {Vec3(0.1, 0.2, -0.1), Vec3(0.7, -0.5, 0.4), Vec3(-0.6, 0.9, 0.6)};
  ThrustForce force(config({{-1.5, 1e-6}}, ThrustCoupling::pairwise), 3);
  std::vector<Vec3> a = accelerations(force, r);
  for (Vec3& ak : a) ak *= 1.0 + 1e-9;
  EXPECT_GT(gradient_error(force, r, a, 2e-3 * 0.9), kGradientTolerance);
}

// |sum_k a_k| against the rounding of the per-satellite sums: each a_k is a sum of N - 1 pair
// terms, so the total is zero to ~N eps times the sum of magnitudes.
bool momentum_balanced(const std::vector<Vec3>& a) {
  Vec3 total = Vec3::Zero();
  double magnitudes = 0.0;
  for (const Vec3& ak : a) {
    total += ak;
    magnitudes += ak.norm();
  }
  return total.norm() <= static_cast<double>(a.size()) * kEps * magnitudes;
}

TEST(ThrustPairwise, AccelerationsSumToZeroWithEqualMasses) {
  SplitMix64 generator(99);
  const std::vector<PowerTerm> law = {{1.0, 1e-6}, {-1.0, 1e-9}, {2.5, 1e-3}};
  for (std::size_t n : {2u, 3u, 5u, 8u}) {
    for (int trial = 0; trial < 50; ++trial) {
      const std::vector<Vec3> r = random_formation(generator, n, 1e-3);
      ThrustForce force(config(law, ThrustCoupling::pairwise), n);
      ASSERT_TRUE(momentum_balanced(accelerations(force, r))) << n;
    }
  }
  // Same check on the one-thruster case (no third law there) must fail.
  const std::vector<Vec3> r = random_formation(generator, 3, 1e-3);
  ThrustForce one(config(law, ThrustCoupling::pairwise, {true, false, false}), 3);
  EXPECT_FALSE(momentum_balanced(accelerations(one, r)));
}

TEST(ThrustThrusters, OnlyListedSatellitesAreAccelerated) {
  SplitMix64 generator(5);
  const std::vector<Vec3> r = random_formation(generator, 3, 1e-4);
  for (ThrustCoupling coupling : {ThrustCoupling::pairwise, ThrustCoupling::mean_direction}) {
    ThrustForce all(constant_law(1e-6, coupling), 3);
    ThrustForce one(config({{1.0, 1e-6}}, coupling, {false, true, false}), 3);
    // add_acceleration adds: start from non-zero values and expect the others untouched.
    std::vector<Vec3> a(3, Vec3(0.25, -0.5, 1.0));
    one.add_acceleration(0.0, r, a);
    EXPECT_EQ(a[0], Vec3(0.25, -0.5, 1.0));
    EXPECT_EQ(a[2], Vec3(0.25, -0.5, 1.0));
    // The thruster of satellite 1 still sees the others, exactly as with every thruster on.
    EXPECT_EQ(accelerations(one, r)[1], accelerations(all, r)[1]);
    EXPECT_NE(accelerations(one, r)[1], Vec3::Zero());
  }
}

// The angle between an acceleration and the normalized mean of the unit vectors from the others
// to k (computed in long double), times |mean|: each double unit vector is off by ~1.5 eps, so the
// sum of N - 1 of them by ~1.5 (N - 1) eps and its direction by that over |sum|; the scaled angle
// is then a few eps whatever the cancellation. The final normalization adds ~1 eps.
double mean_direction_error(const std::vector<Vec3>& r, std::size_t k, const Vec3& a) {
  LVec sum = LVec::Zero();
  for (std::size_t j = 0; j < r.size(); ++j) {
    if (j == k) continue;
    const LVec away = (r[k].cast<long double>() - r[j].cast<long double>());
    sum += away / std::sqrt(away.squaredNorm());
  }
  const long double sum_norm = std::sqrt(sum.squaredNorm());
  const LVec want = sum / sum_norm;
  const LVec got = a.cast<long double>() / std::sqrt(a.cast<long double>().squaredNorm());
  const long double mean_norm = sum_norm / static_cast<long double>(r.size() - 1);
  return static_cast<double>(std::sqrt((got - want).squaredNorm()) * mean_norm);
}
constexpr double kDirectionTolerance = 4.0 * kEps;  // measured 0.69 eps

TEST(ThrustMeanDirection, PointsAlongNormalizedMeanOfUnitVectors) {
  SplitMix64 generator(23);
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    const std::vector<Vec3> r = random_formation(generator, 3, 1e-4);
    ThrustForce force(constant_law(1e-6, ThrustCoupling::mean_direction), 3);
    const std::vector<Vec3> a = accelerations(force, r);
    for (std::size_t k = 0; k < 3; ++k) worst = std::max(worst, mean_direction_error(r, k, a[k]));
  }
  std::printf("mean_direction N = 3: worst angle to the long-double mean direction times |mean| %.3g (%.2f eps)\n",
              worst, worst / kEps);
  EXPECT_LE(worst, kDirectionTolerance);
  // The check is live: a direction tilted by 1e-12 rad fails it.
  const std::vector<Vec3> r = random_formation(generator, 3, 1e-4);
  ThrustForce force(constant_law(1e-6, ThrustCoupling::mean_direction), 3);
  Vec3 a = accelerations(force, r)[0];
  a += 1e-12 * a.norm() * a.unitOrthogonal();
  EXPECT_GT(mean_direction_error(r, 0, a), kDirectionTolerance);
}

TEST(ThrustMeanDirection, CancelledMeanGivesNoThrust) {
  // Satellite 1 exactly between the others: the unit vectors cancel and it gets no thrust; the
  // outer two are pushed outwards with magnitude epsilon.
  for (const Vec3& centre : {Vec3(0.0, 0.0, 0.0), Vec3(1.1, 0.2, -0.3)}) {
    const std::vector<Vec3> r = {centre - Vec3(1e-4, 0.0, 0.0), centre, centre + Vec3(1e-4, 0.0, 0.0)};
    ThrustForce force(constant_law(1e-6, ThrustCoupling::mean_direction), 3);
    const std::vector<Vec3> a = accelerations(force, r);
    EXPECT_EQ(a[1], Vec3::Zero());
    EXPECT_LE(magnitude_error_eps(a[0], 1e-6), kMeanMagnitudeEps);
    EXPECT_LT(a[0].x(), 0.0);
    EXPECT_GT(a[2].x(), 0.0);
  }
}

TEST(ThrustCoincident, NoNaN) {
  const std::vector<Vec3> r = {Vec3(1.0, 0.0, 0.0), Vec3(1.0, 0.0, 0.0), Vec3(1.0, 1e-4, 0.0)};
  for (const auto& law :
       std::vector<std::vector<PowerTerm>>{{{1.0, 1e-6}}, {{-1.0, 1e-6}}, {{2.0, 1e-6}, {-4.0, 1e-9}}}) {
    ThrustForce force(config(law, ThrustCoupling::pairwise), 3);
    for (const Vec3& a : accelerations(force, r)) EXPECT_TRUE(a.allFinite());
    EXPECT_TRUE(std::isfinite(force.potential(r)));
  }
  ThrustForce mean(constant_law(1e-6, ThrustCoupling::mean_direction), 3);
  const std::vector<Vec3> a = accelerations(mean, r);
  for (const Vec3& ak : a) EXPECT_TRUE(ak.allFinite());
  // The coincident pair ignores each other and is pushed by satellite 2 only.
  EXPECT_LE(magnitude_error_eps(a[0], 1e-6), kMeanMagnitudeEps);
  ThrustForce two(constant_law(1e-6, ThrustCoupling::mean_direction), 2);
  EXPECT_EQ(accelerations(two, {r[0], r[1]})[0], Vec3::Zero());
}

TEST(ThrustCouplings, AgreeForTwoSatellites) {
  SplitMix64 generator(8);
  double worst = 0.0;
  for (double noise : {0.0, 0.1}) {
    for (int trial = 0; trial < 500; ++trial) {
      const std::vector<Vec3> r = random_formation(generator, 2, 1e-4);
      ThrustForce pairwise(config({{1.0, 1e-6}}, ThrustCoupling::pairwise, {}, noise, 3), 2);
      ThrustForce mean(config({{1.0, 1e-6}}, ThrustCoupling::mean_direction, {}, noise, 3), 2);
      const std::vector<Vec3> ap = accelerations(pairwise, r), am = accelerations(mean, r);
      for (std::size_t k = 0; k < 2; ++k) worst = std::max(worst, (ap[k] - am[k]).norm() / 1e-6);
    }
  }
  std::printf("N = 2 pairwise vs mean_direction: worst |difference| / epsilon %.3g\n", worst);
  EXPECT_LE(worst, 4.0 * kEps);  // two different roundings of the same unit vector
}

TEST(ThrustNoise, SplitMix64ReferenceValues) {
  // Rosetta Code, "Pseudo-random numbers/Splitmix64" (seed 1234567), and the first output of
  // Vigna's splitmix64.c for seed 0.
  SplitMix64 generator(1234567);
  for (std::uint64_t want : {6457827717110365317ull, 3203168211198807973ull, 9817491932198370423ull,
                             4593380528125082431ull, 16408922859458223821ull}) {
    EXPECT_EQ(generator.next(), want);
  }
  EXPECT_EQ(SplitMix64(0).next(), 0xE220A8397B1DCDAFull);
}

// The noisy direction must be unit(d .* f) with |f_i - 1| <= noise, d the direction without noise:
// then each cosine moved by at most the fraction noise before renormalization.
bool noise_consistent(const Vec3& noisy, const Vec3& clean, const Vec3& factors, double noise) {
  const bool bounded = ((factors.array() - 1.0).abs() <= noise).all();
  const Vec3 want = clean.cwiseProduct(factors).normalized() * clean.norm();
  return bounded && (noisy - want).norm() <= 8.0 * kEps * clean.norm();
}

TEST(ThrustNoise, DeterministicBoundedAndKeepsMagnitude) {
  SplitMix64 generator(31);
  const double noise = 0.1;
  for (ThrustCoupling coupling : {ThrustCoupling::mean_direction, ThrustCoupling::pairwise}) {
    for (int trial = 0; trial < 200; ++trial) {
      const std::vector<Vec3> r = random_formation(generator, 4, 1e-4);
      ThrustForce clean(config({{1.0, 1e-6}}, coupling, {}, 0.0, 7), 4);
      ThrustForce noisy(config({{1.0, 1e-6}}, coupling, {}, noise, 7), 4);
      ThrustForce again(config({{1.0, 1e-6}}, coupling, {}, noise, 7), 4);
      ThrustForce other(config({{1.0, 1e-6}}, coupling, {}, noise, 8), 4);
      const std::vector<Vec3> ac = accelerations(clean, r), an = accelerations(noisy, r);
      EXPECT_EQ(an, accelerations(again, r));  // bitwise, for the same seed
      EXPECT_NE(an, accelerations(other, r));
      for (std::size_t k = 0; k < 4; ++k) {
        ASSERT_TRUE(noise_consistent(an[k], ac[k], noisy.direction_factors(k), noise)) << k;
        // Magnitude kept (mean_direction: epsilon; pairwise: the clean magnitude).
        ASSERT_NEAR(an[k].norm(), ac[k].norm(), 4.0 * kEps * ac[k].norm());
        ASSERT_GT((an[k] - ac[k]).norm(), 0.0);
      }
    }
  }
  // The factors fill the allowed band: over many satellites some come close to 1 +- noise.
  ThrustForce many(config({{1.0, 1e-6}}, ThrustCoupling::mean_direction, {}, noise, 7), 200);
  double widest = 0.0;
  for (std::size_t k = 0; k < 200; ++k)
    widest = std::max(widest, (many.direction_factors(k).array() - 1.0).abs().maxCoeff());
  EXPECT_GT(widest, 0.95 * noise);
  EXPECT_LE(widest, noise);
  // A satellite's factors do not depend on how many satellites follow it.
  ThrustForce few(config({{1.0, 1e-6}}, ThrustCoupling::mean_direction, {}, noise, 7), 3);
  EXPECT_EQ(few.direction_factors(2), many.direction_factors(2));
  // Without noise the factors are exactly 1 and the bits are those of the clean model.
  ThrustForce zero(config({{1.0, 1e-6}}, ThrustCoupling::mean_direction, {}, 0.0, 7), 3);
  EXPECT_EQ(zero.direction_factors(1), Vec3(1.0, 1.0, 1.0));
}

TEST(ThrustNoise, CheckRejectsLargerPerturbation) {
  const Vec3 clean(0.6e-6, 0.0, 0.8e-6);
  const Vec3 factors(1.05, 0.97, 0.92);
  const Vec3 noisy = clean.cwiseProduct(factors).normalized() * clean.norm();
  EXPECT_TRUE(noise_consistent(noisy, clean, factors, 0.1));
  EXPECT_FALSE(noise_consistent(noisy, clean, factors, 0.05));                // a factor beyond the fraction
  EXPECT_FALSE(noise_consistent(noisy, clean, Vec3(1.05, 0.97, 0.93), 0.1));  // not the direction of d .* f
}

TEST(ThrustSetters, TakeEffect) {
  SplitMix64 generator(4);
  const std::vector<Vec3> r = random_formation(generator, 3, 1e-4);
  ThrustForce force(constant_law(1e-6, ThrustCoupling::mean_direction), 3);
  const Vec3 before = accelerations(force, r)[0];

  force.set_terms({{1.0, 2e-6}});
  EXPECT_LE(magnitude_error_eps(accelerations(force, r)[0], 2e-6), kMeanMagnitudeEps);

  force.set_thruster(0, false);
  EXPECT_EQ(accelerations(force, r)[0], Vec3::Zero());
  EXPECT_FALSE(force.has_thruster(0));
  force.set_thruster(0, true);

  force.set_coupling(ThrustCoupling::pairwise);
  ThrustForce pairwise(constant_law(2e-6, ThrustCoupling::pairwise), 3);
  EXPECT_EQ(accelerations(force, r), accelerations(pairwise, r));

  force.set_terms({{-1.0, 1e-9}, {1.0, 1e-6}});  // fine with pairwise
  EXPECT_EQ(force.terms().size(), 2u);
  // Invalid changes throw and leave the model as it was.
  const std::vector<Vec3> kept = accelerations(force, r);
  EXPECT_THROW(force.set_coupling(ThrustCoupling::mean_direction), std::invalid_argument);
  EXPECT_THROW(force.set_terms({{0.0, 1e-6}}), std::invalid_argument);
  EXPECT_THROW(force.set_thruster(3, true), std::out_of_range);
  EXPECT_EQ(force.coupling(), ThrustCoupling::pairwise);
  EXPECT_EQ(accelerations(force, r), kept);

  force.set_terms({{1.0, 1e-6}});
  force.set_coupling(ThrustCoupling::mean_direction);
  EXPECT_EQ(accelerations(force, r)[0], before);
  force.set_terms({});
  EXPECT_EQ(accelerations(force, r)[0], Vec3::Zero());
}

TEST(ThrustValidation, InvalidConfigsThrow) {
  const auto message = [](const ThrustConfig& c, std::size_t n) {
    try {
      ThrustForce force(c, n);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(config({{2.0, 1e-6}}, ThrustCoupling::mean_direction), 3).find("constant law"), std::string::npos);
  EXPECT_NE(message(config({{1.0, 1e-6}, {1.0, 1e-6}}, ThrustCoupling::mean_direction), 3).find("constant law"),
            std::string::npos);
  EXPECT_NE(message(config({{0.0, 1e-6}}, ThrustCoupling::pairwise), 3).find("power"), std::string::npos);
  EXPECT_NE(message(config({{NAN, 1e-6}}, ThrustCoupling::pairwise), 3).find("power"), std::string::npos);
  EXPECT_NE(message(config({{1.0, INFINITY}}, ThrustCoupling::pairwise), 3).find("coefficient"), std::string::npos);
  EXPECT_NE(message(config({{1.0, 1e-6}}, ThrustCoupling::pairwise, {true, false}), 3).find("has_thruster"),
            std::string::npos);
  EXPECT_NE(message(config({{1.0, 1e-6}}, ThrustCoupling::pairwise, {}, 1.0), 3).find("direction_noise"),
            std::string::npos);
  EXPECT_NE(message(config({{1.0, 1e-6}}, ThrustCoupling::pairwise, {}, -0.1), 3).find("direction_noise"),
            std::string::npos);
  EXPECT_NE(message(config({{1.0, 1e-6}}, ThrustCoupling::pairwise), 0).find("at least one"), std::string::npos);
  // Valid: no terms with mean_direction (no thrust), one satellite.
  EXPECT_EQ(message(config({}, ThrustCoupling::mean_direction), 3), "");
  EXPECT_EQ(message(config({{1.0, 1e-6}}, ThrustCoupling::mean_direction), 1), "");

  ThrustForce force(constant_law(1e-6, ThrustCoupling::pairwise), 3);
  std::vector<Vec3> r(2, Vec3::Zero()), a(2, Vec3::Zero());
  EXPECT_THROW(force.add_acceleration(0.0, r, a), std::invalid_argument);
}

TEST(ThrustEvaluation, DoesNotAllocate) {
  SplitMix64 generator(12);
  const std::vector<Vec3> r = random_formation(generator, 6, 1e-4);
  std::vector<Vec3> a(6, Vec3::Zero());
  const ThrustForce pairwise(config({{1.0, 1e-6}, {-1.5, 1e-9}, {0.3, 1e-7}}, ThrustCoupling::pairwise, {}, 0.1), 6);
  const ThrustForce mean(
      config({{1.0, 1e-6}}, ThrustCoupling::mean_direction, {true, false, true, true, true, true}, 0.1), 6);
  const long before = ff::test::allocations();
  pairwise.add_acceleration(0.0, r, a);
  mean.add_acceleration(0.0, r, a);
  const double total = pairwise.potential(r);
  EXPECT_EQ(ff::test::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(total));
  // The counter is live: a vector allocates once.
  const long start = ff::test::allocations();
  std::vector<double> scratch(16);
  EXPECT_EQ(ff::test::allocations() - start, 1);
}

TEST(ThrustUnits, EpsilonConversion) {
  // The acceleration unit GM_E / R_E^2 is 9.798 m/s^2 (units.hpp), so the paper's 1e-6 is 9.798e-6 m/s^2.
  EXPECT_NEAR(epsilon_to_mps2(1e-6), 9.7983e-6, 1e-10);  // units.hpp quotes the unit to 5 digits
  EXPECT_NEAR(epsilon_from_mps2(epsilon_to_mps2(1e-6)), 1e-6, 2.0 * kEps * 1e-6);  // two roundings
  EXPECT_EQ(epsilon_from_mps2(units::accel_unit_mps2), 1.0);
}

TEST(ThrustDescription, NamesLawAndCoupling) {
  ThrustForce force(config({{1.0, 1e-6}}, ThrustCoupling::mean_direction, {true, false}, 0.1), 2);
  const std::string text = force.description();
  EXPECT_NE(text.find("1e-06 Delta^1"), std::string::npos) << text;
  EXPECT_NE(text.find("mean_direction"), std::string::npos) << text;
  EXPECT_NE(text.find("1 of 2"), std::string::npos) << text;
  EXPECT_EQ(force.name(), "thrust");
}

}  // namespace
}  // namespace ff

namespace ff {
namespace {

// The force list names thrust only when some satellite thrusts: with thrusters = [] (or no law)
// there is no thrust force at all, and the list says so.
TEST(ThrustForceList, NoThrustForceWithoutAThruster) {
  GravityConfig gravity;
  gravity.kind = GravityKind::point;
  ThrustConfig thrust;
  thrust.terms = {{1.0, 1e-6}};
  thrust.has_thruster = {false, false};
  EXPECT_EQ(build_forces(gravity, thrust, 2)->description(), "point_mass");
  thrust.has_thruster = {false, true};
  EXPECT_NE(build_forces(gravity, thrust, 2)->description().find("thrust"), std::string::npos);
  thrust.has_thruster.clear();  // every satellite
  EXPECT_EQ(build_forces(gravity, thrust, 2)->description(), "point_mass + thrust");
  thrust.terms.clear();  // no law
  EXPECT_EQ(build_forces(gravity, thrust, 2)->description(), "point_mass");
}

}  // namespace
}  // namespace ff

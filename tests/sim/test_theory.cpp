// Tests of sim/theory: the averaged-theory coefficients against references that share no code
// with the library's trapezoid quadrature: closed forms (complete elliptic integrals, exact
// rational values, Jensen's formula), composite Gauss-Legendre quadrature written here, finite
// differences in theta, and the paper's printed values.
#include "sim/theory/theory.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "sim/units.hpp"

namespace {

using namespace ff::theory;
using ff::PowerTerm;
constexpr double kPi = std::numbers::pi;

bool within_rel(double value, double reference, double rel_tol) {
  return std::abs(value - reference) <= rel_tol * std::abs(reference);
}
bool within_abs(double value, double reference, double abs_tol) { return std::abs(value - reference) <= abs_tol; }

// The table of powers printed by `formflight theory`: -4, -3.5, ..., 4 without 0.
std::vector<double> table_powers() {
  std::vector<double> powers;
  for (int k = 0; k <= 16; ++k)
    if (k != 8) powers.push_back(-4.0 + 0.5 * k);
  return powers;
}

// Gauss-Legendre nodes and weights on [-1, 1] by Newton's method on P_m (three-term recurrence).
struct GaussLegendreRule {
  std::vector<double> x, weight;
  explicit GaussLegendreRule(int m) {
    for (int i = 0; i < m; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (m + 0.5));
      double dp = 0.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= m; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        dp = m * (z * p1 - p0) / (z * z - 1.0);
        const double step = p1 / dp;
        z -= step;
        if (std::abs(step) < 1e-16) break;
      }
      x.push_back(z);
      weight.push_back(2.0 / ((1.0 - z * z) * dp * dp));
    }
  }
};

// (1/2pi) Int_0^2pi g dw with 16 panels of 20-point Gauss-Legendre. For the integrands here the
// nearest complex singularity is 0.549 from the real axis (|t| < sqrt 3), 2.8 panel half-widths,
// so the error per panel is ~ 5.8^-40: far below rounding.
double gauss_legendre_mean(const std::function<double(double)>& g) {
  static const GaussLegendreRule rule(20);
  constexpr int kPanels = 16;
  const double half_width = kPi / kPanels;
  double sum = 0.0;
  for (int panel = 0; panel < kPanels; ++panel) {
    const double center = (2 * panel + 1) * half_width;
    for (std::size_t i = 0; i < rule.x.size(); ++i) sum += rule.weight[i] * g(center + half_width * rule.x[i]);
  }
  return sum * half_width / (2.0 * kPi);
}

// The integrands written out again, independently of sim/theory/theory.cpp.
double scaled_distance_power(double n, double t, double w) {
  const double x = t + 2.0 * std::sin(w), y = std::cos(w);
  return std::pow(std::hypot(x, y), n);
}
// d^2/dt^2 f^n at t = 0: n f^(n-4) (1 + (4n - 5) sin^2 w) with f^2 = 1 + 3 sin^2 w.
double d2_integrand_at_zero(double n, double w) {
  const double s2 = std::sin(w) * std::sin(w);
  return n * std::pow(1.0 + 3.0 * s2, 0.5 * n - 2.0) * (1.0 + (4.0 * n - 5.0) * s2);
}

// Complete elliptic integrals at modulus k = sqrt(3)/2: <sqrt(1 + 3 sin^2 w)> = (4/pi) E(k),
// and <cos^2 w / (1 + 3 sin^2 w)^(3/2)> = (4 / (3 pi)) (E(k) - K(k)/4) (from
// Int_0^pi/2 sin^2 / (1 - k^2 sin^2)^(3/2) = (E - k'^2 K) / (k^2 k'^2)).
double elliptic_e() { return std::comp_ellint_2(std::sqrt(3.0) / 2.0); }
double elliptic_k() { return std::comp_ellint_1(std::sqrt(3.0) / 2.0); }
double f1_closed_form() { return 4.0 / kPi * elliptic_e(); }
double f1_d2_closed_form() { return 4.0 / (3.0 * kPi) * (elliptic_e() - elliptic_k() / 4.0); }

// Measured agreement 3e-15 (F_1) and 6e-15 (F_1''): libstdc++'s comp_ellint_1/2 (Carlson's R_F,
// R_D) are a few ulp off 30-digit mpmath values here, the trapezoid values are within 1 ulp of
// them. 1e-12 leaves a wide margin and still catches an error in any digit the command prints.
constexpr double kClosedFormTol = 1e-12;

TEST(TheoryCoefficients, MeanDeltaMatchesEllipticClosedForm) {
  EXPECT_TRUE(within_rel(mean_delta_coeff(), f1_closed_form(), kClosedFormTol))
      << mean_delta_coeff() << " vs " << f1_closed_form();
}

TEST(TheoryCoefficients, SecondDerivativeMatchesEllipticClosedForm) {
  EXPECT_TRUE(within_rel(theta2_coeff(), 0.5 * f1_d2_closed_form(), kClosedFormTol));
  EXPECT_TRUE(within_rel(theta_ddot_coeff(), 6.0 * f1_d2_closed_form(), kClosedFormTol));
  EXPECT_TRUE(within_rel(d2_by_power(1.0), f1_d2_closed_form(), kClosedFormTol));
}

TEST(TheoryCoefficients, ClosedFormCheckRejectsPerturbedValue) {
  // Designed to fail: a coefficient off by 1e-10 relative is rejected by the same check.
  EXPECT_FALSE(within_rel(mean_delta_coeff() * (1.0 + 1e-10), f1_closed_form(), kClosedFormTol));
  EXPECT_FALSE(within_rel(theta2_coeff() * (1.0 - 1e-10), 0.5 * f1_d2_closed_form(), kClosedFormTol));
}

// The paper prints 1.542, 0.1426 and 1.711; each must lie within half a unit of its last digit.
bool matches_paper_rounding(double value, double printed, double last_digit) {
  return within_abs(value, printed, 0.5 * last_digit);
}

TEST(TheoryCoefficients, PaperRoundedValues) {
  EXPECT_TRUE(matches_paper_rounding(mean_delta_coeff(), 1.542, 1e-3));
  EXPECT_TRUE(matches_paper_rounding(theta2_coeff(), 0.1426, 1e-4));
  EXPECT_TRUE(matches_paper_rounding(theta_ddot_coeff(), 1.711, 1e-3));
}

TEST(TheoryCoefficients, PaperRoundingCheckRejectsPerturbedValue) {
  // Designed to fail: the one-thruster coefficient 3 F'' = 0.855 is not the paper's 1.711,
  // and a value one printed unit off is rejected.
  EXPECT_FALSE(matches_paper_rounding(0.5 * theta_ddot_coeff(), 1.711, 1e-3));
  EXPECT_FALSE(matches_paper_rounding(theta2_coeff() + 1e-4, 0.1426, 1e-4));
}

// The trapezoid values agree with composite Gauss-Legendre to rounding (measured worst 3e-15
// relative; the plain Gauss-Legendre sum is the worse one, e.g. 2 - 6e-15 for the exact 2 at
// n = 2, where the trapezoid gives 2); 1e-12 is far above either's rounding.
constexpr double kQuadratureTol = 1e-12;

TEST(TheoryByPower, D2MatchesGaussLegendre) {
  for (double n : table_powers()) {
    const double reference = gauss_legendre_mean([n](double w) { return d2_integrand_at_zero(n, w); });
    EXPECT_TRUE(within_rel(d2_by_power(n), reference, kQuadratureTol)) << "n = " << n;
  }
}

TEST(TheoryByPower, MeanPowerMatchesGaussLegendreAwayFromZero) {
  for (double n : {-3.0, -1.0, 0.5, 1.0, 3.0})
    for (double t : {-1.2, 0.0, 0.3, 1.5}) {
      const double reference = gauss_legendre_mean([n, t](double w) { return scaled_distance_power(n, t, w); });
      EXPECT_TRUE(within_rel(scaled_mean_distance_power(n, t), reference, kQuadratureTol)) << n << " " << t;
    }
}

TEST(TheoryByPower, GaussLegendreCheckRejectsPerturbedPower) {
  // Designed to fail: the value for n = 1 is not the value for n = 1 + 1e-6.
  const double reference = gauss_legendre_mean([](double w) { return d2_integrand_at_zero(1.0 + 1e-6, w); });
  EXPECT_FALSE(within_rel(d2_by_power(1.0), reference, kQuadratureTol));
}

// Second t-derivative by the 5-point central difference of the Gauss-Legendre mean of f^n.
// Truncation h^4 F^(6)/90: measured worst 3e-9 relative at h = 0.005 (n = -4, t = 0.7; 4.8e-8
// at h = 0.01, the factor 16 confirms the h^4 order); rounding 30 eps F / (12 h^2) ~ 1e-11.
double finite_difference_d2(double n, double t) {
  const double h = 0.005;
  auto mean = [n](double tt) {
    return gauss_legendre_mean([n, tt](double w) { return scaled_distance_power(n, tt, w); });
  };
  return (-mean(t + 2 * h) + 16 * mean(t + h) - 30 * mean(t) + 16 * mean(t - h) - mean(t - 2 * h)) / (12 * h * h);
}
constexpr double kFiniteDifferenceTol = 1e-7;  // 30x the measured truncation error

TEST(TheoryByPower, AnalyticDerivativeMatchesFiniteDifference) {
  for (double n : {-4.0, -1.5, -0.5, 0.5, 1.0, 2.5, 4.0})
    for (double t : {0.0, 0.7}) {
      const double fd = finite_difference_d2(n, t);
      EXPECT_TRUE(within_rel(scaled_mean_distance_power_d2(n, t), fd, kFiniteDifferenceTol)) << n << " " << t;
    }
}

TEST(TheoryByPower, FiniteDifferenceCheckRejectsMissingTerm) {
  // Designed to fail: dropping the (n-2) u^2 term of the derivative (i.e. n <f^(n-2)>) is caught.
  const double n = 1.0;
  const double wrong = n * scaled_mean_distance_power(n - 2.0, 0.0);
  EXPECT_FALSE(within_rel(wrong, finite_difference_d2(n, 0.0), kFiniteDifferenceTol));
}

// Exact values: F_2(t) = 5/2 + t^2 (Delta^2 is a trigonometric polynomial), F_4''(0) = 4 <1 + 11 s^2> = 26,
// and with G(l, b) = <1/(l + b sin^2 w)> = (l (l + b))^(-1/2): <(1 + 3 s^2)^-1> = 1/2 and
// F_-2''(0) = -2 (<f^-6> - 13 <s^2 f^-6>) = -2 (59 - 91)/256 = 1/4. The integrands are evaluated with
// ~1 ulp each, so 1e-14 relative allows for the pow and the sum.
constexpr double kExactTol = 1e-14;

TEST(TheoryByPower, ExactValuesForEvenPowers) {
  for (double t : {0.0, 0.5, -1.25, 3.0}) {
    EXPECT_TRUE(within_rel(scaled_mean_distance_power(2.0, t), 2.5 + t * t, kExactTol)) << t;
    EXPECT_TRUE(within_rel(scaled_mean_distance_power_d2(2.0, t), 2.0, kExactTol)) << t;
  }
  EXPECT_TRUE(within_rel(d2_by_power(4.0), 26.0, kExactTol));
  EXPECT_TRUE(within_rel(scaled_mean_distance_power(-2.0, 0.0), 0.5, kExactTol));
  EXPECT_TRUE(within_rel(d2_by_power(-2.0), 0.25, kExactTol));
}

TEST(TheoryByPower, ExactCheckRejectsPerturbedValue) {
  // Designed to fail: 26 (1 + 1e-13) is outside the exact-value tolerance.
  EXPECT_FALSE(within_rel(d2_by_power(4.0), 26.0 * (1.0 + 1e-13), kExactTol));
}

// Jensen's formula: with z = e^{iw}, Delta/(a etilde) = |p(z)| for p(z) = -(i/2) z^2 + t z + 3i/2, whose
// roots have modulus sqrt 3 (|t| <= sqrt 3) or t -/+ sqrt(t^2 - 3) > 1 (sqrt 3 < |t| < 2), so
// <ln f> = ln|p(0)| = ln(3/2) for all |t| < 2. Hence F_n(t) = 1 + n ln(3/2) + O(n^2): a logarithmic
// potential exerts no secular force on theta, and F_n''(0) vanishes like n^2 as n -> 0.
TEST(TheoryByPower, LogarithmicLimitIsThetaIndependent) {
  const double n = 1e-6;
  for (double t : {0.0, 0.5, 1.9}) {
    // (F_n - 1)/n = ln 1.5 + O(n ln^2 f) ~ 1e-7; rounding 1e-16/n = 1e-10.
    EXPECT_TRUE(within_abs((scaled_mean_distance_power(n, t) - 1.0) / n, std::log(1.5), 1e-6)) << t;
  }
  for (double small : {-1e-3, 1e-3}) {
    EXPECT_GT(d2_by_power(small), 0.0);
    EXPECT_LT(d2_by_power(small), 1e-6);  // ~0.17 n^2 = 1.7e-7
  }
}

// Paper, Fig. 7: the second derivative is positive for every power n != 0.
bool all_positive(const std::vector<double>& values) {
  for (double v : values)
    if (!(v > 0.0)) return false;
  return !values.empty();
}

TEST(TheoryByPower, PositiveForAllTablePowers) {
  std::vector<double> values;
  for (double n : table_powers()) values.push_back(d2_by_power(n));
  EXPECT_TRUE(all_positive(values));
}

TEST(TheoryByPower, PositivityCheckRejectsPerturbedTable) {
  // Designed to fail: the same table with the n = -0.5 entry's sign flipped.
  std::vector<double> values;
  for (double n : table_powers()) values.push_back(n == -0.5 ? -d2_by_power(n) : d2_by_power(n));
  EXPECT_FALSE(all_positive(values));
}

// PHYSICS.md: a = 7000 km, etilde = 0.02, eps = 1e-6 gives about 712 tu (6.6 days), two thrusters.
bool about_712_tu(double period_tu) { return within_abs(period_tu, 712.0, 1.0); }

TEST(TheoryPeriod, PhysicsNotesExample) {
  const PowerTerm constant_thrust{1.0, 1e-6};
  const double period_tu = theta_period_tu_km(7000.0, 0.02, {&constant_thrust, 1}, kBothThrustersFactor);
  EXPECT_TRUE(about_712_tu(period_tu)) << period_tu;  // 711.649
  EXPECT_TRUE(within_abs(ff::units::tu_to_days(period_tu), 6.6, 0.05));
  // Same as the paper's 2 pi sqrt(a etilde / (c eps)) with the computed c; a few ulp of rounding.
  const double a = 7000.0 / ff::units::earth_radius_km;
  const double closed = 2.0 * kPi * std::sqrt(a * 0.02 / (theta_ddot_coeff() * 1e-6));
  EXPECT_TRUE(within_rel(period_tu, closed, 1e-14));
}

TEST(TheoryPeriod, PeriodCheckRejectsPerturbedEccentricity) {
  // Designed to fail: etilde = 0.021 gives 729 tu (period ~ sqrt(etilde)).
  const PowerTerm constant_thrust{1.0, 1e-6};
  EXPECT_FALSE(about_712_tu(theta_period_tu_km(7000.0, 0.021, {&constant_thrust, 1}, kBothThrustersFactor)));
}

TEST(TheoryPeriod, OneThrusterIsSqrtTwoLonger) {
  for (double n : {-2.0, 1.0, 3.0}) {
    const PowerTerm term{n, 1e-6};
    const double both = theta_period_tu(1.1, 0.01, {&term, 1}, kBothThrustersFactor);
    const double one = theta_period_tu(1.1, 0.01, {&term, 1}, kOneThrusterFactor);
    EXPECT_TRUE(within_rel(one / both, std::sqrt(2.0), 1e-15)) << n;  // sqrt and divide: ~2 ulp
  }
}

TEST(TheoryPeriod, SumOfTermsAndScaling) {
  // omega^2 is linear in the terms and scales as (a etilde)^(n-2) for each.
  const PowerTerm a_term{1.0, 2e-6}, b_term{-2.0, 3e-9};
  const PowerTerm both_terms[] = {a_term, b_term};
  const double sum = theta_omega_squared(1.2, 0.03, both_terms, kBothThrustersFactor);
  const double parts = theta_omega_squared(1.2, 0.03, {&a_term, 1}, kBothThrustersFactor) +
                       theta_omega_squared(1.2, 0.03, {&b_term, 1}, kBothThrustersFactor);
  EXPECT_TRUE(within_rel(sum, parts, 1e-15));
  const double scaled = theta_omega_squared(2.4, 0.03, {&b_term, 1}, kBothThrustersFactor);
  EXPECT_TRUE(within_rel(scaled, theta_omega_squared(1.2, 0.03, {&b_term, 1}, kBothThrustersFactor) / 16.0, 1e-14));
  EXPECT_TRUE(within_rel(mean_distance_power(3.0, 1.2, 0.03, 0.015),
                         std::pow(1.2 * 0.03, 3.0) * scaled_mean_distance_power(3.0, 0.5), 1e-15));
}

TEST(TheoryInputs, InvalidArgumentsAreRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const PowerTerm good{1.0, 1e-6};
  const PowerTerm zero_power{0.0, 1e-6};
  EXPECT_THROW(d2_by_power(0.0), std::invalid_argument);
  EXPECT_THROW(d2_by_power(nan), std::invalid_argument);
  EXPECT_THROW(scaled_mean_distance_power(0.0, 0.1), std::invalid_argument);
  EXPECT_THROW(scaled_mean_distance_power(1.0, inf), std::invalid_argument);
  EXPECT_THROW(mean_distance_power(1.0, 1.1, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(mean_distance_power(1.0, -1.1, 0.01, 0.0), std::invalid_argument);
  EXPECT_THROW(mean_distance_power(1.0, 1.1, 0.01, nan), std::invalid_argument);
  EXPECT_THROW(theta_period_tu(1.1, -0.01, {&good, 1}, kBothThrustersFactor), std::invalid_argument);
  EXPECT_THROW(theta_period_tu(0.0, 0.01, {&good, 1}, kBothThrustersFactor), std::invalid_argument);
  EXPECT_THROW(theta_period_tu(nan, 0.01, {&good, 1}, kBothThrustersFactor), std::invalid_argument);
  EXPECT_THROW(theta_period_tu_km(nan, 0.01, {&good, 1}, kBothThrustersFactor), std::invalid_argument);
  EXPECT_THROW(theta_period_tu(1.1, 0.01, {}, kBothThrustersFactor), std::invalid_argument);
  EXPECT_THROW(theta_period_tu(1.1, 0.01, {&good, 1}, 0.0), std::invalid_argument);
  EXPECT_THROW(theta_period_tu(1.1, 0.01, {&zero_power, 1}, kBothThrustersFactor), std::invalid_argument);
  EXPECT_NO_THROW(theta_period_tu(1.1, 0.01, {&good, 1}, kOneThrusterFactor));
}

TEST(TheoryInputs, NoRestoringForceOrCollisionIsADomainError) {
  const PowerTerm repulsive_negative{1.0, -1e-6};  // omega^2 < 0: theta runs away
  EXPECT_THROW(theta_period_tu(1.1, 0.01, {&repulsive_negative, 1}, kBothThrustersFactor), std::domain_error);
  EXPECT_LT(theta_omega_squared(1.1, 0.01, {&repulsive_negative, 1}, kBothThrustersFactor), 0.0);
  // |theta| = 2 etilde: the satellites meet once per orbit; Delta^-2 is not integrable there.
  EXPECT_THROW(scaled_mean_distance_power(-2.0, 2.0), std::domain_error);
}

}  // namespace

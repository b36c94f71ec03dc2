// Two-body element code (sim/kepler.hpp): round trips, edge-case conventions, the mean longitude,
// Kepler's equation, angle wrapping, and Vallado's example 2-6.
//
// Tolerances are multiples of the double epsilon times the condition number of each quantity:
// 1/(1 - e) for a and the state (vis-viva and positions near pericentre of eccentric orbits),
// 1/e for the pericentre direction omega (and M, which absorbs omega's error), 1/sin i for the node.
// The multiples are about 3x the maxima measured over the 20000 random orbits of the first test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "sim/kepler.hpp"
#include "sim/thrust/thrust_noise.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = units::pi;

// Uniform reals from the project's portable generator, so the orbits are the same everywhere.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : generator_(seed) {}
  double operator()(double lo, double hi) { return lo + (hi - lo) * 0.5 * (generator_.uniform_pm1() + 1.0); }

 private:
  SplitMix64 generator_;
};

// |a - b| modulo 2 pi; both are reduced first so that the difference keeps the digits of angles < 2 pi.
double angle_difference(double a_rad, double b_rad) {
  return std::abs(wrap_pi(wrap_two_pi(a_rad) - wrap_two_pi(b_rad)));
}

// The largest error of `got` against `want`, each element divided by its tolerance (<= 1 passes).
double element_mismatch(const KeplerElements& got, const KeplerElements& want) {
  // Where kepler.hpp's conventions apply (e = 0: omega = 0; i = 0 or pi: Omega = 0) the remaining
  // angles are sums of the singular ones and as well conditioned as for e, sin i of order 1.
  const double e_floor = want.e == 0.0 ? 1.0 : want.e;
  const double sin_i = want.i_rad == 0.0 || want.i_rad == kPi ? 1.0 : std::sin(want.i_rad);
  double worst = 0.0;
  worst = std::max(worst, std::abs(got.a - want.a) / want.a / (64.0 * kEps / (1.0 - want.e)));
  worst = std::max(worst, std::abs(got.e - want.e) / (64.0 * kEps));
  worst = std::max(worst, std::abs(got.i_rad - want.i_rad) / (16.0 * kEps));
  worst = std::max(worst, angle_difference(got.raan_rad, want.raan_rad) / (16.0 * kEps / sin_i));
  worst = std::max(worst, angle_difference(got.argp_rad, want.argp_rad) / (64.0 * kEps / e_floor));
  worst = std::max(worst, angle_difference(got.mean_anomaly_rad, want.mean_anomaly_rad) /
                              (32.0 * kEps / (e_floor * (1.0 - want.e))));
  return worst;
}

// Relative position and velocity error divided by the tolerance 32 eps / (1 - e).
double state_mismatch(const CartesianState& got, const CartesianState& want, double e) {
  const double tolerance = 32.0 * kEps / (1.0 - e);
  return std::max((got.r - want.r).norm() / want.r.norm(), (got.v - want.v).norm() / want.v.norm()) / tolerance;
}

KeplerElements random_orbit(Draw& draw) {
  KeplerElements el;
  el.e = draw(1e-3, 0.95);
  el.a = draw(1.05, 10.0);
  el.i_rad = draw(0.01, kPi - 0.01);
  el.raan_rad = draw(0.0, units::two_pi);
  el.argp_rad = draw(0.0, units::two_pi);
  el.mean_anomaly_rad = draw(0.0, units::two_pi);
  return el;
}

TEST(KeplerRoundTrip, RandomOrbitsElementsStateElements) {
  Draw draw(2024);
  double worst_elements = 0.0, worst_state = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    const KeplerElements el = random_orbit(draw);
    const CartesianState state = elements_to_state(el);
    const KeplerElements back = state_to_elements(state);
    worst_elements = std::max(worst_elements, element_mismatch(back, el));
    // state -> elements -> state
    worst_state = std::max(worst_state, state_mismatch(elements_to_state(back), state, el.e));
  }
  std::printf("random orbits: worst element error %.3f of tolerance, worst state error %.3f of tolerance\n",
              worst_elements, worst_state);
  EXPECT_LE(worst_elements, 1.0);
  EXPECT_LE(worst_state, 1.0);
}

TEST(KeplerRoundTrip, MismatchRejectsPerturbedElementsAndStates) {
  // The checks above are live: a change far below any physical meaning but above rounding fails them.
  KeplerElements el{1.3, 0.2, 0.7, 1.1, 2.3, 4.5};
  const CartesianState state = elements_to_state(el);
  KeplerElements perturbed = el;
  perturbed.argp_rad += 1e-12;  // 1e-12 rad vs the 7e-14 rad tolerance at e = 0.2
  EXPECT_GT(element_mismatch(perturbed, el), 1.0);
  perturbed = el;
  perturbed.a *= 1.0 + 1e-13;
  EXPECT_GT(element_mismatch(perturbed, el), 1.0);
  CartesianState moved = state;
  moved.r.x() += 1e-13 * state.r.norm();
  EXPECT_GT(state_mismatch(moved, state, el.e), 1.0);
}

// Edge cases: conventions of kepler.hpp (e = 0: omega = 0, M is the argument of latitude;
// i = 0 or pi: Omega = 0) and the state reproduced from the returned elements.
struct EdgeCase {
  const char* name;
  KeplerElements in;
  KeplerElements expected;
};

std::vector<EdgeCase> edge_cases() {
  const double a = 1.2, w = 0.9, node = 2.1, m = 4.0;
  std::vector<EdgeCase> cases;
  cases.push_back({"e = 0", {a, 0.0, 0.8, node, w, m}, {a, 0.0, 0.8, node, 0.0, wrap_two_pi(m + w)}});
  cases.push_back({"i = 0", {a, 0.3, 0.0, node, w, m}, {a, 0.3, 0.0, 0.0, wrap_two_pi(w + node), m}});
  cases.push_back({"i = 90 deg", {a, 0.3, kPi / 2, node, w, m}, {a, 0.3, kPi / 2, node, w, m}});
  // Retrograde equatorial: the pericentre direction is at angle omega - Omega (motion is clockwise).
  cases.push_back({"i = 180 deg", {a, 0.3, kPi, node, w, m}, {a, 0.3, kPi, 0.0, wrap_two_pi(w - node), m}});
  cases.push_back({"e = 0 and i = 0", {a, 0.0, 0.0, node, w, m}, {a, 0.0, 0.0, 0.0, 0.0, wrap_two_pi(m + w + node)}});
  for (double m_e099 : {0.0, 1e-3, 0.5, kPi, 5.0}) {
    cases.push_back({"e = 0.99", {3.0, 0.99, 1.0, node, w, m_e099}, {3.0, 0.99, 1.0, node, w, m_e099}});
  }
  return cases;
}

TEST(KeplerEdgeCases, ConventionsAndRoundTrips) {
  for (const EdgeCase& c : edge_cases()) {
    SCOPED_TRACE(c.name);
    const CartesianState state = elements_to_state(c.in);
    const KeplerElements back = state_to_elements(state);
    // The undefined angles are set exactly.
    if (c.expected.e == 0.0) {
      EXPECT_EQ(back.e, 0.0);
      EXPECT_EQ(back.argp_rad, 0.0);
    }
    if (c.expected.i_rad == 0.0 || c.expected.i_rad == kPi) {
      EXPECT_EQ(back.raan_rad, 0.0);
    }
    EXPECT_LE(element_mismatch(back, c.expected), 1.0)
        << "a " << back.a << " e " << back.e << " i " << back.i_rad << " node " << back.raan_rad << " w "
        << back.argp_rad << " M " << back.mean_anomaly_rad;
    EXPECT_LE(state_mismatch(elements_to_state(back), state, c.in.e), 1.0);
  }
}

// Mean longitude against the definition M + omega + Omega of the elements the state was built from.
bool longitude_within(double got_rad, double want_rad) {
  return angle_difference(got_rad, want_rad) <= 128.0 * kEps;  // measured max 32 eps (7e-15 rad)
}

TEST(KeplerMeanLongitude, EqualsSumOfAnglesForRandomOrbits) {
  Draw draw(77);
  double worst = 0.0;
  for (int trial = 0; trial < 20000; ++trial) {
    const KeplerElements el = random_orbit(draw);
    const CartesianState s = elements_to_state(el);
    const double lambda = mean_longitude(s.r, s.v);
    worst = std::max(worst, angle_difference(lambda, el.mean_anomaly_rad + el.argp_rad + el.raan_rad));
    ASSERT_TRUE(longitude_within(lambda, el.mean_anomaly_rad + el.argp_rad + el.raan_rad));
    ASSERT_GE(lambda, 0.0);
    ASSERT_LT(lambda, units::two_pi);
  }
  std::printf("mean longitude: worst error %.3g rad\n", worst);
}

TEST(KeplerMeanLongitude, ContinuousThroughZeroEccentricityAndInclination) {
  // With M, omega, Omega fixed the definition is constant, so the computed value must not move as
  // e and i go to 0 (the classical split into omega and Omega loses all digits there).
  const double m = 1.7, w = 0.4, node = 5.9;
  double worst = 0.0;
  for (double e : {1e-2, 1e-4, 1e-6, 1e-9, 1e-12, 1e-15, 0.0}) {
    for (double i : {1e-2, 1e-4, 1e-6, 1e-9, 1e-12, 1e-15, 0.0}) {
      const CartesianState s = elements_to_state({1.1, e, i, node, w, m});
      const double lambda = mean_longitude(s.r, s.v);
      worst = std::max(worst, angle_difference(lambda, m + w + node));
      EXPECT_TRUE(longitude_within(lambda, m + w + node)) << "e " << e << " i " << i << " lambda " << lambda;
    }
  }
  std::printf("mean longitude through e, i -> 0: worst error %.3g rad\n", worst);
}

TEST(KeplerMeanLongitude, RetrogradeEquatorialIsFinite) {
  // At i = pi the sum is singular (only omega - Omega is defined); mean_longitude follows
  // state_to_elements' Omega = 0 there, and is the plain sum just outside the singular region.
  const double m = 1.7, w = 0.4, node = 2.9;
  const CartesianState equatorial = elements_to_state({1.1, 0.05, kPi, node, w, m});
  EXPECT_TRUE(longitude_within(mean_longitude(equatorial.r, equatorial.v), m + w - node));
  for (double gap : {1e-3, 1e-6, 1e-8, 1e-10}) {
    const CartesianState s = elements_to_state({1.1, 0.05, kPi - gap, node, w, m});
    EXPECT_TRUE(longitude_within(mean_longitude(s.r, s.v), m + w + node)) << "pi - i = " << gap;
  }
}

TEST(KeplerMeanLongitude, CheckRejectsPerturbedLongitude) {
  const CartesianState s = elements_to_state({1.1, 1e-9, 1e-9, 5.9, 0.4, 1.7});
  EXPECT_FALSE(longitude_within(mean_longitude(s.r, s.v) + 1e-13, 1.7 + 0.4 + 5.9));
}

bool eccentricity_within(double got, double want) { return std::abs(got - want) <= 64.0 * kEps; }  // measured 19 eps

TEST(KeplerEccentricityVector, MagnitudeEqualsE) {
  Draw draw(5);
  for (int trial = 0; trial < 5000; ++trial) {
    const KeplerElements el = random_orbit(draw);
    const CartesianState s = elements_to_state(el);
    ASSERT_TRUE(eccentricity_within(eccentricity_vector(s.r, s.v).norm(), el.e)) << trial;
  }
  for (double e : {0.0, 0.99}) {
    const CartesianState s = elements_to_state({2.0, e, 0.3, 0.2, 0.1, 3.0});
    EXPECT_TRUE(eccentricity_within(eccentricity_vector(s.r, s.v).norm(), e)) << e;
  }
  const CartesianState s = elements_to_state({2.0, 0.3, 0.3, 0.2, 0.1, 3.0});
  EXPECT_FALSE(eccentricity_within(eccentricity_vector(s.r, s.v).norm(), 0.3 + 1e-13));
}

// |E - e sin E - M| against the rounding of evaluating it: a few eps times the size of the terms.
bool kepler_residual_ok(double ecc_anomaly, double mean_anomaly, double e) {
  const double residual = ecc_anomaly - e * std::sin(ecc_anomaly) - mean_anomaly;
  return std::abs(residual) <= 8.0 * kEps * (1.0 + std::abs(mean_anomaly));
}

TEST(KeplerEquation, ResidualAndRevolution) {
  Draw draw(11);
  std::vector<double> anomalies = {0.0, 1e-300, 1e-8, -1e-8, kPi, -kPi, std::nextafter(kPi, 0.0), 3.0 * kPi, -50.0};
  for (int k = 0; k < 2000; ++k) anomalies.push_back(draw(-60.0, 60.0));
  double worst = 0.0;
  for (double e : {0.0, 0.1, 0.5, 0.79, 0.8, 0.9, 0.99, 0.999999}) {
    for (double m : anomalies) {
      const double ecc_anomaly = solve_kepler(m, e);
      const double residual = ecc_anomaly - e * std::sin(ecc_anomaly) - m;
      worst = std::max(worst, std::abs(residual) / (1.0 + std::abs(m)));
      ASSERT_TRUE(kepler_residual_ok(ecc_anomaly, m, e)) << "M " << m << " e " << e << " residual " << residual;
      // Same revolution as M: |E - M| = e |sin E| <= e.
      ASSERT_LE(std::abs(ecc_anomaly - m), e + 8.0 * kEps * (1.0 + std::abs(m)));
    }
  }
  std::printf("Kepler equation: worst residual / (1 + |M|) = %.3g (%.2f eps)\n", worst, worst / kEps);
  EXPECT_FALSE(kepler_residual_ok(solve_kepler(1.0, 0.5) + 1e-13, 1.0, 0.5));
}

bool in_minus_pi_pi(double x) { return x > -kPi && x <= kPi; }

TEST(KeplerWrap, RangeIncludingBothEnds) {
  EXPECT_EQ(wrap_pi(kPi), kPi);
  EXPECT_EQ(wrap_pi(-kPi), kPi);  // -pi is outside (-pi, pi] and maps to pi
  EXPECT_EQ(wrap_pi(0.0), 0.0);
  EXPECT_EQ(wrap_pi(units::two_pi), 0.0);
  EXPECT_EQ(wrap_pi(std::nextafter(-kPi, 0.0)), std::nextafter(-kPi, 0.0));
  EXPECT_TRUE(in_minus_pi_pi(wrap_pi(std::nextafter(kPi, 4.0))));
  EXPECT_EQ(wrap_two_pi(-1e-300), 0.0);  // 2 pi - 1e-300 rounds to 2 pi, which maps to 0
  EXPECT_EQ(wrap_two_pi(units::two_pi), 0.0);
  Draw draw(3);
  for (int k = 0; k < 10000; ++k) {
    const double x = draw(-1000.0, 1000.0);
    const double y = wrap_pi(x);
    ASSERT_TRUE(in_minus_pi_pi(y)) << x;
    // y - x is a whole number of turns, to the rounding of x (|x| <= 1000: ulp 1.1e-13).
    const double turns = (y - x) / units::two_pi;
    ASSERT_NEAR(turns, std::round(turns), 1e-13) << x;
    const double z = wrap_two_pi(x);
    ASSERT_TRUE(z >= 0.0 && z < units::two_pi) << x;
  }
  for (double x : {3.0 * kPi, -3.0 * kPi, 1e6 * kPi, -1e6 * kPi}) EXPECT_TRUE(in_minus_pi_pi(wrap_pi(x))) << x;
  EXPECT_FALSE(in_minus_pi_pi(-kPi));  // the range check itself rejects the excluded end
}

// Vallado, Fundamentals of Astrodynamics and Applications, 4th ed. (2013), example 2-6 (COE2RV) with
// the corrected answer of the author's errata (celestrak.org/software/vallado/ErrataVer4.pdf):
// p = 11067.790 km, e = 0.83285, i = 87.87 deg, Omega = 227.89 deg, omega = 53.38 deg, nu = 92.335 deg
// -> r = (6525.368, 6861.532, 6449.119) km, v = (4.902279, 5.533140, -1.975710) km/s,
// mu = 398600.4418 km^3/s^2 (the book's value). Tolerance: half a unit of the last printed digit
// (our conversion is exact to ~1e-15 relative, so the tolerance is the rounding of the answer).
// Example 2-5 (RV2COE) is not used: its printed answer (a = 36127.343 km, i = 87.870 deg) is not
// reproduced by the printed inputs to its printed digits (they give a = 36127.338 km, i = 87.869 deg).
bool vallado_2_6_matches(const CartesianState& s) {
  const Vec3 r_km(6525.368, 6861.532, 6449.119);
  const Vec3 v_kms(4.902279, 5.533140, -1.975710);
  return (s.r - r_km).cwiseAbs().maxCoeff() <= 5e-4 && (s.v - v_kms).cwiseAbs().maxCoeff() <= 5e-7;
}

KeplerElements vallado_2_6_elements(double nu_deg) {
  const double e = 0.83285, p_km = 11067.790, nu = nu_deg * units::deg;
  const double ecc_anomaly = std::atan2(std::sqrt(1.0 - e * e) * std::sin(nu), e + std::cos(nu));
  return {p_km / (1.0 - e * e), e,
          87.87 * units::deg,   227.89 * units::deg,
          53.38 * units::deg,   ecc_anomaly - e * std::sin(ecc_anomaly)};
}

TEST(KeplerVallado, Example2_6) {
  const double mu_km3_s2 = 398600.4418;
  const CartesianState s = elements_to_state(vallado_2_6_elements(92.335), mu_km3_s2);
  std::printf("Vallado 2-6: r = (%.6f, %.6f, %.6f) km, v = (%.9f, %.9f, %.9f) km/s\n", s.r.x(), s.r.y(), s.r.z(),
              s.v.x(), s.v.y(), s.v.z());
  EXPECT_TRUE(vallado_2_6_matches(s));
  const KeplerElements back = state_to_elements(s, mu_km3_s2);
  EXPECT_LE(element_mismatch(back, vallado_2_6_elements(92.335)), 1.0);
  // Moving the satellite by 0.001 deg of true anomaly (~0.2 km) must fail the same check.
  EXPECT_FALSE(vallado_2_6_matches(elements_to_state(vallado_2_6_elements(92.336), mu_km3_s2)));
}

TEST(KeplerErrors, NonEllipticInputsThrow) {
  EXPECT_THROW(elements_to_state({1.0, 1.0, 0.0, 0.0, 0.0, 0.0}), std::domain_error);
  EXPECT_THROW(elements_to_state({-1.0, 0.1, 0.0, 0.0, 0.0, 0.0}), std::domain_error);
  EXPECT_THROW(state_to_elements({Vec3(1.0, 0.0, 0.0), Vec3(0.0, 1.5, 0.0)}), std::domain_error);  // e = 1.25
  EXPECT_THROW(state_to_elements({Vec3(1.0, 0.0, 0.0), Vec3(0.0, std::sqrt(2.0), 0.0)}),
               std::domain_error);  // parabola
}

}  // namespace
}  // namespace ff

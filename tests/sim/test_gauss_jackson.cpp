// Gauss-Jackson 8 against independent references: published Stormer-Cowell and Adams-Moulton
// coefficients, exactness on polynomials, Vallado's Kepler example, the analytic two-body
// solution, conservation laws, its order of convergence, its output and step choice.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sim/gravity/point_mass.hpp"
#include "sim/integrators/gauss_jackson.hpp"
#include "sim/integrators/gauss_jackson_coefficients.hpp"
#include "support/integrator_test_support.hpp"

namespace ff {
namespace {

using test::within;

// ---------------------------------------------------------------- coefficients
// The difference-form series are classical: Cowell (implicit Stormer) coefficients
// 1/12, 0, -1/240, -1/240, -221/60480, -19/6048, -9829/3628800, -407/172800,
// -330157/159667200 and Adams-Moulton coefficients -1/2, -1/12, -1/24, -19/720, -3/160,
// -863/60480, -275/24192, -33953/3628800, -8183/1036800 (the classical tables, e.g.
// Hairer-Norsett-Wanner I, sections III.1 and III.10).
constexpr std::array<double, 9> kCowell = {1.0 / 12,
                                           0.0,
                                           -1.0 / 240,
                                           -1.0 / 240,
                                           -221.0 / 60480,
                                           -19.0 / 6048,
                                           -9829.0 / 3628800,
                                           -407.0 / 172800,
                                           -330157.0 / 159667200};
constexpr std::array<double, 9> kAdamsMoulton = {-1.0 / 2,       -1.0 / 12,          -1.0 / 24,
                                                 -19.0 / 720,    -3.0 / 160,         -863.0 / 60480,
                                                 -275.0 / 24192, -33953.0 / 3628800, -8183.0 / 1036800};

// Equal to 2 units of roundoff of the larger magnitude (the series are derived in long double
// and rounded once; the rationals are rounded once).
bool series_match(const std::array<double, 9>& derived, const std::array<double, 9>& published) {
  for (int k = 0; k < 9; ++k)
    if (std::abs(derived[k] - published[k]) > 4.5e-16 * std::max(std::abs(published[k]), 1e-3)) return false;
  return true;
}

TEST(GaussJacksonCoefficients, SeriesMatchPublishedRationals) {
  const auto& c = gauss_jackson::coefficients();
  EXPECT_TRUE(series_match(c.h_series, kCowell));
  EXPECT_TRUE(series_match(c.k_series, kAdamsMoulton));
  // Berry & Healy (2004), 8th-order ordinate tables: a_{4,4} = 3250433/53222400, the weight
  // of the newest node in the corrector, and b_{4,4} = -19087/89600 for the velocity, whose
  // first sum carries f_n / 2 more than ours (so our weight is b_{4,4} - 1/2).
  EXPECT_NEAR(c.position[1][8], 3250433.0 / 53222400.0, 1e-16);
  EXPECT_NEAR(c.velocity[0][8], -19087.0 / 89600.0 - 0.5, 2e-16);
}

TEST(GaussJacksonCoefficients, FailingVariantRejectsAPerturbedSeries) {
  std::array<double, 9> wrong = kCowell;
  wrong[6] = -9829.0 / 3628801;  // a wrong denominator
  EXPECT_FALSE(series_match(gauss_jackson::coefficients().h_series, wrong));
}

// Every formula is exact when r(t) is a polynomial of degree <= 10 (f of degree <= 8): build
// the sums from r, v at node 0 with the first start-up formula, run the recurrences, and
// compare every mid-window formula, the predictor and the corrector with the polynomial.
double max_formula_residual(int degree) {
  const auto& c = gauss_jackson::coefficients();
  const double h = 0.1, t0 = 0.37;
  auto x = [&](double t) {
    double s = 0;
    for (int q = 0; q <= degree; ++q) s += std::pow(t, q) / (q + 1);
    return s;
  };
  auto v = [&](double t) {
    double s = 0;
    for (int q = 1; q <= degree; ++q) s += q * std::pow(t, q - 1) / (q + 1);
    return s;
  };
  auto f = [&](double t) {
    double s = 0;
    for (int q = 2; q <= degree; ++q) s += q * (q - 1) * std::pow(t, q - 2) / (q + 1);
    return s;
  };
  std::array<double, 10> a{}, s1{}, s2{};
  for (int j = 0; j < 10; ++j) a[j] = f(t0 + j * h);
  s1[0] = v(t0) / h;
  s2[0] = x(t0) / (h * h);
  for (int m = 0; m < 9; ++m) {
    s1[0] -= c.velocity[8][m] * a[m];
    s2[0] -= c.position[9][m] * a[m];
  }
  for (int j = 1; j < 10; ++j) {
    s2[j] = s2[j - 1] + s1[j - 1];
    s1[j] = s1[j - 1] + a[j];
  }
  double worst = 0.0;
  for (int j = 1; j < 9; ++j) {  // mid-window formulas, window 0..8, node j at p = 8 - j
    double r = s2[j], w = s1[j];
    for (int m = 0; m < 9; ++m) {
      r += c.position[8 - j + 1][m] * a[m];
      w += c.velocity[8 - j][m] * a[m];
    }
    worst = std::max(
        {worst, std::abs(h * h * r - x(t0 + j * h)) / x(t0 + j * h), std::abs(h * w - v(t0 + j * h)) / v(t0 + j * h)});
  }
  double predicted = s2[9], corrected = s2[9];
  for (int m = 0; m < 9; ++m) {
    predicted += c.position[0][m] * a[m];
    corrected += c.position[1][m] * a[m + 1];
  }
  const double x9 = x(t0 + 9 * h);
  return std::max({worst, std::abs(h * h * predicted - x9) / x9, std::abs(h * h * corrected - x9) / x9});
}

// Roundoff only: the sums are ~100 times r, so 1e-13 allows ~50 ulp.
bool formulas_exact(double residual) { return residual < 1e-13; }

TEST(GaussJacksonCoefficients, ExactForPolynomialsOfDegree10) {
  double worst = 0.0;
  for (int degree = 0; degree <= 10; ++degree) worst = std::max(worst, max_formula_residual(degree));
  std::printf("max relative residual, degrees 0..10: %.2e\n", worst);
  EXPECT_TRUE(formulas_exact(worst));
}

TEST(GaussJacksonCoefficients, FailingVariantDegree11IsNotExact) {
  EXPECT_FALSE(formulas_exact(max_formula_residual(11)));
}

// ---------------------------------------------------------------- Vallado example 2-4
struct ValladoRun {
  Vec3 r_km, v_kms, r_kepler_km, v_kepler_kms;
};

ValladoRun vallado_by_gauss_jackson() {
  const double mu = test::vallado::gm_km3_s2 / units::gm_earth_km3_s2, dt_tu = test::vallado::dt_s / units::time_unit_s;
  const CartesianState s0 = test::vallado::initial_state();
  const PointMass model(mu);
  Acceleration f(model);
  IntegratorOptions options;
  options.output_step_tu = dt_tu;  // the 40 minutes fall on a grid node
  GaussJackson8 integrator(f, test::state_from({s0}), options);
  FormationState out;
  EXPECT_EQ(integrator.advance_to(dt_tu, out), RunStatus::ok);
  const CartesianState exact = test::kepler_after(state_to_elements(s0, mu), dt_tu, mu);
  return {out.r[0] * units::earth_radius_km, out.v[0] * units::velocity_unit_kmps, exact.r * units::earth_radius_km,
          exact.v * units::velocity_unit_kmps};
}

TEST(GaussJacksonVallado, Example2_4MatchesPrintedValuesAndOwnKepler) {
  const ValladoRun x = vallado_by_gauss_jackson();
  std::printf("gauss_jackson8 - printed: %.2e km; - own Kepler: %.2e km, %.2e km/s\n",
              (x.r_km - test::vallado::r_km).cwiseAbs().maxCoeff(), (x.r_km - x.r_kepler_km).norm(),
              (x.v_kms - x.v_kepler_kms).norm());
  EXPECT_TRUE(test::vallado::matches_printed(x.r_km, x.v_kms));
  // Half a revolution at tolerance 1e-12 (the error after one revolution): 1e-8 km = 1.4e-12.
  EXPECT_TRUE(within(x.r_km, x.r_kepler_km, 1e-8));
  EXPECT_TRUE(within(x.v_kms, x.v_kepler_kms, 1e-11));
}

TEST(GaussJacksonVallado, FailingVariantRejectsAPerturbedPrintedValue) {
  const ValladoRun x = vallado_by_gauss_jackson();
  EXPECT_FALSE(test::vallado::matches_printed(x.r_km, x.v_kms, test::vallado::r_km + Vec3(-2e-4, 0.0, 0.0)));
}

// ---------------------------------------------------------------- random orbits
// The tolerance is the error per revolution (calibrated to within a factor 2 for e <= 0.5);
// three revolutions: measured 7.1e-12, bound 3e-11.
constexpr double kRandomOrbitBound = 3e-11;

double max_random_orbit_error(double reference_shift_tu) {
  std::mt19937_64 rng(7);
  const PointMass model;
  double worst = 0.0;
  for (int i = 0; i < 40; ++i) {
    const KeplerElements el = test::random_orbit(rng, 0.5);  // the calibrated range: e <= 0.5
    Acceleration f(model);
    IntegratorOptions options;
    options.max_step_tu = 100.0;
    GaussJackson8 integrator(f, test::state_from_elements({el}), options);
    FormationState out;
    const double t = 3.0 * test::period_tu(el.a);
    EXPECT_EQ(integrator.advance_to(t, out), RunStatus::ok);
    worst = std::max(worst, test::kepler_position_error(out, el, t + reference_shift_tu));
  }
  return worst;
}

TEST(GaussJacksonKepler, ManyRandomOrbits) {
  const double worst = max_random_orbit_error(0.0);
  std::printf("40 random orbits (e < 0.5), 3 revolutions, tol 1e-12: max relative position error %.2e\n", worst);
  EXPECT_LT(worst, kRandomOrbitBound);
}

TEST(GaussJacksonKepler, FailingVariantRejectsAReferenceEightMicrosecondsLate) {
  EXPECT_GE(max_random_orbit_error(1e-8), kRandomOrbitBound);
}

// ---------------------------------------------------------------- conservation
test::ConservationRun run_1e4_orbits(double tolerance) { return test::run_1e4_orbits("gauss_jackson8", tolerance); }

// Secular drifts, measured 2.4e-10 / 1.0e-10 (79 steps per revolution) and 2.8e-12 / 1.2e-12
// (160 steps). Stated bounds per 1e4 revolutions: 5e-10 at tolerance 1e-12, 6e-12 at 1e-13
// (dop853 at 1e-13: 2.6e-11 for 4.6 times the evaluations).
constexpr double kDriftBound12 = 5e-10, kDriftBound13 = 6e-12;

TEST(GaussJacksonConservation, EnergyAndAngularMomentumOver1e4Orbits) {
  const test::ConservationRun loose = run_1e4_orbits(1e-12), tight = run_1e4_orbits(1e-13);
  const test::Drift dl = test::two_body_drift(loose.first, loose.last),
                    dt = test::two_body_drift(tight.first, tight.last);
  std::printf("1e4 orbits: tol 1e-12 |dE/E| %.2e |dh|/h %.2e; tol 1e-13 |dE/E| %.2e |dh|/h %.2e\n", dl.energy,
              dl.angular_momentum, dt.energy, dt.angular_momentum);
  EXPECT_TRUE(test::drift_below(dl, kDriftBound12));
  EXPECT_TRUE(test::drift_below(dt, kDriftBound13));
}

TEST(GaussJacksonConservation, FailingVariantRejectsAPerturbedFinalState) {
  test::ConservationRun run = run_1e4_orbits(1e-13);
  run.last.r[0] *= 1.0 + 1e-11;  // a 1e-11 radial error changes the energy by ~1e-11
  EXPECT_FALSE(test::drift_below(test::two_body_drift(run.first, run.last), kDriftBound13));
}

// ---------------------------------------------------------------- order of convergence
// 9 nodes: local error O(h^11), global O(h^9); on Kepler orbits the measured slope is 9.5 to
// 11 (the leading secular term partly cancels over a revolution). Berry & Healy call the
// method "8th order" after its highest difference.
bool converges_like_gauss_jackson(double slope) { return slope > 8.5 && slope < 11.5; }

TEST(GaussJacksonConvergence, ErrorFallsWithTheNinthToTenthPowerOfTheStep) {
  KeplerElements el;
  el.a = 2.0;
  el.e = 0.1;
  el.i_rad = 0.4;
  const PointMass model;
  const double period = test::period_tu(el.a), t = 10.0 * period;
  std::vector<double> steps, errors;
  for (double n : {40.0, 50.0, 64.0, 80.0}) {
    Acceleration f(model);
    IntegratorOptions options;
    options.initial_step_tu = period / n;
    GaussJackson8 integrator(f, test::state_from_elements({el}), options);
    FormationState out;
    ASSERT_EQ(integrator.advance_to(t, out), RunStatus::ok);
    steps.push_back(period / n);
    errors.push_back((out.r[0] - test::kepler_after(el, t).r).norm() / el.a);
  }
  const double slope = test::log_log_slope(steps, errors);
  std::printf("errors %.2e %.2e %.2e %.2e, slope %.2f\n", errors[0], errors[1], errors[2], errors[3], slope);
  EXPECT_TRUE(converges_like_gauss_jackson(slope));
}

TEST(GaussJacksonConvergence, FailingVariantRejectsASeventhOrderSequence) {
  const std::vector<double> steps = {0.4, 0.3, 0.2, 0.1};
  std::vector<double> errors;
  for (double h : steps) errors.push_back(std::pow(h, 7.0));
  EXPECT_FALSE(converges_like_gauss_jackson(test::log_log_slope(steps, errors)));
}

// ---------------------------------------------------------------- output and step choice
// Worst error over a run sampled on nodes (t = k h) or between them (t = (k + 0.37) h, the
// start-up window included), against Kepler at the sample time plus reference_shift_tu.
double worst_sample_error(bool on_nodes, double reference_shift_tu) {
  KeplerElements el;
  el.a = units::km_to_re(7000.0);
  el.e = 0.05;
  el.i_rad = 0.9;
  const PointMass model;
  const double t_end = 3.0 * test::period_tu(el.a);
  Acceleration f(model);
  GaussJackson8 integrator(f, test::state_from_elements({el}), IntegratorOptions{});
  const double h = integrator.step_tu();
  FormationState out;
  double worst = 0.0;
  for (int k = 0; (k + 1) * h < t_end; ++k) {
    const double t = on_nodes ? k * h : (k + 0.37) * h;
    EXPECT_EQ(integrator.advance_to(t, out), RunStatus::ok);
    const CartesianState exact = test::kepler_after(el, t + reference_shift_tu);
    worst = std::max(worst, (out.r[0] - exact.r).norm() / el.a + (out.v[0] - exact.v).norm() / exact.v.norm());
  }
  return worst;
}

// The interpolation error is O(h^11) per interval, far below the global error.
bool interpolation_as_accurate(double between, double nodes) { return between < 1.5 * nodes; }

TEST(GaussJacksonOutput, InterpolationBetweenNodesIsAsAccurateAsTheNodes) {
  const double nodes = worst_sample_error(true, 0.0), between = worst_sample_error(false, 0.0);
  std::printf("max error on nodes %.2e, between nodes %.2e\n", nodes, between);
  EXPECT_TRUE(interpolation_as_accurate(between, nodes));
}

TEST(GaussJacksonOutput, FailingVariantRejectsOutputAtShiftedTimes) {
  EXPECT_FALSE(interpolation_as_accurate(worst_sample_error(false, 1e-8), worst_sample_error(true, 0.0)));
}

TEST(GaussJacksonStep, DividesTheOutputStepSoSamplesFallOnNodes) {
  KeplerElements el;
  el.a = units::km_to_re(7000.0);
  el.e = 0.01;
  const PointMass model;
  Acceleration f(model);
  IntegratorOptions options;
  options.output_step_tu = 0.5;
  GaussJackson8 integrator(f, test::state_from_elements({el}), options);
  const double per_sample = 0.5 / integrator.step_tu();
  EXPECT_NEAR(per_sample, std::round(per_sample), 1e-9);
  EXPECT_LE(integrator.step_tu(), GaussJackson8::automatic_step_tu(test::state_from_elements({el}), options.tolerance));
  FormationState out;
  ASSERT_EQ(integrator.advance_to(10 * 0.5, out), RunStatus::ok);
  EXPECT_EQ(integrator.steps(), static_cast<std::uint64_t>(10 * std::round(per_sample)));  // no step beyond t
  EXPECT_EQ(out.t_tu, 5.0);
}

TEST(GaussJacksonStep, SamplingFinerThanTheStepMakesTheStepAMultiple) {
  KeplerElements el;
  el.a = units::km_to_re(7000.0);
  const PointMass model;
  Acceleration f(model);
  IntegratorOptions options;
  options.output_step_tu = 0.01;  // finer than the natural ~0.09 tu
  const FormationState s = test::state_from_elements({el});
  GaussJackson8 integrator(f, s, options);
  const double per_node = integrator.step_tu() / 0.01;
  EXPECT_NEAR(per_node, std::round(per_node), 1e-9);
  EXPECT_GE(per_node, 1.0);
  EXPECT_LE(integrator.step_tu(), GaussJackson8::automatic_step_tu(s, options.tolerance));
}

// The calibration fit is within a factor 2 of the measurements it came from: allow 4.
bool follows_tolerance(double error, double tolerance) { return error > tolerance / 4.0 && error < tolerance * 4.0; }

TEST(GaussJacksonStep, CalibrationMakesTheOneRevolutionErrorFollowTheTolerance) {
  KeplerElements el;
  el.a = units::km_to_re(7000.0);
  el.e = 0.01;
  el.i_rad = 0.5;
  const PointMass model;
  const double t = test::period_tu(el.a);
  for (double tol : {1e-9, 1e-10, 1e-11, 1e-12}) {
    Acceleration f(model);
    IntegratorOptions options;
    options.tolerance = tol;
    GaussJackson8 integrator(f, test::state_from_elements({el}), options);
    FormationState out;
    ASSERT_EQ(integrator.advance_to(t, out), RunStatus::ok);
    const double error = (out.r[0] - test::kepler_after(el, t).r).norm() / el.a;
    std::printf("tol %.0e: %.1f steps/rev, error after one revolution %.2e\n", tol, t / integrator.step_tu(), error);
    EXPECT_TRUE(follows_tolerance(error, tol));
  }
}

TEST(GaussJacksonStep, FailingVariantRejectsAnErrorTenTimesTheTolerance) {
  EXPECT_FALSE(follows_tolerance(1e-11, 1e-12));
  EXPECT_FALSE(follows_tolerance(1e-13, 1e-12));
}

TEST(GaussJacksonStep, ConvergedPredictorCostsOneEvaluationPerStep) {
  KeplerElements el;
  el.a = units::km_to_re(7000.0);
  el.e = 0.01;
  const PointMass model;
  const auto evaluations_per_step = [&](double tol) {
    Acceleration f(model);
    IntegratorOptions options;
    options.tolerance = tol;
    GaussJackson8 integrator(f, test::state_from_elements({el}), options);
    FormationState out;
    integrator.advance_to(1.0, out);  // past the start-up
    const auto e0 = f.evaluations();
    const auto s0 = integrator.steps();
    integrator.advance_to(100.0, out);
    return static_cast<double>(f.evaluations() - e0) / static_cast<double>(integrator.steps() - s0);
  };
  const double pece = evaluations_per_step(1e-11), converged = evaluations_per_step(1e-13);
  std::printf("evaluations per step: tol 1e-11 %.3f, tol 1e-13 %.3f\n", pece, converged);
  EXPECT_NEAR(pece, 2.0, 0.05);
  EXPECT_LT(converged, 1.05);
}

}  // namespace
}  // namespace ff

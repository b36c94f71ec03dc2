// DOP853 against independent references: its tableau's order conditions, Vallado's Kepler
// example, the analytic two-body solution, conservation laws, its convergence behaviour.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sim/gravity/point_mass.hpp"
#include "sim/integrators/dop853.hpp"
#include "sim/integrators/dop853_coefficients.hpp"
#include "sim/integrators/integrator_support.hpp"
#include "support/integrator_test_support.hpp"

namespace ff {
namespace {

using test::within;

// ---------------------------------------------------------------- tableau
// The tableau satisfies its basic order conditions: every row sums to its node c_i, the
// 8th-order weights integrate c^q exactly for q <= 7, the error estimates vanish on constants.
// Tolerance 1e-14: the coefficients have 30 digits, so only the double rounding of sums of up
// to 16 terms of size <= 400 (about 400 * 16 * 1.1e-16 = 7e-13 in the worst row) remains;
// the largest observed residual is below 1e-14.
struct TableauResiduals {
  double row_sums = 0.0, quadrature = 0.0, estimates = 0.0;
};

TableauResiduals tableau_residuals(const double (&a)[16][16], const double (&c)[16]) {
  namespace tab = dop853_tableau;
  TableauResiduals res;
  for (int i = 1; i < tab::kDenseStages; ++i) {
    double sum = 0.0;
    for (int j = 0; j < i; ++j) sum += a[i][j];
    res.row_sums = std::max(res.row_sums, std::abs(sum - c[i]) / (1.0 + std::abs(c[i])));
  }
  for (int q = 0; q <= 7; ++q) {
    double sum = 0.0;
    for (int j = 0; j < tab::kStages; ++j) sum += a[12][j] * std::pow(c[j], q);
    res.quadrature = std::max(res.quadrature, std::abs(sum - 1.0 / (q + 1)));
  }
  double e5 = 0.0, dense[4] = {};
  for (int j = 0; j < tab::kStages; ++j) e5 += tab::kE5[j];
  for (int r = 0; r < 4; ++r)
    for (int j = 0; j < tab::kDenseStages; ++j) dense[r] += tab::kD[r][j];
  res.estimates =
      std::max({std::abs(e5), std::abs(tab::kBhh1 + tab::kBhh2 + tab::kBhh3 - 1.0), std::abs(dense[0]) / 100,
                std::abs(dense[1]) / 100, std::abs(dense[2]) / 100, std::abs(dense[3]) / 100});
  return res;
}

bool tableau_consistent(const TableauResiduals& r) {
  return r.row_sums < 1e-14 && r.quadrature < 1e-14 && r.estimates < 1e-14;
}

TEST(Dop853Tableau, SatisfiesRowSumsQuadratureAndEstimateConditions) {
  const TableauResiduals r = tableau_residuals(dop853_tableau::kA, dop853_tableau::kC);
  std::printf("row sums %.2e, quadrature %.2e, estimates %.2e\n", r.row_sums, r.quadrature, r.estimates);
  EXPECT_TRUE(tableau_consistent(r));
}

TEST(Dop853Tableau, FailingVariantRejectsAMistypedCoefficient) {
  double a[16][16];
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) a[i][j] = dop853_tableau::kA[i][j];
  a[9][6] *= 1.0 + 1e-12;  // a typo in the 13th digit of a_{10,7}
  EXPECT_FALSE(tableau_consistent(tableau_residuals(a, dop853_tableau::kC)));
}

// ---------------------------------------------------------------- Vallado example 2-4
struct ValladoResult {
  Vec3 r_km, v_kms;
};

ValladoResult vallado_by_dop853(double gm_km3_s2) {
  const PointMass model(gm_km3_s2 / units::gm_earth_km3_s2);
  Acceleration f(model);
  IntegratorOptions options;
  options.tolerance = 1e-13;
  Dop853 integrator(f, test::state_from({test::vallado::initial_state()}), options);
  FormationState out;
  EXPECT_EQ(integrator.advance_to(test::vallado::dt_s / units::time_unit_s, out), RunStatus::ok);
  return {out.r[0] * units::earth_radius_km, out.v[0] * units::velocity_unit_kmps};
}

ValladoResult vallado_by_kepler(double gm_km3_s2) {
  const double mu = gm_km3_s2 / units::gm_earth_km3_s2;
  const KeplerElements el = state_to_elements(test::vallado::initial_state(), mu);
  const CartesianState c = test::kepler_after(el, test::vallado::dt_s / units::time_unit_s, mu);
  return {c.r * units::earth_radius_km, c.v * units::velocity_unit_kmps};
}

TEST(Dop853Vallado, Example2_4MatchesPrintedValuesAndOwnKepler) {
  const ValladoResult integrated = vallado_by_dop853(test::vallado::gm_km3_s2);
  const ValladoResult analytic = vallado_by_kepler(test::vallado::gm_km3_s2);
  std::printf("dop853 - printed: %.2e km, %.2e km/s; dop853 - own Kepler: %.2e km\n",
              (integrated.r_km - test::vallado::r_km).cwiseAbs().maxCoeff(),
              (integrated.v_kms - test::vallado::v_kms).cwiseAbs().maxCoeff(),
              (integrated.r_km - analytic.r_km).norm());
  EXPECT_TRUE(test::vallado::matches_printed(integrated.r_km, integrated.v_kms));
  // Against the analytic propagation: half an orbit at tolerance 1e-13 leaves ~1e-12 relative;
  // 1e-8 km is 1.4e-12 of the radius.
  EXPECT_TRUE(within(integrated.r_km, analytic.r_km, 1e-8));
  EXPECT_TRUE(within(integrated.v_kms, analytic.v_kms, 1e-11));
}

TEST(Dop853Vallado, PaperGmShiftsTheResultByTheAnalyticGmEffect) {
  // With the paper's GM (398600.5) the answer moves by metres; the shift must be the one the
  // analytic solution predicts for that GM change, to the printed precision.
  const ValladoResult paper = vallado_by_dop853(units::gm_earth_km3_s2);
  const Vec3 expected_shift_km =
      vallado_by_kepler(units::gm_earth_km3_s2).r_km - vallado_by_kepler(test::vallado::gm_km3_s2).r_km;
  std::printf("GM shift %.4f km (analytic), measured - analytic %.2e km\n", expected_shift_km.norm(),
              ((paper.r_km - test::vallado::r_km) - expected_shift_km).cwiseAbs().maxCoeff());
  EXPECT_GT(expected_shift_km.norm(), 1e-3);  // the GM difference is visible (metres)
  EXPECT_TRUE(within(paper.r_km - test::vallado::r_km, expected_shift_km, 1e-4));
}

TEST(Dop853Vallado, FailingVariantRejectsAPerturbedPrintedValue) {
  const ValladoResult x = vallado_by_dop853(test::vallado::gm_km3_s2);
  EXPECT_FALSE(test::vallado::matches_printed(x.r_km, x.v_kms, test::vallado::r_km + Vec3(0.0, 2e-4, 0.0)));
  EXPECT_FALSE(
      test::vallado::matches_printed(x.r_km, x.v_kms, test::vallado::r_km, test::vallado::v_kms + Vec3(0, 0, 2e-6)));
}

// ---------------------------------------------------------------- random orbits
// Measured 4.6e-10 over 40 orbits (the most eccentric ones dominate): bound 1.5e-9.
constexpr double kRandomOrbitBound = 1.5e-9;

// Worst relative position error over the orbits after `revolutions`, against the analytic
// solution at the integrated time plus `reference_shift_tu` (0 for the real test).
double max_relative_kepler_error(const std::vector<KeplerElements>& orbits, double revolutions,
                                 double reference_shift_tu = 0.0) {
  const PointMass model;
  double worst = 0.0;
  for (const KeplerElements& el : orbits) {
    Acceleration f(model);
    IntegratorOptions options;
    options.tolerance = 1e-12;
    Dop853 integrator(f, test::state_from_elements({el}), options);
    FormationState out;
    const double t = revolutions * test::period_tu(el.a);
    EXPECT_EQ(integrator.advance_to(t, out), RunStatus::ok);
    worst = std::max(worst, test::kepler_position_error(out, el, t + reference_shift_tu));
  }
  return worst;
}

std::vector<KeplerElements> random_orbits() {
  std::mt19937_64 rng(20240611);
  std::vector<KeplerElements> orbits;
  for (int i = 0; i < 40; ++i) orbits.push_back(test::random_orbit(rng, 0.8));
  return orbits;
}

TEST(Dop853Kepler, ManyRandomOrbits) {
  const double worst = max_relative_kepler_error(random_orbits(), 3.0);
  std::printf("40 random orbits (e < 0.8), 3 revolutions, tol 1e-12: max relative position error %.2e\n", worst);
  EXPECT_LT(worst, kRandomOrbitBound);
}

TEST(Dop853Kepler, FailingVariantRejectsAReferenceEightMicrosecondsLate) {
  // 1e-8 tu (8 microseconds) of motion is ~1e-8 of the radius.
  EXPECT_GE(max_relative_kepler_error(random_orbits(), 3.0, 1e-8), kRandomOrbitBound);
}

// ---------------------------------------------------------------- conservation
// The drift is secular (linear in time, truncation-dominated at this tolerance): measured
// 2.6e-11 (energy) and 1.3e-11 (angular momentum). Stated bound: 1e-10 per 1e4 revolutions at
// tolerance 1e-13.
constexpr double kDriftBound = 1e-10;

test::ConservationRun run_1e4_orbits() { return test::run_1e4_orbits("dop853", 1e-13); }

TEST(Dop853Conservation, EnergyAndAngularMomentumOver1e4Orbits) {
  const test::ConservationRun run = run_1e4_orbits();
  const test::Drift d = test::two_body_drift(run.first, run.last);
  std::printf("1e4 orbits, tol 1e-13: |dE/E| = %.2e, |dh|/h = %.2e\n", d.energy, d.angular_momentum);
  EXPECT_TRUE(test::drift_below(d, kDriftBound));
}

TEST(Dop853Conservation, FailingVariantRejectsAPerturbedFinalState) {
  test::ConservationRun run = run_1e4_orbits();
  run.last.v[0] *= 1.0 + 1e-9;  // a 1e-9 velocity error is a 2e-9 energy error
  EXPECT_FALSE(test::drift_below(test::two_body_drift(run.first, run.last), kDriftBound));
}

// ---------------------------------------------------------------- convergence
// An 8th-order method: log(error) against log(evaluations) has slope -8 or steeper (h ~
// evaluations^-1; Hairer's estimate is O(h^8) per step, so h ~ tol^(1/8)), and the error is
// roughly proportional to the tolerance. Measured on Kepler orbits: slopes -8.9 (LEO, 1000
// revolutions) to -9.7 (e = 0.2, 10 revolutions) against evaluations, 1.1 to 1.2 against the
// tolerance: the global error converges somewhat faster than the asymptotic h^8.
struct Convergence {
  double slope_vs_evaluations, slope_vs_tolerance;
};

bool behaves_as_order_8(const Convergence& c) {
  return c.slope_vs_evaluations < -7.5 && c.slope_vs_evaluations > -10.5 && c.slope_vs_tolerance > 0.9 &&
         c.slope_vs_tolerance < 1.3;
}

TEST(Dop853Convergence, EighthOrderAndToleranceProportional) {
  KeplerElements el;
  el.a = 2.0;
  el.e = 0.2;
  el.i_rad = 0.4;
  const PointMass model;
  std::vector<double> tolerances, evaluations, errors;
  for (double tol : {1e-9, 1e-10, 1e-11, 1e-12, 1e-13}) {
    Acceleration f(model);
    IntegratorOptions options;
    options.tolerance = tol;
    options.max_step_tu = 100.0;  // let the error control alone choose the steps
    Dop853 integrator(f, test::state_from_elements({el}), options);
    FormationState out;
    const double t = 10.0 * test::period_tu(el.a);
    ASSERT_EQ(integrator.advance_to(t, out), RunStatus::ok);
    tolerances.push_back(tol);
    evaluations.push_back(static_cast<double>(f.evaluations()));
    errors.push_back((out.r[0] - test::kepler_after(el, t).r).norm() / el.a);
  }
  const Convergence c{test::log_log_slope(evaluations, errors), test::log_log_slope(tolerances, errors)};
  std::printf("slope of error vs evaluations %.2f, vs tolerance %.2f\n", c.slope_vs_evaluations, c.slope_vs_tolerance);
  EXPECT_TRUE(behaves_as_order_8(c));
}

TEST(Dop853Convergence, FailingVariantRejectsAFourthOrderSequence) {
  const std::vector<double> evaluations = {1000, 2000, 4000, 8000}, tolerances = {1e-6, 1e-7, 1e-8, 1e-9};
  std::vector<double> errors;
  for (double n : evaluations) errors.push_back(std::pow(n, -4.0));
  EXPECT_FALSE(behaves_as_order_8({test::log_log_slope(evaluations, errors), test::log_log_slope(tolerances, errors)}));
}

// ---------------------------------------------------------------- dense output
// The 7th-order extension adds an interpolation error of the order of the local error
// (tolerance level) to the global error, which grows steadily: no sample may be worse than
// the error at the end (measured: equal within 2%; a broken extension gives > 1e-6).
struct DenseErrors {
  double worst_sample, at_end;
};
bool dense_output_consistent(const DenseErrors& e) { return e.worst_sample < 1.1 * e.at_end; }

// Errors against Kepler at the sample time plus `reference_shift_tu` (0 for the real test).
DenseErrors dense_output_errors(double reference_shift_tu) {
  KeplerElements el;
  el.a = 1.5;
  el.e = 0.3;
  el.i_rad = 0.7;
  const PointMass model;
  Acceleration f(model);
  IntegratorOptions options;
  options.tolerance = 1e-12;
  Dop853 integrator(f, test::state_from_elements({el}), options);
  FormationState out;
  const auto error = [&](double t) {
    const CartesianState exact = test::kepler_after(el, t + reference_shift_tu);
    return (out.r[0] - exact.r).norm() / el.a + (out.v[0] - exact.v).norm() / exact.v.norm();
  };
  DenseErrors e{0.0, 0.0};
  const double t_end = 3.0 * test::period_tu(el.a);
  for (double t = 0.0137; t < t_end; t += 0.0731) {  // 0.07 tu: several samples per step
    EXPECT_EQ(integrator.advance_to(t, out), RunStatus::ok);
    e.worst_sample = std::max(e.worst_sample, error(t));
  }
  EXPECT_EQ(integrator.advance_to(t_end, out), RunStatus::ok);
  e.at_end = error(t_end);
  return e;
}

TEST(Dop853DenseOutput, AsAccurateBetweenStepsAsAtSteps) {
  const DenseErrors e = dense_output_errors(0.0);
  std::printf("dense output: max error %.2e over 3 revolutions, %.2e at the end\n", e.worst_sample, e.at_end);
  EXPECT_TRUE(dense_output_consistent(e));
}

TEST(Dop853DenseOutput, FailingVariantRejectsSamplesAtShiftedTimes) {
  // Reference 1e-7 tu late for the samples only: as if the output were at the wrong time.
  DenseErrors e = dense_output_errors(1e-7);
  e.at_end = dense_output_errors(0.0).at_end;
  EXPECT_FALSE(dense_output_consistent(e));
}

// ---------------------------------------------------------------- time
bool time_is_exact(double t_tu, double expected_tu) {
  return std::abs(t_tu - expected_tu) <= 2.0 * std::abs(expected_tu) * 1.1e-16;
}

TEST(CompensatedTime, NoDriftOverAMillionSteps) {
  // 0.1 is not a binary fraction: a plain sum of 1e6 steps drifts by ~1e-6 tu.
  CompensatedTime t;
  for (int i = 0; i < 1000000; ++i) t.add(0.1);
  EXPECT_TRUE(time_is_exact(t.value(), 1e5));
}

TEST(CompensatedTime, FailingVariantRejectsAPlainSum) {
  double t = 0.0;
  for (int i = 0; i < 1000000; ++i) t += 0.1;
  EXPECT_FALSE(time_is_exact(t, 1e5));
}

}  // namespace
}  // namespace ff

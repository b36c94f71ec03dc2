// The paper's long experiments (label "long": ctest -L long): two satellites for 1e5 tu
// (2.6 years) under 36x36 + Sun + Moon at every inclination of the paper, and one thruster
// against two. The tandem holds: theta stays bounded around zero with the harmonic period within
// a few percent ("the differences in the period length are only a few percent", Fig. 4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "sim/diagnostics/run_statistics.hpp"
#include "sim/formation.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

struct LongRun {
  PairSummary pair{};
  double theta_max_abs = 0.0;
  RunStatus status = RunStatus::ok;
};

LongRun run_full_field(double i_deg, std::vector<bool> thrusters, double duration_tu) {
  SimulationSetup s;
  s.gravity.kind = GravityKind::harmonics;
  s.gravity.field_path = std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc";
  s.gravity.sun = s.gravity.moon = true;
  s.thrust.terms = {{1.0, 1e-6}};
  s.thrust.has_thruster = std::move(thrusters);
  FormationRecipe recipe;
  recipe.i_deg = i_deg;
  s.initial = build_formation(recipe);
  s.options.output_step_tu = 0.5;
  Simulation sim(s);
  RunStatistics stats(2, units::two_pi * std::pow(units::km_to_re(recipe.a_km), 1.5), s.thrust);
  LongRun run;
  for (long k = 0; k * 0.5 <= duration_tu; ++k) {
    run.status = sim.advance_to(k * 0.5);
    if (run.status != RunStatus::ok) break;
    const auto d = diagnose(sim.state());
    stats.add(d);
    run.theta_max_abs = std::max(run.theta_max_abs, std::abs(d.pairs[0].theta_rad));
  }
  run.pair = stats.summarize().front();
  return run;
}

class FullFieldTandem : public ::testing::TestWithParam<double> {};

TEST_P(FullFieldTandem, HoldsForTwoPointSixYears) {
  const auto r = run_full_field(GetParam(), {}, 1e5);
  const double deviation = r.pair.theta_period_tu / r.pair.theta_period_analytic_tu - 1.0;
  std::printf(
      "i = %g deg: theta period %.1f tu (analytic %.1f, %+.2f%%), amplitude %.4f rad, max |theta| %.4f, "
      "etilde %.5f..%.5f, distance %.1f..%.1f km\n",
      GetParam(), r.pair.theta_period_tu, r.pair.theta_period_analytic_tu, 100 * deviation, r.pair.theta_amplitude_rad,
      r.theta_max_abs, r.pair.etilde_min, r.pair.etilde_max, r.pair.distance_min_km, r.pair.distance_max_km);
  ASSERT_EQ(r.status, RunStatus::ok);
  EXPECT_LT(std::abs(deviation), 0.05);  // "a few percent"
  EXPECT_LT(r.theta_max_abs, 0.1);       // bounded: never more than ~5 etilde
  EXPECT_GT(r.pair.theta_upward_crossings, 100);
}

INSTANTIATE_TEST_SUITE_P(PaperInclinations, FullFieldTandem, ::testing::Values(10.0, 30.0, 50.0, 70.0, 90.0));

TEST(OneThruster, PeriodGrowsBySquareRootOfTwo) {
  const auto two = run_full_field(30.0, {}, 2e4);
  const auto one = run_full_field(30.0, {false, true}, 2e4);
  const double ratio = one.pair.theta_period_tu / two.pair.theta_period_tu;
  std::printf("one thruster: period %.1f tu, two thrusters %.1f tu, ratio %.4f (theory sqrt 2 = 1.4142)\n",
              one.pair.theta_period_tu, two.pair.theta_period_tu, ratio);
  EXPECT_NEAR(ratio, std::sqrt(2.0), 0.1);
}

}  // namespace
}  // namespace ff

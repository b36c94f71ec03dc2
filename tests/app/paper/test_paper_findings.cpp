// The paper's qualitative findings, checked on short runs (section 3.1 of Mikkola & Prioroc):
// theta stays bounded and oscillates around 0 with the harmonic period of the averaged theory;
// the harmonic prediction improves as its small parameters shrink; etilde stays nearly constant
// while each e_k varies; inclinations and nodes stay together.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/diagnostics/run_statistics.hpp"
#include "sim/formation.hpp"
#include "sim/kepler.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

struct TandemRun {
  PairSummary pair{};
  double e1_min = 1e9, e1_max = -1e9, theta_max_abs = 0.0;
  double inclination_gap_max = 0.0, node_gap_max = 0.0;  // rad
};

TandemRun run_tandem(GravityKind gravity, double e, double delta_a_km, double duration_tu) {
  SimulationSetup setup;
  setup.gravity.kind = gravity;
  setup.thrust.terms = {{1.0, 1e-6}};
  FormationRecipe recipe;
  recipe.e = e;
  recipe.delta_a_km = delta_a_km;
  setup.initial = build_formation(recipe);
  setup.options.tolerance = 1e-12;
  setup.options.output_step_tu = 0.5;
  Simulation sim(setup);
  const double window = units::two_pi * std::pow(units::km_to_re(recipe.a_km), 1.5);
  RunStatistics stats(2, window, setup.thrust);
  TandemRun run;
  for (int k = 0; k * 0.5 <= duration_tu; ++k) {
    EXPECT_EQ(sim.advance_to(k * 0.5), RunStatus::ok);
    const auto d = diagnose(sim.state());
    stats.add(d);
    run.e1_min = std::min(run.e1_min, d.satellites[0].e);
    run.e1_max = std::max(run.e1_max, d.satellites[0].e);
    run.theta_max_abs = std::max(run.theta_max_abs, std::abs(d.pairs[0].theta_rad));
    const auto el1 = state_to_elements({sim.state().r[0], sim.state().v[0]});
    const auto el2 = state_to_elements({sim.state().r[1], sim.state().v[1]});
    run.inclination_gap_max = std::max(run.inclination_gap_max, std::abs(el2.i_rad - el1.i_rad));
    run.node_gap_max = std::max(run.node_gap_max, std::abs(wrap_pi(el2.raan_rad - el1.raan_rad)));
  }
  run.pair = stats.summarize().front();
  return run;
}

double period_deviation(const TandemRun& r) {
  return std::abs(r.pair.theta_period_tu / r.pair.theta_period_analytic_tu - 1.0);
}

TEST(PaperFindings, TwoBodyThetaOscillatesWithTheHarmonicPeriod) {
  // The paper's set-up: e = 0.01 with omega differing by 180 deg (etilde = 0.02), delta_a = 1 km.
  const auto r = run_tandem(GravityKind::point, 0.01, 1.0, 3000.0);
  std::printf("two-body: theta period %.2f tu, analytic %.2f tu (%.2f%%), amplitude %.4f rad, mean %.2e rad\n",
              r.pair.theta_period_tu, r.pair.theta_period_analytic_tu, 100 * period_deviation(r),
              r.pair.theta_amplitude_rad, r.pair.theta_mean_rad);
  EXPECT_GE(r.pair.theta_upward_crossings, 3);
  // "A few percent" (the paper, Fig. 4): the theory drops O(etilde) and O(theta^2) terms.
  EXPECT_LT(period_deviation(r), 0.05);
  // Bounded around zero: the mean is much smaller than the swing, and theta never runs away.
  EXPECT_LT(std::abs(r.pair.theta_mean_rad), 0.1 * r.pair.theta_amplitude_rad);
  EXPECT_LT(r.theta_max_abs, 0.1);
}

TEST(PaperFindings, HarmonicPredictionImprovesAsSmallParametersShrink) {
  // etilde = 0.02 s and delta_a = s^2 km: the theta amplitude relative to etilde falls like s^1.5.
  double previous = 1.0;
  for (double s : {1.0, 0.5, 0.25}) {
    const double etilde = 0.02 * s;
    const double period_estimate = 712.0 * std::sqrt(s);
    const auto r = run_tandem(GravityKind::point, etilde / 2, s * s, 3.2 * period_estimate);
    const double deviation = period_deviation(r);
    std::printf("etilde %.4f, theta amplitude/etilde %.3f: period deviation %.3f%%\n", etilde,
                r.pair.theta_amplitude_rad / etilde, 100 * deviation);
    EXPECT_LT(deviation, previous);
    previous = deviation;
  }
  EXPECT_LT(previous, 0.02);
}

TEST(PaperFindings, DesignedToFailAWrongPeriodIsNotAccepted) {
  auto r = run_tandem(GravityKind::point, 0.01, 1.0, 3000.0);
  r.pair.theta_period_analytic_tu *= 1.2;  // a theory 20% off must be caught by the same check
  EXPECT_GE(period_deviation(r), 0.05);
}

TEST(PaperFindings, UnderJ2EtildeStaysNearlyConstantWhileEachEccentricityVaries) {
  const auto r = run_tandem(GravityKind::j2, 0.01, 1.0, 1500.0);
  const double etilde_spread = (r.pair.etilde_max - r.pair.etilde_min) / r.pair.etilde_mean;
  const double e1_spread = (r.e1_max - r.e1_min) / (0.5 * (r.e1_max + r.e1_min));
  std::printf("J2: etilde relative spread %.4f, e_1 relative spread %.4f; max |di| %.2e, max |dOmega| %.2e rad\n",
              etilde_spread, e1_spread, r.inclination_gap_max, r.node_gap_max);
  // J2's short-period terms move each e_k by ~J2/e ~ 10%; the difference vector moves far less.
  EXPECT_GT(e1_spread, 0.05);
  EXPECT_LT(etilde_spread, 0.25 * e1_spread);
  // Same precession rates keep the planes together: the out-of-plane separation they allow,
  // a (|di| + sin i |dOmega|), stays below 1% of the size of the relative orbit (the paper: the
  // motion perpendicular to the orbital plane is "only <= 1% of the size of the system").
  const double a_km = 7000.0;
  const double out_of_plane_km = a_km * (r.inclination_gap_max + std::sin(30.0 * units::deg) * r.node_gap_max);
  std::printf("out-of-plane bound %.3f km, relative orbit size %.1f km\n", out_of_plane_km, r.pair.distance_max_km);
  EXPECT_LT(out_of_plane_km, 0.01 * r.pair.distance_max_km);
}

}  // namespace
}  // namespace ff

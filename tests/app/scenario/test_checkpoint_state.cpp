// Exact checkpoints in process: a Simulation (and the run statistics) saved at a time T and
// loaded into a freshly built one continues bit for bit like the original, for both integrators,
// at many T (so that checkpoints fall at start-up, mid-grid, and, for three satellites under
// gauss_jackson8, around the DOP853 bridges of close passes). Plus the checks that a checkpoint
// of another formation, another method or truncated bytes is refused, and that the comparison
// used here rejects a state that differs in one bit.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>

#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/diagnostics/run_statistics.hpp"
#include "sim/simulation.hpp"
#include "sim/state_stream.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

// Every bit of two states agrees (memcmp: NaN payloads and signed zeros count).
bool same_bits(const FormationState& a, const FormationState& b) {
  if (a.size() != b.size() || std::memcmp(&a.t_tu, &b.t_tu, sizeof(double)) != 0) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::memcmp(a.r[k].data(), b.r[k].data(), 3 * sizeof(double)) != 0 ||
        std::memcmp(a.v[k].data(), b.v[k].data(), 3 * sizeof(double)) != 0)
      return false;
  return true;
}

SimulationSetup setup_of(const std::string& toml) {
  return simulation_setup(parse_scenario(toml, "test.toml", ".", FORMFLIGHT_ASSET_DIR));
}

std::string scenario_text(int satellites, const std::string& method) {
  return "title = \"checkpoint test\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\nthrusters = \"all\"\n"
         "[formation]\nsatellites = " +
         std::to_string(satellites) +
         "\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\ni_deg = 30.0\n[integrator]\nmethod = \"" + method +
         "\"\n[run]\nduration_tu = 100.0\n";
}

// Runs `setup` sampled every sample_tu up to end_tu; every `segment` samples the simulation is
// saved and a fresh one, loaded from the bytes, carries on (the original is dropped). Returns the
// final state; checks each segment's continuation against an uninterrupted reference.
void expect_resumed_runs_agree(const SimulationSetup& setup, double sample_tu, long long samples, long long segment) {
  Simulation reference(setup);
  auto resumed = std::make_unique<Simulation>(setup);
  long long loads = 0;
  for (long long k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) * sample_tu;
    ASSERT_EQ(reference.advance_to(t), RunStatus::ok);
    ASSERT_EQ(resumed->advance_to(t), RunStatus::ok);
    ASSERT_TRUE(same_bits(reference.state(), resumed->state())) << "t = " << t << " after " << loads << " loads";
    if (k % segment == segment - 1) {
      StateWriter out;
      resumed->save(out);
      resumed = std::make_unique<Simulation>(setup);
      StateReader in(out.bytes());
      resumed->load(in);
      EXPECT_EQ(in.remaining(), 0u);
      ++loads;
    }
  }
  EXPECT_EQ(reference.steps(), resumed->steps());
  EXPECT_EQ(reference.force_evaluations(), resumed->force_evaluations());
  EXPECT_GT(loads, 10);
}

TEST(CheckpointState, Dop853ContinuesBitForBit) {
  // 60 tu (about 10 revolutions) sampled every 0.5 tu, a checkpoint every 7 samples.
  expect_resumed_runs_agree(setup_of(scenario_text(2, "dop853")), 0.5, 120, 7);
}

TEST(CheckpointState, GaussJacksonContinuesBitForBit) {
  // Checkpoints every 3 samples: the first falls inside the start-up window.
  expect_resumed_runs_agree(setup_of(scenario_text(2, "gauss_jackson8")), 0.5, 120, 3);
}

TEST(CheckpointState, GaussJacksonWithBridgesContinuesBitForBit) {
  // Three satellites: close passes turn the thrust direction fast, the grid hands over to DOP853
  // (tests/sim/test_three_satellite_convergence.cpp); 1500 tu cover several passes.
  expect_resumed_runs_agree(setup_of(scenario_text(3, "gauss_jackson8")), 0.5, 3000, 97);
}

TEST(CheckpointState, StatisticsContinueBitForBit) {
  const SimulationSetup setup = setup_of(scenario_text(3, "dop853"));
  Simulation sim(setup);
  const double window_tu = units::two_pi * std::pow(diagnose(setup.initial).satellites[0].a, 1.5);
  RunStatistics reference(3, window_tu, setup.thrust);
  auto resumed = std::make_unique<RunStatistics>(3, window_tu, setup.thrust);
  for (int k = 0; k <= 400; ++k) {
    ASSERT_EQ(sim.advance_to(0.5 * k), RunStatus::ok);
    const SampleDiagnostics d = diagnose(sim.state());
    reference.add(d);
    resumed->add(d);
    if (k % 50 == 49) {
      StateWriter out;
      resumed->save(out);
      resumed = std::make_unique<RunStatistics>(3, window_tu, setup.thrust);
      StateReader in(out.bytes());
      resumed->load(in);
    }
  }
  const auto a = reference.summarize(), b = resumed->summarize();
  ASSERT_EQ(a.size(), b.size());
  // Field by field, each double by its bits (NaN where the theory does not apply equals itself).
  const auto same_bits = [](double x, double y) { return std::memcmp(&x, &y, sizeof(double)) == 0; };
  for (std::size_t j = 0; j < a.size(); ++j) {
    const PairSummary &p = a[j], &q = b[j];
    EXPECT_EQ(p.k, q.k);
    for (const auto member :
         {&PairSummary::theta_period_tu, &PairSummary::theta_period_analytic_tu, &PairSummary::theta_amplitude_rad,
          &PairSummary::theta_mean_rad, &PairSummary::theta_half_range_rad, &PairSummary::theta_period_predicted_tu,
          &PairSummary::theta_amplitude_predicted_rad, &PairSummary::etilde_mean, &PairSummary::etilde_min,
          &PairSummary::etilde_max, &PairSummary::distance_min_km, &PairSummary::distance_max_km,
          &PairSummary::a_mean_km}) {
      EXPECT_TRUE(same_bits(p.*member, q.*member)) << "pair " << j << ": " << p.*member << " against " << q.*member;
    }
    EXPECT_EQ(p.theta_period_analytic_valid, q.theta_period_analytic_valid);
    EXPECT_EQ(p.theta_period_analytic_reason, q.theta_period_analytic_reason);
    EXPECT_EQ(p.theta_prediction_valid, q.theta_prediction_valid);
    EXPECT_EQ(p.theta_prediction_reason, q.theta_prediction_reason);
    EXPECT_EQ(p.theta_upward_crossings, q.theta_upward_crossings) << "pair " << j;
  }
}

TEST(CheckpointState, RefusesOtherMethodFormationOrTruncatedBytes) {
  Simulation gj(setup_of(scenario_text(2, "gauss_jackson8")));
  ASSERT_EQ(gj.advance_to(10.0), RunStatus::ok);
  StateWriter out;
  gj.save(out);
  {
    Simulation dop(setup_of(scenario_text(2, "dop853")));
    StateReader in(out.bytes());
    EXPECT_THROW(dop.load(in), StateFormatError);
  }
  {
    Simulation three(setup_of(scenario_text(3, "gauss_jackson8")));
    StateReader in(out.bytes());
    EXPECT_THROW(three.load(in), StateFormatError);
  }
  {
    Simulation same(setup_of(scenario_text(2, "gauss_jackson8")));
    const std::string cut = out.bytes().substr(0, out.bytes().size() - 1);
    StateReader in(cut);
    EXPECT_THROW(same.load(in), StateFormatError);
  }
}

TEST(CheckpointState, ComparisonRejectsOneFlippedBit) {
  // Designed to fail: the check used above must see a one-ulp change of one component.
  Simulation sim(setup_of(scenario_text(2, "dop853")));
  ASSERT_EQ(sim.advance_to(5.0), RunStatus::ok);
  FormationState perturbed = sim.state();
  perturbed.v[1].y() = std::nextafter(perturbed.v[1].y(), 1.0);
  EXPECT_TRUE(same_bits(sim.state(), sim.state()));
  EXPECT_FALSE(same_bits(sim.state(), perturbed));
}

}  // namespace
}  // namespace ff

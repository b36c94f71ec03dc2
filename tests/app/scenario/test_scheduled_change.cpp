// Scheduled parameter changes (a thruster failing at a planned time): the integrator stops
// exactly at the time and restarts, so a run with the failure at T equals, bit for bit, a run to
// T followed by a fresh run without that thruster from the state at T.
#include <gtest/gtest.h>

#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/simulation.hpp"

namespace ff {
namespace {

SimulationSetup triangle_setup(const std::string& method) {
  const Scenario s =
      parse_scenario("title = \"t\"\n[formation]\nsatellites = 3\n[thrust]\nepsilon = 1e-6\n[integrator]\nmethod = \"" +
                         method + "\"\n[run]\nduration_tu = 400.0\nsample_tu = 10.0\n",
                     "t.toml", ".", FORMFLIGHT_ASSET_DIR);
  return simulation_setup(s);
}

TimedChange failure_at(double t_tu, std::size_t satellite) {
  TimedChange c;
  c.t_tu = t_tu;
  c.change.thrusters.push_back({satellite, false});
  return c;
}

FormationState run_with_failure(const std::string& method, double failure_tu, double end_tu) {
  SimulationSetup setup = triangle_setup(method);
  setup.schedule.push_back(failure_at(failure_tu, 1));
  Simulation sim(setup);
  // Samples every 10 tu, as `formflight run` takes them: the failure falls between two.
  for (double t = 10.0; t <= end_tu; t += 10.0) EXPECT_EQ(sim.advance_to(t), RunStatus::ok);
  return sim.state();
}

FormationState run_in_two_parts(const std::string& method, double failure_tu, double end_tu) {
  SimulationSetup setup = triangle_setup(method);
  Simulation before(setup);
  for (double t = 10.0; t < failure_tu; t += 10.0) EXPECT_EQ(before.advance_to(t), RunStatus::ok);
  EXPECT_EQ(before.advance_to(failure_tu), RunStatus::ok);
  SimulationSetup after_setup = setup;
  after_setup.initial = before.state();
  after_setup.thrust.has_thruster = {true, false, true};
  Simulation after(after_setup);
  for (double t = 10.0; t <= end_tu; t += 10.0) {
    if (t > failure_tu) EXPECT_EQ(after.advance_to(t), RunStatus::ok);
  }
  return after.state();
}

void expect_same_bits(const FormationState& a, const FormationState& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.t_tu, b.t_tu);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a.r[k], b.r[k]) << "satellite " << k;
    EXPECT_EQ(a.v[k], b.v[k]) << "satellite " << k;
  }
}

class ScheduledChangeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ScheduledChangeTest, FailureAtTEqualsARunToTThenAFreshRunWithoutTheThruster) {
  expect_same_bits(run_with_failure(GetParam(), 123.456, 300.0), run_in_two_parts(GetParam(), 123.456, 300.0));
}

TEST_P(ScheduledChangeTest, TheFailureTimeMatters) {
  // Designed to differ: the same failure a millisecond later is another trajectory (the check
  // above compares states that could differ).
  const FormationState a = run_with_failure(GetParam(), 123.456, 300.0);
  const FormationState b = run_in_two_parts(GetParam(), 123.456 + 1e-3 / 806.811064922699, 300.0);
  EXPECT_NE(a.r[1], b.r[1]);
}

INSTANTIATE_TEST_SUITE_P(Integrators, ScheduledChangeTest, ::testing::Values("dop853", "gauss_jackson8"));

TEST(ScheduledChange, ScenarioKeyAndItsErrors) {
  const auto parse = [](const std::string& schedule) {
    return parse_scenario("title = \"t\"\n[formation]\nsatellites = 3\n[run]\nduration_tu = 400.0\n" + schedule,
                          "s.toml", ".", FORMFLIGHT_ASSET_DIR);
  };
  const Scenario s = parse("[[schedule]]\nat_tu = 100.0\nthrusters_off = [2]\n");
  ASSERT_EQ(s.schedule.size(), 1u);
  EXPECT_EQ(s.schedule[0].t_tu, 100.0);
  ASSERT_EQ(s.schedule[0].change.thrusters.size(), 1u);
  EXPECT_EQ(s.schedule[0].change.thrusters[0].satellite, 1u);
  EXPECT_FALSE(s.schedule[0].change.thrusters[0].on);
  const auto error = [&](const std::string& schedule) {
    try {
      parse(schedule);
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("[[schedule]]\nat_tu = 500.0\nthrusters_off = [2]\n"),
            "s.toml:7:9: schedule.at_tu: must be inside the run, 0 < at_tu < 400, got 500");
  EXPECT_EQ(error("[[schedule]]\nat_tu = 100.0\nthrusters_off = [4]\n"),
            "s.toml:8:18: schedule.thrusters_off: must be in [1, 3], got 4");
  EXPECT_EQ(error("[[schedule]]\nat_tu = 100.0\n"),
            "s.toml:6:1: [schedule]: a [[schedule]] table needs thrusters_off or thrusters_on");
}

}  // namespace
}  // namespace ff

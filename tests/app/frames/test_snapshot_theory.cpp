// The theory line of the overlay (Snapshot::theory): the averaged theory's theta period of the pair
// (1, 2) for the parameters in force, with its validity flag. It equals predict_setup_theta for the
// start; it is recomputed after a parameter change, whether the overlay, a replay script or the
// scenario's schedule made it; where the theory does not apply it says why in a few words.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "app/frames/snapshot_producer.hpp"
#include "app/scenario/scenario_theory.hpp"
#include "sim/units.hpp"
#include "support/integrator_test_support.hpp"

namespace ff {
namespace {

constexpr double frame_tu = 0.5;
constexpr long long per_frame = 2, frames = 8;

// A tandem near 7000 km under J2 (etilde = 0.02, the perigees opposite), repulsive thrusters of
// 1e-6 g on both: a theta period of about 100 orbits, well inside the theory's range.
SimulationSetup tandem(double epsilon = 1e-6) {
  const double a = units::km_to_re(7000.0);
  SimulationSetup s;
  s.gravity.kind = GravityKind::j2;
  s.thrust.terms = {{1.0, epsilon}};
  s.initial =
      test::state_from_elements({{a, 0.01, 30.0 * units::deg, 0.0, 0.0, 0.0},
                                 {a + units::km_to_re(1.0), 0.01, 30.0 * units::deg, 0.0, units::pi, -units::pi}});
  s.options.output_step_tu = frame_tu / per_frame;
  return s;
}

std::vector<Snapshot> drain(SnapshotProducer& producer) {
  std::vector<Snapshot> out;
  while (auto s = producer.next()) out.push_back(std::move(*s));
  return out;
}

ParameterChange epsilon(double value) {
  ParameterChange c;
  c.thrust_terms = std::vector<PowerTerm>{{1.0, value}};
  return c;
}

TEST(SnapshotTheory, TheStartGivesThePredictionOfTheSetUp) {
  const SimulationSetup setup = tandem();
  const theory::ThetaPrediction expected = predict_setup_theta(setup);
  ASSERT_TRUE(expected.valid) << expected.reason;
  SnapshotProducer producer(setup, frame_tu, per_frame, frames);
  const std::vector<Snapshot> snapshots = drain(producer);
  ASSERT_FALSE(snapshots.empty());
  for (const Snapshot& s : snapshots) {
    EXPECT_TRUE(s.theory.valid);
    EXPECT_EQ(s.theory.theta_period_tu, expected.period_tu);  // the same computation, the same bits
    EXPECT_TRUE(s.theory.flag.empty());
  }
}

TEST(SnapshotTheory, ARaisedThrustShortensThePeriodFromTheChangeOn) {
  // The period scales as 1/sqrt(epsilon) (docs/THEORY.md): four times the thrust, half the period
  // to within the amplitude and J2 terms (a few per cent here).
  const long long change_index = 6;
  SnapshotProducer producer(tandem(), frame_tu, per_frame, frames, 8, {{change_index, epsilon(4e-6)}});
  const std::vector<Snapshot> snapshots = drain(producer);
  const double before = snapshots.front().theory.theta_period_tu;
  const double after = snapshots.back().theory.theta_period_tu;
  ASSERT_TRUE(snapshots.back().theory.valid) << snapshots.back().theory.flag;
  EXPECT_NEAR(after / before, 0.5, 0.05);
  for (const Snapshot& s : snapshots) {
    const double expected = s.t_tu < change_index * frame_tu / per_frame ? before : after;
    EXPECT_EQ(s.theory.theta_period_tu, expected) << "t = " << s.t_tu;
  }
}

TEST(SnapshotTheory, TheSchedulesChangesCountToo) {
  SimulationSetup setup = tandem();
  ParameterChange off;
  off.thrusters = {{0, false}, {1, false}};
  setup.schedule = {{1.0, off}};
  SnapshotProducer producer(setup, frame_tu, per_frame, frames);
  const std::vector<Snapshot> snapshots = drain(producer);
  EXPECT_TRUE(snapshots.front().theory.valid);
  EXPECT_FALSE(snapshots.back().theory.valid);
  EXPECT_EQ(snapshots.back().theory.flag, "no thruster");
}

TEST(SnapshotTheory, WhereTheTheoryDoesNotApplyTheFlagSaysWhy) {
  SimulationSetup three = tandem();
  three.initial = test::state_from_elements({{1.1, 0.001, 0.5, 0.0, 0.0, 0.0},
                                             {1.1, 0.0011, 0.5, 0.0, 0.3, -0.3 - 1e-4},
                                             {1.1, 0.0012, 0.5, 0.0, 0.6, -0.6 - 2e-4}});
  EXPECT_EQ(snapshot_theory(Simulation(three)).flag, "3 satellites");
  SimulationSetup circular = tandem();
  circular.initial = test::state_from_elements({{1.1, 0.0, 0.5, 0.0, 0.0, 0.0}, {1.1, 0.0, 0.5, 0.0, 0.0, 1e-4}});
  const SnapshotTheory flat = snapshot_theory(Simulation(circular));
  EXPECT_FALSE(flat.valid);
  EXPECT_EQ(flat.flag, "etilde < 1e-4");
  SimulationSetup none = tandem();
  none.thrust.terms.clear();
  EXPECT_EQ(snapshot_theory(Simulation(none)).flag, "no thruster");
}

TEST(SnapshotTheory, ControlAValidStartHasNoFlag) {
  // The control of the flag checks above: a start the theory accepts carries no flag, so those
  // checks see the input, not a constant.
  const SnapshotTheory valid = snapshot_theory(Simulation(tandem()));
  EXPECT_TRUE(valid.valid);
  EXPECT_NE(valid.flag, "etilde < 1e-4");
  EXPECT_TRUE(valid.flag.empty());
}

}  // namespace
}  // namespace ff

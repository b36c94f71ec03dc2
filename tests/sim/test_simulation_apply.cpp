// Simulation::apply, the simulation side of the overlay's controls: a change at t continues the run
// bit for bit as a Simulation built with the new parameters from the state at t would (the
// integrators' restart contract: restart continues exactly like a fresh start), for every method;
// bad changes are refused before anything changes; check_change and describe.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sim/simulation.hpp"
#include "sim/units.hpp"
#include "support/integrator_test_support.hpp"

namespace ff {
namespace {

// Two satellites near a = 7000 km with the paper's constant repulsive thrust (1e-6) under J2: the
// default scenario's forces, and the gravity field file of the assets for the harmonics case.
SimulationSetup tandem_setup(const std::string& method) {
  const double a = units::km_to_re(7000.0);
  SimulationSetup s;
  s.gravity.kind = GravityKind::j2;
  s.gravity.field_path = std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc";
  s.gravity.degree = s.gravity.order = 8;
  s.thrust.terms = {{1.0, 1e-6}};
  s.initial =
      test::state_from_elements({{a, 0.01, 30.0 * units::deg, 0.0, 0.0, 0.0},
                                 {a + units::km_to_re(1.0), 0.01, 30.0 * units::deg, 0.0, units::pi, -units::pi}});
  s.method = method;
  s.options.output_step_tu = 0.5;
  return s;
}

// The change of the tests, and the same parameters written out by hand for the reference run.
ParameterChange tripled_thrust_one_thruster_point_mass() {
  ParameterChange c;
  c.thrust_terms = std::vector<PowerTerm>{{1.0, 3e-6}};
  c.thrusters = {{1, false}};
  c.gravity = GravityKind::point;
  return c;
}

SimulationSetup with_new_parameters(SimulationSetup s, const FormationState& from) {
  s.thrust.terms = {{1.0, 3e-6}};
  s.thrust.has_thruster = {true, false};
  s.gravity.kind = GravityKind::point;
  s.initial = from;
  return s;
}

constexpr double t_change = 10.3, t_end = 40.0;

class ApplyContract : public ::testing::TestWithParam<std::string> {};

TEST_P(ApplyContract, AChangeAtTContinuesAsAFreshRunWithTheNewParameters) {
  Simulation changed(tandem_setup(GetParam()));
  ASSERT_EQ(changed.advance_to(t_change), RunStatus::ok);
  const FormationState at_change = changed.state();
  changed.apply(tripled_thrust_one_thruster_point_mass());
  EXPECT_EQ(changed.thrust().terms[0].coefficient, 3e-6);
  EXPECT_EQ(changed.thrust().has_thruster, (std::vector<bool>{true, false}));
  EXPECT_EQ(changed.gravity().kind, GravityKind::point);
  ASSERT_EQ(changed.advance_to(t_end), RunStatus::ok);

  Simulation fresh(with_new_parameters(tandem_setup(GetParam()), at_change));
  ASSERT_EQ(fresh.advance_to(t_end), RunStatus::ok);
  // Bitwise: restart(s) continues exactly like a fresh start from s (integrator.hpp), the forces
  // are rebuilt from the same descriptions, and nothing else carries over.
  EXPECT_TRUE(test::bitwise_equal(changed.state(), fresh.state()));

  // Designed to fail: the same comparison sees a run that kept the old parameters, and a state
  // one ulp away.
  Simulation unchanged(tandem_setup(GetParam()));
  ASSERT_EQ(unchanged.advance_to(t_change), RunStatus::ok);
  ASSERT_EQ(unchanged.advance_to(t_end), RunStatus::ok);
  EXPECT_FALSE(test::bitwise_equal(changed.state(), unchanged.state()));
  FormationState ulp = fresh.state();
  ulp.r[1].x() = std::nextafter(ulp.r[1].x(), 2.0);
  EXPECT_FALSE(test::bitwise_equal(changed.state(), ulp));
  // The change is physical, not roundoff: 2e-6 more repulsion over ~30 tu changes the
  // separation by of order 0.5 a t^2 ~ 1e-3 R_E (1.4 km measured), far above 1e-6 R_E (6 m).
  const double separation_change = std::fabs((changed.state().r[1] - changed.state().r[0]).norm() -
                                             (unchanged.state().r[1] - unchanged.state().r[0]).norm());
  std::printf("%s: change in separation at t = 40 tu from the change: %.3g km\n", GetParam().c_str(),
              units::re_to_km(separation_change));
  EXPECT_GT(separation_change, 1e-6);
}

TEST_P(ApplyContract, AnEmptyChangeDoesNotRestart) {
  Simulation a(tandem_setup(GetParam())), b(tandem_setup(GetParam()));
  ASSERT_EQ(a.advance_to(t_change), RunStatus::ok);
  a.apply(ParameterChange{});
  ASSERT_EQ(a.advance_to(t_end), RunStatus::ok);
  ASSERT_EQ(b.advance_to(t_change), RunStatus::ok);
  ASSERT_EQ(b.advance_to(t_end), RunStatus::ok);
  EXPECT_TRUE(test::bitwise_equal(a.state(), b.state()));
  EXPECT_EQ(a.steps(), b.steps());
}

INSTANTIATE_TEST_SUITE_P(AllMethods, ApplyContract, ::testing::ValuesIn(integrator_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(ParameterChange, SwitchingToHarmonicsContinuesAsAFreshHarmonicsRun) {
  Simulation changed(tandem_setup("dop853"));
  ASSERT_EQ(changed.advance_to(t_change), RunStatus::ok);
  const FormationState at_change = changed.state();
  ParameterChange c;
  c.gravity = GravityKind::harmonics;
  changed.apply(c);
  ASSERT_EQ(changed.advance_to(20.0), RunStatus::ok);
  SimulationSetup s = tandem_setup("dop853");
  s.gravity.kind = GravityKind::harmonics;
  s.initial = at_change;
  Simulation fresh(s);
  ASSERT_EQ(fresh.advance_to(20.0), RunStatus::ok);
  EXPECT_TRUE(test::bitwise_equal(changed.state(), fresh.state()));
}

TEST(ParameterChange, BadChangesAreRefusedBeforeAnythingChanges) {
  Simulation sim(tandem_setup("dop853")), reference(tandem_setup("dop853"));
  ASSERT_EQ(sim.advance_to(t_change), RunStatus::ok);
  ParameterChange zero_power;
  zero_power.thrust_terms = std::vector<PowerTerm>{{0.0, 1e-6}};
  ParameterChange twice;
  twice.thrust_terms = std::vector<PowerTerm>{{1.0, 1e-6}, {1.0, 2e-6}};
  ParameterChange not_finite;
  not_finite.thrust_terms = std::vector<PowerTerm>{{1.0, NAN}};
  ParameterChange no_such_satellite;
  no_such_satellite.thrusters = {{2, false}};
  ParameterChange power_two;  // the default mean_direction coupling takes the power-1 law only
  power_two.thrust_terms = std::vector<PowerTerm>{{2.0, 1e-6}};
  for (const ParameterChange& bad : {zero_power, twice, not_finite, no_such_satellite, power_two})
    EXPECT_THROW(sim.apply(bad), std::invalid_argument) << describe(bad);
  EXPECT_EQ(sim.thrust().terms.size(), 1u);
  EXPECT_TRUE(sim.thrust().has_thruster.empty());
  ASSERT_EQ(sim.advance_to(t_end), RunStatus::ok);
  ASSERT_EQ(reference.advance_to(t_change), RunStatus::ok);
  ASSERT_EQ(reference.advance_to(t_end), RunStatus::ok);
  EXPECT_TRUE(test::bitwise_equal(sim.state(), reference.state()));  // not even restarted

  // Harmonics needs the set-up's field file.
  SimulationSetup no_field = tandem_setup("dop853");
  no_field.gravity.field_path.clear();
  Simulation without(no_field);
  ParameterChange harmonics;
  harmonics.gravity = GravityKind::harmonics;
  try {
    without.apply(harmonics);
    ADD_FAILURE() << "harmonics without a field file was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("field file"), std::string::npos) << e.what();
  }
  EXPECT_EQ(without.gravity().kind, GravityKind::j2);
}

TEST(ParameterChange, CheckAndDescribe) {
  ParameterChange c = tripled_thrust_one_thruster_point_mass();
  const GravityConfig no_field;
  ThrustConfig pairwise;
  pairwise.coupling = ThrustCoupling::pairwise;
  EXPECT_NO_THROW(check_change(c, no_field, pairwise, 2));
  EXPECT_THROW(check_change(c, no_field, pairwise, 1), std::invalid_argument);  // satellite 2 of 1
  ParameterChange power_two;
  power_two.thrust_terms = std::vector<PowerTerm>{{2.0, 1e-6}};
  EXPECT_NO_THROW(check_change(power_two, no_field, pairwise, 2));
  EXPECT_THROW(check_change(power_two, no_field, ThrustConfig{}, 2), std::invalid_argument);  // mean_direction
  EXPECT_EQ(describe(c), "thrust 3e-06 Delta^1; satellite 2 thruster off; gravity point");
  EXPECT_EQ(describe(ParameterChange{}), "no change");
  ParameterChange off;
  off.thrust_terms = std::vector<PowerTerm>{};
  EXPECT_EQ(describe(off), "no thrust");
  // Shortest round-trip decimals: the logged number reads back as the same double.
  ParameterChange odd;
  odd.thrust_terms = std::vector<PowerTerm>{{-1.5, 0.1 + 0.2}, {2.0, 1e-7}};
  EXPECT_EQ(describe(odd), "thrust 0.30000000000000004 Delta^-1.5 + 1e-07 Delta^2");

  // apply_change expands "every satellite" before switching one off.
  GravityConfig g;
  ThrustConfig t;
  apply_change(c, g, t, 3);
  EXPECT_EQ(t.has_thruster, (std::vector<bool>{true, false, true}));
  EXPECT_EQ(g.kind, GravityKind::point);
}

}  // namespace
}  // namespace ff

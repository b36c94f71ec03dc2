// Hard regimes, outside the paper's: strong attraction, impacts, near collisions, escape, large
// epsilon, three and six satellites with close passes. In each, the default integrator (whatever
// default_integrator chooses) must agree with dop853 at the tolerance 1e-13 on the event (type,
// satellites, time) and on the final state, within tolerances stated per case with their reasons.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

struct Outcome {
  RunStatus status = RunStatus::ok;
  Event event;
  FormationState final_state;
  std::string method;
};

// Samples every 0.5 tu like `run` until the end or an event.
Outcome run(const std::string& toml, const std::string& method, double tolerance) {
  Scenario scenario = parse_scenario(toml, "hard.toml", ".", FORMFLIGHT_ASSET_DIR);
  scenario.integrator.method = method;
  scenario.integrator.tolerance = tolerance;
  Simulation sim(simulation_setup(scenario));
  Outcome out;
  out.method = std::string(sim.integrator_name());
  for (long long k = 0; out.status == RunStatus::ok; ++k) {
    const double t = std::min(0.5 * static_cast<double>(k), scenario.run.duration_tu);
    out.status = sim.advance_to(t);
    if (t >= scenario.run.duration_tu) break;
  }
  if (sim.event() != nullptr) out.event = sim.event()->event;
  out.final_state = sim.state();
  return out;
}

double largest_position_difference_km(const FormationState& a, const FormationState& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, (a.r[k] - b.r[k]).norm());
  return d * units::earth_radius_km;
}

struct HardCase {
  const char* name;
  const char* toml;
  const char* default_method;  // what default_integrator must choose
  RunStatus status;
  double event_time_tolerance_tu;  // with its reason in the case's comment
  double final_position_tolerance_km;
};

// The shared check, used by the cases and by the designed-to-fail variant.
testing::AssertionResult agrees(const Outcome& a, const Outcome& reference, const HardCase& c) {
  if (a.status != reference.status) return testing::AssertionFailure() << "status differs";
  if (a.event.satellite != reference.event.satellite || a.event.other != reference.event.other)
    return testing::AssertionFailure() << "other satellites";
  const double dt = std::abs(a.final_state.t_tu - reference.final_state.t_tu);
  if (dt > c.event_time_tolerance_tu) return testing::AssertionFailure() << "end time differs by " << dt << " tu";
  const double dr = largest_position_difference_km(a.final_state, reference.final_state);
  if (dr > c.final_position_tolerance_km)
    return testing::AssertionFailure() << "final state differs by " << dr << " km";
  return testing::AssertionSuccess() << "dt " << dt << " tu, dr " << dr << " km";
}

const HardCase kCases[] = {
    // Strong attraction (R12 = 1e-5 / Delta, the third case): the satellites fall together and
    // pass within 0.34 km, where satellite 1's osculating orbit turns hyperbolic. Measured spread of
    // the event time over dop853 and gauss_jackson8 at 1e-10..1e-13: 2e-7 tu, from the close pass
    // amplifying the local errors; 1e-6 tu leaves a factor 5. The states at the event differ by
    // 1.6 m (measured) for the same reason; 10 m.
    {"StrongAttraction",
     "title = \"a\"\n[model]\ngravity = \"point\"\n[thrust]\nterms = [[-1, 1e-5]]\n"
     "[run]\nduration_tu = 100\n",
     "dop853", RunStatus::hyperbolic, 1e-6, 1e-2},
    // Large epsilon (1e-2, the first case): an impact after 4 tu of smooth motion. Event
    // location 1e-11 tu plus integration error; 1e-9 tu is the contract.
    {"LargeEpsilonImpact", "title = \"b\"\n[thrust]\nepsilon = 1e-2\n[run]\nduration_tu = 50\n", "dop853",
     RunStatus::impact, 1e-9, 1e-6},
    // A near collision: the paper's tandem crosses 100 km after a smooth approach; the event time
    // is as accurate as the integration (1e-12 relative over a few revolutions) and its location.
    // gauss_jackson8 and dop853 differ by 3.4 mm there (measured: the global error of 1e-12); 1 cm.
    {"NearCollision", "title = \"c\"\n[run]\nduration_tu = 3000\nmin_separation_km = 100\n", "gauss_jackson8",
     RunStatus::collision, 1e-8, 1e-5},
    // Escape: a strong repulsive constant thrust (0.2 g) drives the pair apart until one orbit opens.
    {"Escape", "title = \"d\"\n[thrust]\nepsilon = 0.2\n[run]\nduration_tu = 50\n", "dop853", RunStatus::hyperbolic,
     1e-9, 1e-6},
    // Large epsilon without an event (1e-4, below the strong-coupling threshold 1e-3): gauss_jackson8
    // stays the default and must match dop853 to the 1e-12 tolerance's global error after 300 tu
    // (50 revolutions; measured below 1e-6 km).
    {"LargeEpsilonNoEvent", "title = \"e\"\n[thrust]\nepsilon = 1e-4\n[run]\nduration_tu = 300\n", "gauss_jackson8",
     RunStatus::ok, 0.0, 1e-4},
    // Three satellites (the paper's triangle) over 2000 tu, with passes closer than 10 km: dop853 is
    // the default; the close passes amplify the difference between tolerances 1e-12 and 1e-13.
    {"ThreeSatellitesClosePasses",
     "title = \"f\"\n[formation]\nsatellites = 3\n[run]\nduration_tu = 2000\nmin_separation_km = 0\n", "dop853",
     RunStatus::ok, 0.0, 1e-2},
    // Six satellites (the paper's cluster) over 300 tu, before its first pass within 0.1 km at 357 tu.
    {"SixSatellitesClosePasses", "title = \"g\"\n[formation]\nsatellites = 6\n[run]\nduration_tu = 300\n", "dop853",
     RunStatus::ok, 0.0, 1e-2},
};

class HardRegime : public testing::TestWithParam<HardCase> {};

TEST_P(HardRegime, DefaultIntegratorAgreesWithTightDop853) {
  const HardCase& c = GetParam();
  const Outcome chosen = run(c.toml, "", 1e-12);
  const Outcome reference = run(c.toml, "dop853", 1e-13);
  EXPECT_EQ(chosen.method, c.default_method);
  EXPECT_EQ(reference.status, c.status) << to_string(reference.status);
  EXPECT_TRUE(agrees(chosen, reference, c));
}

INSTANTIATE_TEST_SUITE_P(Cases, HardRegime, testing::ValuesIn(kCases),
                         [](const testing::TestParamInfo<HardCase>& info) { return std::string(info.param.name); });

// Designed to fail: the same check must reject a reference whose start is moved by 1 m.
TEST(HardRegimeCheck, FailingVariantRejectsAMovedStart) {
  const HardCase& c = kCases[1];
  const Outcome chosen = run(c.toml, "", 1e-12);
  std::string moved = c.toml;
  moved.insert(moved.find("[run]"), "[formation]\na_km = 7000.001\n");
  EXPECT_FALSE(agrees(chosen, run(moved, "dop853", 1e-13), c));
}

}  // namespace
}  // namespace ff

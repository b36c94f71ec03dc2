// Events located in time (sim/integrators/event_locator.hpp) against independent references: the impact
// time of a Kepler ellipse that dips below the surface (Kepler's equation), the time two circular
// orbits come within a distance (closed form, and the analytic two-body motion for a pass that
// dips below the distance within a single step), and escape in a uniform field (the conserved
// energy). Both integrators, with the outputs' contract: requests before the event are ok, those
// at or after it return the event's state at the event's time.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "sim/force_model.hpp"
#include "sim/gravity/point_mass.hpp"
#include "sim/integrators/event_locator.hpp"
#include "sim/simulation.hpp"
#include "support/integrator_test_support.hpp"

namespace ff::test {
namespace {

// The contract: events located to 1e-9 tu or better. The integrators' own error at the
// tolerance 1e-12 over these few revolutions moves the crossings by well under 1e-10 tu.
constexpr double kEventTimeTolerance_tu = 1e-9;

bool time_within(double t_tu, double reference_tu) { return std::abs(t_tu - reference_tu) <= kEventTimeTolerance_tu; }

SimulationSetup point_mass_setup(const FormationState& initial, const std::string& method, double min_separation) {
  SimulationSetup setup;
  setup.gravity.kind = GravityKind::point;
  setup.initial = initial;
  setup.method = method;
  setup.options.tolerance = 1e-12;
  setup.options.output_step_tu = 0.5;
  setup.events.min_separation = min_separation;
  return setup;
}

// Samples every 0.5 tu until the run stops; checks the sampling contract on the way.
void run_to_event(Simulation& sim, double until_tu) {
  for (int k = 1; 0.5 * k <= until_tu; ++k) {
    const double t = 0.5 * k;
    if (sim.advance_to(t) != RunStatus::ok) {
      ASSERT_NE(sim.event(), nullptr);
      EXPECT_LE(sim.state().t_tu, t);
      EXPECT_GT(sim.state().t_tu, t - 0.5);  // the previous sample was before the event
      EXPECT_EQ(sim.state().t_tu, sim.event()->event.t_tu);
      return;
    }
    EXPECT_EQ(sim.state().t_tu, t);
  }
}

class EventLocation : public testing::TestWithParam<std::string> {};

// a = 1.5, e = 0.5: perigee at 0.75 R_E. From apocentre (M = pi) inbound, r = a (1 - e cos E) = 1
// at cos E = (1 - 1/a) / e, E in (pi, 2 pi); Kepler's equation gives the time.
constexpr KeplerElements kDippingOrbit{1.5, 0.5, 0.3, 0.2, 0.1, std::numbers::pi};

double analytic_impact_tu() {
  const KeplerElements& el = kDippingOrbit;
  const double e_anomaly = 2.0 * std::numbers::pi - std::acos((1.0 - 1.0 / el.a) / el.e);
  const double m = e_anomaly - el.e * std::sin(e_anomaly);
  return (m - el.mean_anomaly_rad) * std::sqrt(el.a * el.a * el.a);
}

TEST_P(EventLocation, ImpactAtTheKeplerTimeNamingTheSatellite) {
  const FormationState initial = state_from_elements({{1.8, 0.01, 0.5, 0.0, 0.0, 0.0}, kDippingOrbit});
  Simulation sim(point_mass_setup(initial, GetParam(), 0.0));
  run_to_event(sim, 20.0);
  ASSERT_EQ(sim.status(), RunStatus::impact);
  const Event& e = sim.event()->event;
  EXPECT_EQ(e.satellite, 1);
  EXPECT_TRUE(time_within(e.t_tu, analytic_impact_tu())) << e.t_tu - analytic_impact_tu();
  // The state is the last one above the surface, within the time tolerance of it.
  const double r = sim.state().r[1].norm();
  EXPECT_GE(r, 1.0);
  EXPECT_LT(r - 1.0, 1e-9);
  // Later requests keep the event's state.
  EXPECT_EQ(sim.advance_to(30.0), RunStatus::impact);
  EXPECT_EQ(sim.state().t_tu, e.t_tu);
}

TEST_P(EventLocation, FailingVariantRejectsAPerturbedImpactTime) {
  const FormationState initial = state_from_elements({kDippingOrbit});
  Simulation sim(point_mass_setup(initial, GetParam(), 0.0));
  run_to_event(sim, 20.0);
  ASSERT_EQ(sim.status(), RunStatus::impact);
  EXPECT_FALSE(time_within(sim.event()->event.t_tu, analytic_impact_tu() + 1e-8));
}

// Two circular orbits of radius r, one equatorial, one inclined by i, both at the ascending node
// at t = T: |r_1 - r_2| = 2 r sin(i/2) |sin(n (t - T))| (they meet again at each node).
constexpr double kRadius = 1.2, kInclination = 1.0, kMeetTu = 2.0;  // before the meeting half a period later
constexpr double kSeparation = 1.0 / units::earth_radius_km;        // 1 km

FormationState crossing_orbits(double phase_offset_rad) {
  const double n = std::pow(kRadius, -1.5);
  return state_from_elements({{kRadius, 0.0, 0.0, 0.0, 0.0, -n * kMeetTu},
                              {kRadius, 0.0, kInclination, 0.0, 0.0, -n * kMeetTu + phase_offset_rad}});
}

TEST_P(EventLocation, CollisionAtTheClosedFormTimeWithBothSatellitesAndTheDistance) {
  Simulation sim(point_mass_setup(crossing_orbits(0.0), GetParam(), kSeparation));
  run_to_event(sim, 20.0);
  ASSERT_EQ(sim.status(), RunStatus::collision);
  const Event& e = sim.event()->event;
  EXPECT_EQ(e.satellite, 0);
  EXPECT_EQ(e.other, 1);
  const double n = std::pow(kRadius, -1.5);
  const double reference = kMeetTu - std::asin(kSeparation / (2.0 * kRadius * std::sin(kInclination / 2.0))) / n;
  EXPECT_TRUE(time_within(e.t_tu, reference)) << e.t_tu - reference;
  EXPECT_NEAR(e.distance, kSeparation, 1e-12);          // 6 micrometres: the time tolerance times the closing speed
  EXPECT_FALSE(time_within(e.t_tu, reference + 1e-8));  // designed to fail: a perturbed reference
}

// A pass that misses by 0.8 km: with 1 km it dips below the separation and back within one step
// (about 4e-4 tu below it, steps of some 0.05 tu); with 0.7 km it is no event.
TEST_P(EventLocation, GrazingPassInsideOneStepIsFound) {
  const double n = std::pow(kRadius, -1.5);
  // Offset along the orbit: the miss distance at the node is about r * offset (0.8 km).
  const double offset = 0.8 / units::earth_radius_km / kRadius;
  const FormationState initial = crossing_orbits(offset);
  // The reference from the analytic two-body motion: the first time the distance reaches 1 km,
  // by bisection between 1 tu before the meeting and the closest approach near it.
  const auto analytic_distance = [&](double t) {
    const KeplerElements a{kRadius, 0.0, 0.0, 0.0, 0.0, -n * kMeetTu};
    const KeplerElements b{kRadius, 0.0, kInclination, 0.0, 0.0, -n * kMeetTu + offset};
    return (kepler_after(a, t).r - kepler_after(b, t).r).norm();
  };
  double lo = kMeetTu - 1.0,
         hi = kMeetTu;  // the distance falls over [T - 1, T]  // the closest approach is within 1e-3 tu of kMeetTu
  for (double t = kMeetTu - 0.01; t < kMeetTu + 0.01; t += 1e-6)
    if (analytic_distance(t) < analytic_distance(hi)) hi = t;
  ASSERT_LT(analytic_distance(hi), kSeparation);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (analytic_distance(mid) > kSeparation ? lo : hi) = mid;
  }
  Simulation sim(point_mass_setup(initial, GetParam(), kSeparation));
  run_to_event(sim, 20.0);
  ASSERT_EQ(sim.status(), RunStatus::collision);
  EXPECT_TRUE(time_within(sim.event()->event.t_tu, lo)) << sim.event()->event.t_tu - lo;

  Simulation clear(point_mass_setup(initial, GetParam(), 0.7 / units::earth_radius_km));
  EXPECT_EQ(clear.advance_to(20.0), RunStatus::ok);
}

// A uniform field F along y (the direction of motion at the start, from pericentre on x) on top
// of the point mass: E = v^2/2 - 1/r - F.r is conserved, so the Kepler energy v^2/2 - 1/r = E + F.r
// crosses zero where F.r = -E. At the event the residual |E + F.r| must be below what 1e-9 tu of
// motion changes it by (|F.v| 1e-9), plus the integration's own error in E (twice its value at
// the last sample before the event: it grows as the orbit opens, most for gauss_jackson8, whose
// fixed step was set by the first pericentre).
class UniformField final : public ForceModel {
 public:
  explicit UniformField(double f) : f_(f) {}
  std::string_view name() const override { return "uniform"; }
  std::string description() const override { return "uniform field along y"; }
  void add_acceleration(double, std::span<const Vec3> r, std::span<Vec3> a) const override {
    for (std::size_t k = 0; k < r.size(); ++k) a[k].y() += f_;
  }

 private:
  double f_;
};

TEST_P(EventLocation, EscapeWhereTheConservedEnergySaysSo) {
  constexpr double kField = 0.35;
  ForceSum forces;
  forces.add(std::make_unique<PointMass>());
  forces.add(std::make_unique<UniformField>(kField));
  Acceleration f(forces);
  const FormationState initial = state_from_elements({{1.3, 0.05, 0.4, 0.0, 0.0, 0.0}});
  const double energy = 0.5 * initial.v[0].squaredNorm() - 1.0 / initial.r[0].norm() - kField * initial.r[0].y();
  IntegratorOptions options;
  options.output_step_tu = 0.5;
  auto integrator = make_integrator(GetParam(), f, initial, options);
  const EventLocator locator(EventSettings{});
  integrator->set_event_locator(&locator);
  const auto conserved = [&](const FormationState& s) {
    return 0.5 * s.v[0].squaredNorm() - 1.0 / s.r[0].norm() - kField * s.r[0].y();
  };
  FormationState out, before;
  RunStatus status = RunStatus::ok;
  double drift = 0.0;  // the integration's own error in E at the last sample before the event
  for (int k = 1; k <= 400 && status == RunStatus::ok; ++k) {
    status = integrator->advance_to(0.5 * k, out);
    if (status == RunStatus::ok) {
      drift = std::abs(conserved(out) - energy);
      before = out;
    }
  }
  ASSERT_EQ(status, RunStatus::hyperbolic) << out.t_tu << " " << out.r[0].norm();
  ASSERT_NE(integrator->event(), nullptr);
  const double residual = std::abs(energy + kField * out.r[0].y());
  const double allowed = std::abs(kField * out.v[0].y()) * kEventTimeTolerance_tu + 2.0 * drift;
  EXPECT_LE(residual, allowed);
  // Designed to fail: the same check on the last sample before the event.
  EXPECT_GT(std::abs(energy + kField * before.r[0].y()), allowed);
  EXPECT_GT(0.5 * out.v[0].squaredNorm(), 1.0 / out.r[0].norm() - 1e-9);  // at the zero of the Kepler energy
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, EventLocation, testing::Values("dop853", "gauss_jackson8"));

TEST(EventLocationStart, SatellitesThatStartTogetherCollideAtOnce) {
  FormationState initial = state_from_elements({{1.1, 0.0, 0.0, 0.0, 0.0, 0.0}, {1.1, 0.0, 0.0, 0.0, 0.0, 0.0}});
  Simulation sim(point_mass_setup(initial, "", kSeparation));
  EXPECT_EQ(sim.status(), RunStatus::collision);
  EXPECT_EQ(sim.advance_to(1.0), RunStatus::collision);
  EXPECT_EQ(sim.state().t_tu, 0.0);
  EXPECT_EQ(sim.event()->event.distance, 0.0);
  // Designed to fail: without a minimum separation the same start is no event.
  Simulation unchecked(point_mass_setup(initial, "", 0.0));
  EXPECT_EQ(unchecked.status(), RunStatus::ok);
}

}  // namespace
}  // namespace ff::test

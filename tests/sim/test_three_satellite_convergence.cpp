// Convergence on the paper's three-satellite case (36x36 + Sun + Moon, mean-direction thrust).
// Satellites 1 and 3 pass within about a kilometre near t = 4260 tu; there the direction of the
// thrust turns around within seconds (the relative speed is ~0.15 km/s). An error estimator that
// misses this converges to a wrong trajectory; ours must converge as the tolerance tightens.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/diagnostics/relative_motion.hpp"
#include "sim/formation.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

constexpr double kEndTu = 4400.0;  // past the close approach

SimulationSetup triangle_setup(const std::string& method, double tolerance) {
  SimulationSetup s;
  s.gravity.kind = GravityKind::harmonics;
  s.gravity.field_path = std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc";
  s.gravity.degree = s.gravity.order = 36;
  s.gravity.sun = s.gravity.moon = true;
  s.thrust.terms = {{1.0, 1e-6}};
  s.thrust.coupling = ThrustCoupling::mean_direction;
  FormationRecipe recipe;
  recipe.satellites = 3;
  s.initial = build_formation(recipe);
  s.method = method;
  s.options.tolerance = tolerance;
  s.options.output_step_tu = 0.5;
  return s;
}

struct Outcome {
  std::vector<Vec3> hill_km;  // satellites 2 and 3 in satellite 1's Hill frame at the end
  double min_distance_13_km = 1e9;
  std::uint64_t evaluations = 0;
};

Outcome run_triangle(const std::string& method, double tolerance) {
  Simulation sim(triangle_setup(method, tolerance));
  Outcome o;
  for (int k = 1; k * 0.05 <= kEndTu; ++k) {
    EXPECT_EQ(sim.advance_to(k * 0.05), RunStatus::ok);
    if (k * 0.05 > 4200.0 && k * 0.05 < 4320.0)
      o.min_distance_13_km =
          std::min(o.min_distance_13_km, units::re_to_km((sim.state().r[2] - sim.state().r[0]).norm()));
  }
  for (std::size_t j = 1; j < 3; ++j)
    o.hill_km.push_back(units::re_to_km(1.0) * hill_position(sim.state(), 0, sim.state().r[0], j));
  o.evaluations = sim.force_evaluations();
  return o;
}

double difference_km(const Outcome& a, const Outcome& b) {
  double d = 0.0;
  for (std::size_t j = 0; j < a.hill_km.size(); ++j) d = std::max(d, (a.hill_km[j] - b.hill_km[j]).norm());
  return d;
}

TEST(ThreeSatelliteConvergence, ErrorsShrinkAsTheToleranceTightens) {
  const Outcome reference = run_triangle("dop853", 1e-14);
  std::printf("closest approach of satellites 1 and 3 (sampled every 0.05 tu): %.3f km\n",
              reference.min_distance_13_km);
  EXPECT_LT(reference.min_distance_13_km, 2.0);
  // The motion is chaotic (each close pass amplifies earlier errors, ~x2 every 20 tu), so the
  // error at the end is proportional to the integrator's local error level. dop853, the default
  // for three or more satellites, must converge to the metre; gauss_jackson8 must converge too,
  // down to what its accuracy floor (~1e-12 relative per revolution) allows after amplification.
  const struct {
    const char* method;
    double final_bound_km;
  } cases[] = {{"dop853", 1e-3}, {"gauss_jackson8", 1.0}};
  for (const auto& c : cases) {
    double previous = 1e9;
    for (double tolerance : {1e-9, 1e-11, 1e-13}) {
      const Outcome o = run_triangle(c.method, tolerance);
      const double error = difference_km(o, reference);
      std::printf("%-15s tol %.0e: %9llu evaluations, relative position error at t = %.0f tu: %.3e km\n", c.method,
                  tolerance, static_cast<unsigned long long>(o.evaluations), kEndTu, error);
      EXPECT_LT(error, previous) << c.method;
      previous = error;
    }
    EXPECT_LT(previous, c.final_bound_km) << c.method;
  }
}

TEST(ThreeSatelliteConvergence, DesignedToFailAStaleTrajectoryIsDetected) {
  // The same comparison must see a run that stopped one sample early as far off.
  const Outcome reference = run_triangle("dop853", 1e-13);
  Outcome stale = reference;
  stale.hill_km[1] += Vec3(0.0, 0.05 * 0.15 * units::time_unit_s, 0.0);  // 0.05 tu of relative motion at 0.15 km/s
  EXPECT_GT(difference_km(stale, reference), 1e-3);
}

}  // namespace
}  // namespace ff

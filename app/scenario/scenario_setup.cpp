#include "app/scenario/scenario_setup.hpp"

#include <cstdlib>

#include "sim/units.hpp"

namespace ff {

std::filesystem::path asset_directory() {
  if (const char* env = std::getenv("FORMFLIGHT_ASSETS"); env && *env) return env;
  return FORMFLIGHT_DEFAULT_ASSET_DIR;
}

SimulationSetup simulation_setup(const Scenario& scenario) {
  SimulationSetup setup;
  setup.gravity = scenario.gravity;
  setup.thrust = scenario.thrust;
  setup.initial = build_formation(scenario.formation, scenario.overrides);
  setup.method = scenario.integrator.method;
  setup.options.tolerance = scenario.integrator.tolerance;
  setup.options.output_step_tu = scenario.run.sample_tu;
  setup.events.min_separation = units::km_to_re(scenario.run.min_separation_km);
  setup.schedule = scenario.schedule;
  return setup;
}

}  // namespace ff

// The scenario parser (app/scenario*.cpp, app/toml_reader) and the set-up built from what it
// accepts: every input is either refused with a ScenarioError (FILE:LINE:COL: message) or gives
// a scenario whose simulation can be built.
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "fuzz/fuzz_target.hpp"
#include "sim/simulation.hpp"

FORMFLIGHT_FUZZ_TARGET(scenario) {
  ff::Scenario scenario;
  try {
    scenario = ff::parse_scenario(input, "fuzz.toml", FORMFLIGHT_ASSET_DIR "/scenarios", FORMFLIGHT_ASSET_DIR);
  } catch (const ff::ScenarioError&) {
    return;
  }
  const ff::SimulationSetup setup = ff::simulation_setup(scenario);
  const ff::Simulation simulation(setup);
}

#pragma once
// From a scenario to the set-up of a Simulation, and where the assets are.
#include <filesystem>

#include "app/scenario/scenario.hpp"
#include "sim/simulation.hpp"

namespace ff {

// $FORMFLIGHT_ASSETS if set, else the assets/ folder of the source tree this binary was built from.
std::filesystem::path asset_directory();

// Builds the initial formation and the integrator options. Throws std::invalid_argument.
SimulationSetup simulation_setup(const Scenario& scenario);

}  // namespace ff

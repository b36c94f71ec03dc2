#pragma once
// The averaged theory's view of a scenario: the pair (1, 2) at the start, the J2 of its gravity
// model, its thrusters, and the predicted theta period and amplitude (sim/theory/theta_prediction.hpp)
// with the scenario-level validity rules (docs/THEORY.md, "Where it fails").
#include "sim/model_config.hpp"
#include "sim/simulation.hpp"
#include "sim/theory/theta_prediction.hpp"

namespace ff {

// The zonal J2 in paper units that the model applies: 0 (point), the paper's J2 (j2), or
// -sqrt(5) C20 (GM_field / GM_E) (R_field / R_E)^2 of the field file (harmonics, degree >= 2).
double model_j2(const GravityConfig& gravity);

// The prediction for the pair (1, 2) of the set-up's initial formation (a scenario's, through
// simulation_setup, or a paper experiment's). Not valid for fewer or more than two satellites. When
// valid, `reason` names the approximations that the model makes beyond the theory (harmonics above
// degree 2, Sun and Moon, direction noise), else it is empty. Throws std::domain_error for a start
// off any ellipse.
theory::ThetaPrediction predict_setup_theta(const SimulationSetup& setup);

}  // namespace ff

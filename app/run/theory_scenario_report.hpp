#pragma once
// The output of `formflight theory SCENARIO.toml`: the prediction for the scenario's pair, as a
// table or as one JSON object (fields in docs/THEORY.md, "formflight theory SCENARIO").
#include <string>

#include "app/scenario/scenario.hpp"
#include "sim/theory/theta_prediction.hpp"

namespace ff {

std::string theta_prediction_json(const Scenario& scenario, const theory::ThetaPrediction& p);
std::string theta_prediction_table(const Scenario& scenario, const theory::ThetaPrediction& p);

}  // namespace ff

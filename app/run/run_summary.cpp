#include "app/run/run_summary.hpp"

#include <exception>

#include "app/io/json_writer.hpp"
#include "app/scenario/scenario_theory.hpp"

namespace ff {

namespace {

void write_pair_fields(JsonWriter& json, const PairSummary& p) {
  json.value("theta_period_tu", p.theta_period_tu)
      .value("theta_period_analytic_tu", p.theta_period_analytic_tu)
      .value("theta_amplitude_rad", p.theta_amplitude_rad)
      .value("theta_mean_rad", p.theta_mean_rad)
      .value("theta_upward_crossings", p.theta_upward_crossings)
      .value("etilde_mean", p.etilde_mean)
      .value("etilde_min", p.etilde_min)
      .value("etilde_max", p.etilde_max)
      .value("distance_min_km", p.distance_min_km)
      .value("distance_max_km", p.distance_max_km)
      .value("a_mean_km", p.a_mean_km)
      .value("theta_half_range_rad", p.theta_half_range_rad)
      .value("theta_period_analytic_valid", p.theta_period_analytic_valid)
      .value("theta_period_analytic_reason", p.theta_period_analytic_reason)
      .value("theta_period_predicted_tu", p.theta_period_predicted_tu)
      .value("theta_amplitude_predicted_rad", p.theta_amplitude_predicted_rad)
      .value("theta_prediction_valid", p.theta_prediction_valid)
      .value("theta_prediction_reason", p.theta_prediction_reason);
}

}  // namespace

// The pair statistics with the prediction from the initial states beside them.
std::vector<PairSummary> pair_summaries(const RunStatistics& stats, const SimulationSetup& setup) {
  std::vector<PairSummary> pairs = stats.summarize();
  theory::ThetaPrediction prediction;
  try {
    prediction = predict_setup_theta(setup);
  } catch (const std::exception& e) {  // a non-elliptic start: no mean elements
    prediction.reason = e.what();
  }
  attach_prediction(pairs, prediction);
  return pairs;
}

std::string summary_json(const Scenario& scenario, const Simulation& sim, const RunEnd& end,
                         const std::vector<PairSummary>& pairs, double wall_seconds, std::size_t samples,
                         double t_end_tu) {
  JsonWriter json;
  json.begin_object()
      .value("title", scenario.title)
      .value("scenario", scenario.path.string())
      .value("satellites", static_cast<long long>(sim.state().size()))
      .value("duration_tu", scenario.run.duration_tu)
      .value("t_end_tu", t_end_tu)
      .value("sample_tu", scenario.run.sample_tu)
      .value("samples", static_cast<unsigned long long>(samples))
      .value("status", end.status);
  write_event_json(json, end);
  json.value("min_separation_km", scenario.run.min_separation_km)
      .value("integrator", sim.integrator_name())
      .value("tolerance", scenario.integrator.tolerance)
      .value("forces", sim.forces().description())
      .value("force_evaluations", static_cast<unsigned long long>(sim.force_evaluations()))
      .value("steps", static_cast<unsigned long long>(sim.steps()))
      .value("wall_seconds", wall_seconds);
  if (!pairs.empty()) write_pair_fields(json, pairs.front());
  json.begin_array("pairs");
  for (const auto& p : pairs) {
    json.begin_object().value("i", 1).value("k", static_cast<long long>(p.k));
    write_pair_fields(json, p);
    json.end_object();
  }
  json.end_array().end_object();
  return json.str();
}

}  // namespace ff

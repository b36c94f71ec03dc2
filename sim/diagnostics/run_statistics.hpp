#pragma once
// The statistics of a run's per-sample diagnostics: what summary.json says of each pair.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "sim/diagnostics/relative_motion.hpp"
#include "sim/diagnostics/sample_diagnostics.hpp"
#include "sim/diagnostics/theta_oscillation.hpp"
#include "sim/model_config.hpp"
#include "sim/state_stream.hpp"
#include "sim/theory/theta_prediction.hpp"

namespace ff {

struct PairSummary {
  std::size_t k = 2;  // the pair (1, k), 1-based
  double theta_period_tu, theta_period_analytic_tu, theta_amplitude_rad, theta_mean_rad, theta_half_range_rad;
  // The harmonic period's validity (docs/OUTPUTS.md): NaN period and false where the pair theory does
  // not apply, false with the value kept where the amplitude is not small against etilde.
  bool theta_period_analytic_valid = false;
  std::string theta_period_analytic_reason;
  // The prediction from the initial states (sim/theory/theta_prediction.hpp), filled by attach_prediction.
  double theta_period_predicted_tu = std::numeric_limits<double>::quiet_NaN();
  double theta_amplitude_predicted_rad = std::numeric_limits<double>::quiet_NaN();
  bool theta_prediction_valid = false;
  std::string theta_prediction_reason = "not computed";
  double etilde_mean, etilde_min, etilde_max;
  double distance_min_km, distance_max_km;
  double a_mean_km;
  int theta_upward_crossings;
};

// Puts the prediction for the pair (1, 2) beside its measurement; every other pair gets the reason
// that the prediction covers only the pair (1, 2) of a two-satellite formation.
void attach_prediction(std::vector<PairSummary>& pairs, const theory::ThetaPrediction& prediction);

class RunStatistics {
 public:
  // window_tu: one Keplerian period of satellite 1 (the averaging window of theta).
  RunStatistics(std::size_t satellites, double window_tu, ThrustConfig thrust);
  void add(const SampleDiagnostics& d);
  std::vector<PairSummary> summarize() const;
  std::size_t samples() const { return samples_; }
  double last_time_tu() const { return last_time_tu_; }
  // Checkpoints: every accumulator exactly; load into statistics made with the same arguments.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  struct PairAccumulator {
    ThetaOscillation theta;
    double etilde_sum = 0, etilde_min, etilde_max, distance_min, distance_max, a_sum = 0;
  };
  void analytic_period(PairSummary& s, double a_mean, std::size_t satellites, int thrusters) const;

  ThrustConfig thrust_;
  std::vector<PairAccumulator> pairs_;
  std::size_t samples_ = 0;
  double last_time_tu_ = 0.0;
};

}  // namespace ff

#include "sim/diagnostics/run_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "sim/theory/theory.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool has_thruster(const ThrustConfig& thrust, std::size_t k) {
  return thrust.has_thruster.empty() || (k < thrust.has_thruster.size() && thrust.has_thruster[k]);
}
}  // namespace

RunStatistics::RunStatistics(std::size_t satellites, double window_tu, ThrustConfig thrust)
    : thrust_(std::move(thrust)) {
  for (std::size_t k = 1; k < satellites; ++k) {
    pairs_.push_back(PairAccumulator{ThetaOscillation(window_tu), 0.0, std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(), 0.0});
  }
}

void RunStatistics::add(const SampleDiagnostics& d) {
  ++samples_;
  last_time_tu_ = d.t_tu;
  for (std::size_t j = 0; j < pairs_.size(); ++j) {
    const PairDiagnostics& p = d.pairs[j];
    PairAccumulator& acc = pairs_[j];
    acc.theta.add(d.t_tu, p.theta_rad);
    acc.etilde_sum += p.etilde;
    acc.etilde_min = std::min(acc.etilde_min, p.etilde);
    acc.etilde_max = std::max(acc.etilde_max, p.etilde);
    acc.distance_min = std::min(acc.distance_min, p.distance);
    acc.distance_max = std::max(acc.distance_max, p.distance);
    acc.a_sum += 0.5 * (d.satellites[0].a + d.satellites[j + 1].a);
  }
}

void attach_prediction(std::vector<PairSummary>& pairs, const theory::ThetaPrediction& prediction) {
  for (PairSummary& p : pairs) {
    if (p.k != 2) {
      p.theta_prediction_reason = "more than two satellites: the pair theory does not apply";
      continue;
    }
    p.theta_prediction_valid = prediction.valid;
    p.theta_prediction_reason = prediction.reason;
    if (!prediction.valid) continue;
    p.theta_period_predicted_tu = prediction.period_tu;
    p.theta_amplitude_predicted_rad = prediction.amplitude_rad;
  }
}

// The paper's harmonic prediction from the run's mean a and etilde: both thrusters of the pair give
// the factor 6, one gives 3. Null where the pair theory does not apply; flagged, value kept, where the
// measured amplitude is not small against etilde.
void RunStatistics::analytic_period(PairSummary& s, double a_mean, std::size_t satellites, int thrusters) const {
  s.theta_period_analytic_tu = kNaN;
  s.theta_period_analytic_valid = false;
  if (samples_ == 0) {
    s.theta_period_analytic_reason = "no samples";
    return;
  }
  if (satellites > 2) {
    s.theta_period_analytic_reason = "more than two satellites: the pair theory does not apply";
    return;
  }
  if (thrusters == 0 || thrust_.terms.empty()) {
    s.theta_period_analytic_reason = "no thruster acts on the pair";
    return;
  }
  if (!(s.etilde_mean >= theory::kMinimumEtilde)) {
    s.theta_period_analytic_reason = "etilde below 1e-4: the first-order pair model does not hold";
    return;
  }
  const double factor = thrusters == 2 ? theory::kBothThrustersFactor : theory::kOneThrusterFactor;
  try {
    s.theta_period_analytic_tu = theory::theta_period_tu(a_mean, s.etilde_mean, thrust_.terms, factor);
  } catch (const std::domain_error&) {
    s.theta_period_analytic_reason = "omega^2 <= 0: the averaged thrust does not restore theta";
    return;
  }
  const double ratio = s.theta_half_range_rad / s.etilde_mean;
  if (ratio > theory::kHarmonicAmplitudeRatio) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "theta amplitude %.3g etilde is not small against etilde: the harmonic period is only approximate "
                  "(theta_period_predicted_tu includes the amplitude)",
                  ratio);
    s.theta_period_analytic_reason = text;
    return;
  }
  if (!std::isfinite(ratio)) {
    s.theta_period_analytic_reason = "no theta oscillation measured";
    return;
  }
  s.theta_period_analytic_valid = true;
}

std::vector<PairSummary> RunStatistics::summarize() const {
  std::vector<PairSummary> out;
  const double n = static_cast<double>(samples_);
  for (std::size_t j = 0; j < pairs_.size(); ++j) {
    const PairAccumulator& acc = pairs_[j];
    const auto theta = acc.theta.result();
    PairSummary s{};
    s.k = j + 2;
    s.theta_period_tu = theta.period_tu;
    s.theta_amplitude_rad = theta.amplitude_rad;
    s.theta_mean_rad = theta.mean_rad;
    s.theta_half_range_rad = theta.half_range_rad;
    s.theta_upward_crossings = theta.upward_crossings;
    s.etilde_mean = samples_ ? acc.etilde_sum / n : kNaN;
    s.etilde_min = samples_ ? acc.etilde_min : kNaN;
    s.etilde_max = samples_ ? acc.etilde_max : kNaN;
    s.distance_min_km = samples_ ? units::re_to_km(acc.distance_min) : kNaN;
    s.distance_max_km = samples_ ? units::re_to_km(acc.distance_max) : kNaN;
    const double a_mean = samples_ ? acc.a_sum / n : kNaN;
    s.a_mean_km = units::re_to_km(a_mean);
    analytic_period(s, a_mean, pairs_.size() + 1,
                    static_cast<int>(has_thruster(thrust_, 0)) + static_cast<int>(has_thruster(thrust_, j + 1)));
    out.push_back(s);
  }
  return out;
}

void RunStatistics::save(StateWriter& out) const {
  out.tag("run_statistics");
  out.u64(samples_);
  out.f64(last_time_tu_);
  out.u64(pairs_.size());
  for (const PairAccumulator& acc : pairs_) {
    acc.theta.save(out);
    for (double x : {acc.etilde_sum, acc.etilde_min, acc.etilde_max, acc.distance_min, acc.distance_max, acc.a_sum})
      out.f64(x);
  }
}

void RunStatistics::load(StateReader& in) {
  in.tag("run_statistics");
  samples_ = in.u64();
  last_time_tu_ = in.f64();
  if (in.u64() != pairs_.size()) throw StateFormatError("checkpoint: wrong number of satellite pairs");
  for (PairAccumulator& acc : pairs_) {
    acc.theta.load(in);
    for (double* x :
         {&acc.etilde_sum, &acc.etilde_min, &acc.etilde_max, &acc.distance_min, &acc.distance_max, &acc.a_sum})
      *x = in.f64();
  }
}

}  // namespace ff

#include "sim/diagnostics/theta_oscillation.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/units.hpp"

namespace ff {

ThetaOscillation::ThetaOscillation(double window_tu) : window_tu_(window_tu) {
  if (!(window_tu > 0.0) || !std::isfinite(window_tu))
    throw std::invalid_argument("ThetaOscillation: window must be positive");
}

void ThetaOscillation::add(double t_tu, double theta_rad) {
  // Unwrap: theta is reported in (-pi, pi]; a jump of more than pi is a wrap, not motion.
  if (started_) {
    const double jump = theta_rad - last_wrapped_;
    if (jump > units::pi) unwrap_offset_ -= units::two_pi;
    if (jump < -units::pi) unwrap_offset_ += units::two_pi;
  }
  last_wrapped_ = theta_rad;
  const double theta = theta_rad + unwrap_offset_;

  if (!started_) {
    started_ = true;
    t_first_ = t_tu;
  } else {
    const Node& prev = window_.back();
    if (!(t_tu > prev.t_tu)) throw std::invalid_argument("ThetaOscillation: samples must have increasing times");
    const double piece = 0.5 * (prev.theta_rad + theta) * (t_tu - prev.t_tu);
    const double sum = integral_ + piece;  // Neumaier compensated summation
    integral_compensation_ +=
        std::abs(integral_) >= std::abs(piece) ? (integral_ - sum) + piece : (piece - sum) + integral_;
    integral_ = sum;
  }
  window_.push_back({t_tu, theta, integral_ + integral_compensation_});

  if (t_tu - t_first_ < window_tu_) return;
  const double t_start = t_tu - window_tu_;
  while (window_.size() > 2 && window_[1].t_tu <= t_start) window_.pop_front();
  const double average = (window_.back().integral - integral_at(t_start)) / window_tu_;
  averaged_t_tu_.push_back(t_tu - 0.5 * window_tu_);
  averaged_theta_rad_.push_back(average);
}

double ThetaOscillation::integral_at(double t_tu) const {
  // The integral of the linear interpolant is quadratic between two samples.
  const Node& a = window_[0];
  const Node& b = window_[1];
  const double h = b.t_tu - a.t_tu;
  const double s = t_tu - a.t_tu;
  return a.integral + a.theta_rad * s + (b.theta_rad - a.theta_rad) * s * s / (2.0 * h);
}

ThetaOscillation::Result ThetaOscillation::result() const {
  Result r;
  const std::size_t n = averaged_theta_rad_.size();
  r.averaged_samples = n;
  if (n < 2) return r;
  // Time-weighted mean of the averaged series (trapezoid rule).
  double weighted = 0.0;
  for (std::size_t i = 1; i < n; ++i)
    weighted +=
        0.5 * (averaged_theta_rad_[i - 1] + averaged_theta_rad_[i]) * (averaged_t_tu_[i] - averaged_t_tu_[i - 1]);
  r.mean_rad = weighted / (averaged_t_tu_[n - 1] - averaged_t_tu_[0]);

  double amplitude = 0.0, first_crossing = 0.0, last_crossing = 0.0;
  double highest = averaged_theta_rad_[0], lowest = averaged_theta_rad_[0];
  for (std::size_t i = 0; i < n; ++i) {
    const double d = averaged_theta_rad_[i] - r.mean_rad;
    amplitude = std::max(amplitude, std::abs(d));
    highest = std::max(highest, averaged_theta_rad_[i]);
    lowest = std::min(lowest, averaged_theta_rad_[i]);
    if (i == 0) continue;
    const double d_prev = averaged_theta_rad_[i - 1] - r.mean_rad;
    if (d_prev < 0.0 && d >= 0.0) {
      const double f = -d_prev / (d - d_prev);
      const double t_cross = averaged_t_tu_[i - 1] + f * (averaged_t_tu_[i] - averaged_t_tu_[i - 1]);
      if (r.upward_crossings == 0) first_crossing = t_cross;
      last_crossing = t_cross;
      ++r.upward_crossings;
    }
  }
  r.amplitude_rad = amplitude;
  r.half_range_rad = 0.5 * (highest - lowest);
  if (r.upward_crossings >= 2) r.period_tu = (last_crossing - first_crossing) / (r.upward_crossings - 1);
  return r;
}

void ThetaOscillation::save(StateWriter& out) const {
  out.tag("theta_oscillation");
  out.f64(window_tu_);
  out.u64(window_.size());
  for (const Node& node : window_) {
    out.f64(node.t_tu);
    out.f64(node.theta_rad);
    out.f64(node.integral);
  }
  out.f64(t_first_);
  out.flag(started_);
  out.f64(unwrap_offset_);
  out.f64(last_wrapped_);
  out.f64(integral_);
  out.f64(integral_compensation_);
  out.doubles(averaged_t_tu_);
  out.doubles(averaged_theta_rad_);
}

void ThetaOscillation::load(StateReader& in) {
  in.tag("theta_oscillation");
  if (in.f64() != window_tu_) throw StateFormatError("checkpoint: theta window differs from the scenario's");
  const std::uint64_t nodes = in.u64();
  if (nodes > in.remaining() / (3 * sizeof(double))) throw StateFormatError("checkpoint: truncated");
  window_.clear();
  for (std::uint64_t j = 0; j < nodes; ++j) {
    Node node;
    node.t_tu = in.f64();
    node.theta_rad = in.f64();
    node.integral = in.f64();
    window_.push_back(node);
  }
  t_first_ = in.f64();
  started_ = in.flag();
  unwrap_offset_ = in.f64();
  last_wrapped_ = in.f64();
  integral_ = in.f64();
  integral_compensation_ = in.f64();
  in.doubles(averaged_t_tu_);
  in.doubles(averaged_theta_rad_);
  if (averaged_t_tu_.size() != averaged_theta_rad_.size()) throw StateFormatError("checkpoint: bad theta series");
}

}  // namespace ff

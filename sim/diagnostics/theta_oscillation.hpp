#pragma once
// Streaming analysis of the mean-longitude difference theta(t) of one pair, with the
// definitions of `formflight run` (docs/OUTPUTS.md), so that numbers compare across tools:
//  * the orbit-averaged theta is the moving average of theta over one Keplerian period of
//    satellite 1 (window_tu), computed exactly for the piecewise-linear interpolant of the samples
//    and attributed to the centre of its window;
//  * period_tu is the mean spacing of successive upward crossings of (averaged theta minus its
//    mean), the crossings located by linear interpolation;
//  * amplitude_rad is the largest |averaged theta minus its mean|;
//  * half_range_rad is half the range (max - min) of the averaged theta: the amplitude of the
//    oscillation itself, free of the bias that a mean over a non-integer number of periods puts
//    into amplitude_rad (the quantity the averaged theory predicts).
#include <cstddef>
#include <deque>
#include <limits>
#include <vector>

#include "sim/state_stream.hpp"

namespace ff {

class ThetaOscillation {
 public:
  explicit ThetaOscillation(double window_tu);

  // Samples must come in increasing time. theta is unwrapped internally across +-pi.
  void add(double t_tu, double theta_rad);

  struct Result {
    double period_tu = std::numeric_limits<double>::quiet_NaN();  // NaN: fewer than two upward crossings
    double amplitude_rad = std::numeric_limits<double>::quiet_NaN();
    double mean_rad = std::numeric_limits<double>::quiet_NaN();
    double half_range_rad = std::numeric_limits<double>::quiet_NaN();
    int upward_crossings = 0;
    std::size_t averaged_samples = 0;
  };
  Result result() const;
  // Checkpoints: the complete streaming state; load into an object made with the same window.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  struct Node {
    double t_tu, theta_rad, integral;  // integral of theta from the first sample to t
  };
  double integral_at(double t_tu) const;  // inside the window deque

  double window_tu_;
  std::deque<Node> window_;
  double t_first_ = 0.0;
  bool started_ = false;
  double unwrap_offset_ = 0.0;
  double last_wrapped_ = 0.0;
  double integral_ = 0.0, integral_compensation_ = 0.0;  // Neumaier sum
  std::vector<double> averaged_t_tu_, averaged_theta_rad_;
};

}  // namespace ff

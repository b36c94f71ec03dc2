#pragma once
// The recent theta(t) of every pair, for the overlay's strip chart: a ring buffer of the last
// `capacity` frames, stored as float degrees, ImGui::PlotLines' input. Each frame holds two
// values: the smallest and the largest theta of the simulation's samples since the frame before
// (the trail states between frames, add_sample) and of the frame itself, in the order they
// occurred. At high time scales a frame spans many orbits and theta's orbital wiggle, which one
// value per frame would alias into a slow false wave, then shows as the band it fills; where no
// samples lie between frames the two values are the frame's own.
#include <cstddef>
#include <vector>

#include "sim/snapshot.hpp"

namespace ff::render {

class ThetaHistory {
 public:
  explicit ThetaHistory(std::size_t capacity);  // capacity >= 2, else std::invalid_argument

  // A sample between frames (a trail state): it widens the coming frame's extremes. Samples not
  // later than the last frame, or with another number of pairs, are left out.
  void add_sample(const Snapshot& snapshot);
  // Appends the frame: theta of every pair of `snapshot` with the samples since the last frame. A
  // snapshot earlier than the previous one, or with another number of pairs, starts the history
  // afresh; one at the same time as the previous (a pause) adds nothing, so a pause draws no flat
  // line, and marks the history paused.
  void push(const Snapshot& snapshot);
  // Whether the last snapshot pushed was at the time of the one before it.
  bool paused() const { return paused_; }

  std::size_t pairs() const { return series_.size(); }
  std::size_t size() const { return size_; }  // frames held, <= capacity
  std::size_t capacity() const { return capacity_; }
  // Pair p's values (two a frame) in ring order; values() of them are held, the oldest at
  // offset() (ImGui::PlotLines' values_count and values_offset).
  const std::vector<float>& series_deg(std::size_t pair) const { return series_[pair]; }
  int values() const { return static_cast<int>(2 * size_); }
  int offset() const { return static_cast<int>(size_ < capacity_ ? 0 : 2 * next_); }
  // The largest |theta| held, over all pairs (degrees; 0 when empty).
  float max_abs_deg() const;
  double first_t_tu() const { return first_t_tu_; }  // time of the oldest frame
  double last_t_tu() const { return last_t_tu_; }    // time of the newest frame

 private:
  // The extremes of one pair since the last frame, with the times they occurred.
  struct Extremes {
    float low = 0.0f, high = 0.0f;
    double low_t = 0.0, high_t = 0.0;
    bool any = false;
    void add(float deg, double t_tu);
  };

  std::size_t capacity_;
  std::size_t size_ = 0, next_ = 0;
  std::vector<std::vector<float>> series_;
  std::vector<Extremes> pending_;
  std::vector<double> times_tu_;
  double first_t_tu_ = 0.0, last_t_tu_ = 0.0;
  bool paused_ = false;
};

}  // namespace ff::render

#pragma once
// The recent theta(t) of every pair, for the overlay's strip chart: a ring buffer of the last
// `capacity` samples (one per pushed snapshot), stored as float degrees, ImGui::PlotLines' input.
#include <cstddef>
#include <vector>

#include "sim/snapshot.hpp"

namespace ff::render {

class ThetaHistory {
 public:
  explicit ThetaHistory(std::size_t capacity);  // capacity >= 2, else std::invalid_argument

  // Appends theta of every pair of `snapshot`. A snapshot earlier than the previous one, or with
  // another number of pairs, starts the history afresh; one at the same time as the previous (a
  // pause) adds nothing, so a pause draws no flat line, and marks the history paused.
  void push(const Snapshot& snapshot);
  // Whether the last snapshot pushed was at the time of the one before it.
  bool paused() const { return paused_; }

  std::size_t pairs() const { return series_.size(); }
  std::size_t size() const { return size_; }  // samples held, <= capacity
  std::size_t capacity() const { return capacity_; }
  // Pair p's samples in ring order; the oldest is at offset() (ImGui::PlotLines' values_offset).
  const std::vector<float>& series_deg(std::size_t pair) const { return series_[pair]; }
  int offset() const { return static_cast<int>(size_ < capacity_ ? 0 : next_); }
  // The largest |theta| held, over all pairs (degrees; 0 when empty).
  float max_abs_deg() const;
  double first_t_tu() const { return first_t_tu_; }  // time of the oldest sample
  double last_t_tu() const { return last_t_tu_; }    // time of the newest sample

 private:
  std::size_t capacity_;
  std::size_t size_ = 0, next_ = 0;
  std::vector<std::vector<float>> series_;
  std::vector<double> times_tu_;
  double first_t_tu_ = 0.0, last_t_tu_ = 0.0;
  bool paused_ = false;
};

}  // namespace ff::render

#include "render/theta_history.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/units.hpp"

namespace ff::render {

namespace {

float theta_deg(const Snapshot& snapshot, std::size_t pair) {
  return static_cast<float>(snapshot.pairs[pair].theta_rad / units::deg);
}

}  // namespace

void ThetaHistory::Extremes::add(float deg, double t_tu) {
  if (!any || deg < low) {
    low = deg;
    low_t = t_tu;
  }
  if (!any || deg > high) {
    high = deg;
    high_t = t_tu;
  }
  any = true;
}

ThetaHistory::ThetaHistory(std::size_t capacity) : capacity_(capacity) {
  if (capacity < 2) throw std::invalid_argument("ThetaHistory: capacity must be at least 2");
  times_tu_.assign(capacity_, 0.0);
}

void ThetaHistory::add_sample(const Snapshot& snapshot) {
  if (size_ == 0 || snapshot.pairs.size() != series_.size() || snapshot.t_tu <= last_t_tu_) return;
  for (std::size_t p = 0; p < series_.size(); ++p) pending_[p].add(theta_deg(snapshot, p), snapshot.t_tu);
}

void ThetaHistory::push(const Snapshot& snapshot) {
  const bool restart = size_ == 0 || snapshot.pairs.size() != series_.size() || snapshot.t_tu < last_t_tu_;
  paused_ = !restart && snapshot.t_tu == last_t_tu_;
  if (paused_) return;
  if (restart) {
    series_.assign(snapshot.pairs.size(), std::vector<float>(2 * capacity_, 0.0f));
    pending_.assign(snapshot.pairs.size(), Extremes{});
    size_ = next_ = 0;
  }
  for (std::size_t p = 0; p < series_.size(); ++p) {
    Extremes& e = pending_[p];
    e.add(theta_deg(snapshot, p), snapshot.t_tu);
    const bool low_first = e.low_t <= e.high_t;
    series_[p][2 * next_] = low_first ? e.low : e.high;
    series_[p][2 * next_ + 1] = low_first ? e.high : e.low;
    e = Extremes{};
  }
  times_tu_[next_] = snapshot.t_tu;
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
  last_t_tu_ = snapshot.t_tu;
  first_t_tu_ = times_tu_[size_ < capacity_ ? 0 : next_];
}

float ThetaHistory::max_abs_deg() const {
  float m = 0.0f;
  for (const auto& series : series_)
    for (std::size_t i = 0; i < 2 * size_; ++i) m = std::max(m, std::fabs(series[i]));
  return m;
}

}  // namespace ff::render

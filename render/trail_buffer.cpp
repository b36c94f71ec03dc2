#include "render/trail_buffer.hpp"

#include <algorithm>
#include <stdexcept>

namespace ff::render {

TrailBuffer::TrailBuffer(double length_tu, std::size_t max_samples)
    : length_tu_(length_tu), spacing_tu_(length_tu / static_cast<double>(std::max<std::size_t>(max_samples, 2) - 1)) {
  if (!(length_tu >= 0.0)) throw std::invalid_argument("trail length must be >= 0 tu");
}

void TrailBuffer::push(double t_tu, const Vec3& p) {
  if (!samples_.empty() && t_tu < samples_.back().t_tu) samples_.clear();
  // The newest sample moves with the point until it is a full spacing past the one before it.
  if (samples_.size() >= 2 && t_tu - samples_[samples_.size() - 2].t_tu < spacing_tu_) samples_.back() = {t_tu, p};
  else samples_.push_back({t_tu, p});
  while (samples_.size() > 1 && t_tu - samples_.front().t_tu > length_tu_) samples_.pop_front();
}

double TrailBuffer::freshness(const Sample& s) const {
  if (samples_.empty() || length_tu_ <= 0.0) return 1.0;
  return std::clamp(1.0 - (samples_.back().t_tu - s.t_tu) / length_tu_, 0.0, 1.0);
}

}  // namespace ff::render

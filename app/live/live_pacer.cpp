#include "app/live/live_pacer.hpp"

#include <cmath>
#include <stdexcept>

namespace ff {

LivePacer::LivePacer(double fps, double start_s, double max_lag_frames)
    : period_s_(1.0 / fps), max_lag_s_(max_lag_frames / fps), base_s_(start_s) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw std::invalid_argument("LivePacer: fps must be positive");
  if (!(max_lag_frames >= 0.0)) throw std::invalid_argument("LivePacer: max_lag_frames must be >= 0");
}

double LivePacer::due_s() const { return base_s_ + static_cast<double>(next_frame_ - base_frame_) * period_s_; }

double LivePacer::wait_s(double now_s) {
  const double due = due_s();
  if (now_s - due > max_lag_s_) {
    base_s_ = now_s;
    base_frame_ = next_frame_;
    ++rebases_;
    return 0.0;
  }
  return due > now_s ? due - now_s : 0.0;
}

}  // namespace ff

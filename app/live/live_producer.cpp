#include "app/live/live_producer.hpp"

#include "render/render_settings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "app/frames/render_pipeline.hpp"
#include "app/frames/snapshot_producer.hpp"
#include "sim/ephemeris/earth_rotation.hpp"
#include "sim/ephemeris/ephemeris.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

void check_time_scale(double time_scale) {
  if (!(time_scale > 0.0) || !std::isfinite(time_scale))
    throw std::invalid_argument("the time-scale must be positive and finite");
}

}  // namespace

double LiveProducer::frame_tu(double time_scale, double fps) { return time_scale / fps / units::time_unit_s; }

LiveProducer::LiveProducer(const SimulationSetup& setup, double fps, double time_scale)
    : setup_(setup), sim_(setup), fps_(fps), time_scale_(time_scale) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw std::invalid_argument("live: fps must be positive");
  check_time_scale(time_scale);
  thread_ = std::thread([this] { produce(); });
}

LiveProducer::~LiveProducer() {
  stop();
  thread_.join();
}

void LiveProducer::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
}

Snapshot LiveProducer::snapshot_of(double time_scale) const {
  Snapshot s = simulation_snapshot(sim_, theory_);
  s.time_scale = time_scale;
  return s;
}

void LiveProducer::produce() {
  try {
    run_frames();
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
  }
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  changed_.notify_all();
}

void LiveProducer::run_frames() {
  // The Earth's orientation and the Sun only dress the picture (as in SnapshotProducer).
  const EarthRotation earth(setup_.gravity.epoch, true);
  const ChebyshevEphemeris sun(Body::sun, setup_.gravity.epoch);
  auto dressed = [&](Snapshot s) {
    s.earth_angle_rad = earth.angle_rad(s.t_tu);
    s.sun_direction = sun.position(s.t_tu).normalized();
    return s;
  };
  double time_scale = time_scale_;
  double dt = frame_tu(time_scale, fps_);
  // The live page draws trails of the default length (render_settings.hpp): the snapshots between
  // frames need cover no more than that.
  const double feed_tu = render::RenderSettings{}.trail_length_tu;
  long long per_frame = trail_snapshots_per_frame(setup_.initial, dt, feed_tu);
  double base_t = 0.0;
  long long base_q = 0;
  std::vector<Snapshot> trail;
  TheoryTracker theory(sim_);
  for (long long q = 0;; ++q) {
    const RunStatus status = sim_.advance_to(base_t + static_cast<double>(q - base_q) * dt);
    std::vector<LiveChange> changes;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || finished_ >= q - 1; });  // frame q - 1's changes are all in
      if (stop_) return;
      begun_ = q + 1;
      const auto [first, end] = scheduled_.equal_range(q);
      for (auto it = first; it != end; ++it) changes.push_back(std::move(it->second));
      scheduled_.erase(first, end);
    }
    bool applied = false;
    if (status == RunStatus::ok) {
      for (const LiveChange& change : changes) {
        if (change.parameters) {
          sim_.apply(*change.parameters);
          applied = true;
        }
        if (change.time_scale && *change.time_scale != time_scale) {
          time_scale = *change.time_scale;
          base_t = sim_.state().t_tu;
          base_q = q;
          dt = frame_tu(time_scale, fps_);
          per_frame = trail_snapshots_per_frame(setup_.initial, dt, feed_tu);
        }
      }
    }
    theory_ = theory.update(sim_, applied);
    LiveFrameSnapshots frame{q, std::move(trail), dressed(snapshot_of(time_scale))};
    trail.clear();
    {
      std::lock_guard lock(mutex_);  // the gate above keeps at most one frame in the queue
      queue_.push_back(std::move(frame));
      if (status != RunStatus::ok) {
        status_ = status;
        return;
      }
    }
    changed_.notify_all();
    // The trail towards frame q + 1 (the lattice of the step now in force).
    const double t_q = base_t + static_cast<double>(q - base_q) * dt;
    for (long long i = 1; i < per_frame; ++i) {
      if (sim_.advance_to(trail_snapshot_time(t_q, dt, i, per_frame, feed_tu)) != RunStatus::ok) break;
      trail.push_back(dressed(snapshot_of(time_scale)));
    }
  }
}

std::optional<LiveFrameSnapshots> LiveProducer::next() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !queue_.empty() || done_ || stop_; });
  if (queue_.empty()) {
    if (error_) std::rethrow_exception(error_);
    return std::nullopt;
  }
  LiveFrameSnapshots f = std::move(queue_.front());
  queue_.pop_front();
  lock.unlock();
  changed_.notify_all();
  return f;
}

long long LiveProducer::submit(long long earliest, LiveChange change) {
  if (change.parameters) check_change(*change.parameters, setup_.gravity, setup_.thrust, setup_.initial.size());
  if (change.time_scale) check_time_scale(*change.time_scale);
  std::lock_guard lock(mutex_);
  const long long frame = std::max(earliest, begun_);
  scheduled_.emplace(frame, std::move(change));
  return frame;
}

void LiveProducer::finish_frame(long long q) {
  {
    std::lock_guard lock(mutex_);
    finished_ = std::max(finished_, q);
  }
  changed_.notify_all();
}

RunStatus LiveProducer::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

}  // namespace ff

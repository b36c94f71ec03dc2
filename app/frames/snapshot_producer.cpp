#include "app/frames/snapshot_producer.hpp"

#include "app/frames/render_pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "app/scenario/scenario_theory.hpp"
#include "sim/diagnostics/run_statistics.hpp"
#include "sim/ephemeris/earth_rotation.hpp"
#include "sim/ephemeris/ephemeris.hpp"

namespace ff {

SnapshotProducer::SnapshotProducer(const SimulationSetup& setup, double frame_tu, long long per_frame, long long frames,
                                   std::size_t capacity, const std::vector<ScheduledChange>& schedule, double feed_tu)
    : setup_(setup),
      sim_(setup),
      frame_tu_(frame_tu),
      feed_tu_(feed_tu),
      per_frame_(std::max<long long>(per_frame, 1)),
      frames_(frames),
      capacity_(std::max<std::size_t>(capacity, 1)) {
  for (const ScheduledChange& s : schedule) this->schedule(s.index, s.change);
  thread_ = std::thread([this] { produce(); });
}

namespace {

const std::vector<double>& checked_times(const std::vector<double>& t) {
  if (t.empty()) throw std::invalid_argument("snapshot producer: no frame times");
  for (std::size_t q = 0; q < t.size(); ++q)
    if (!std::isfinite(t[q]) || t[q] < 0.0 || (q > 0 && t[q] < t[q - 1]))
      throw std::invalid_argument("snapshot producer: frame times must be finite, >= 0 and non-decreasing (frame " +
                                  std::to_string(q) + ")");
  return t;
}

}  // namespace

SnapshotProducer::SnapshotProducer(const SimulationSetup& setup, std::vector<double> frame_times_tu,
                                   std::vector<long long> per_frame, std::size_t capacity,
                                   const std::vector<ScheduledChange>& schedule, bool gated, double feed_tu)
    : setup_(setup),
      sim_(setup),
      frame_tu_(0.0),
      feed_tu_(feed_tu),
      frame_times_tu_(checked_times(frame_times_tu)),
      per_frame_(1),
      frames_(static_cast<long long>(frame_times_tu_.size())),
      gated_(gated),
      capacity_(std::max<std::size_t>(capacity, 1)) {
  if (per_frame.size() != frame_times_tu_.size())
    throw std::invalid_argument("snapshot producer: one snapshot count per frame");
  first_index_.assign(per_frame.size() + 1, 0);
  for (std::size_t q = 0; q < per_frame.size(); ++q)
    first_index_[q + 1] = first_index_[q] + std::max<long long>(per_frame[q], 1);
  for (const ScheduledChange& s : schedule) this->schedule(s.index, s.change);
  thread_ = std::thread([this] { produce(); });
}

SnapshotProducer::~SnapshotProducer() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

SnapshotTheory snapshot_theory(const Simulation& sim) {
  SimulationSetup now;
  now.initial = sim.state();
  now.gravity = sim.gravity();
  now.thrust = sim.thrust();
  SnapshotTheory out;
  try {
    const theory::ThetaPrediction p = predict_setup_theta(now);
    out.valid = p.valid;
    out.theta_period_tu = p.valid ? p.period_tu : 0.0;
    out.flag = p.valid ? "" : p.flag;
  } catch (const std::domain_error&) {
    out.flag = "not elliptic";  // a satellite off any ellipse: no elements, no theory
  }
  return out;
}

Snapshot simulation_snapshot(const Simulation& sim, const SnapshotTheory& theory) {
  const FormationState& state = sim.state();
  Snapshot s;
  s.t_tu = state.t_tu;
  s.epoch = sim.gravity().epoch;
  s.r = state.r;
  s.v = state.v;
  s.pairs = diagnose(state).pairs;
  const ThrustConfig& thrust = sim.thrust();
  s.thrust_terms = thrust.terms;
  s.has_thruster = thrust.has_thruster.empty() ? std::vector<bool>(state.size(), true) : thrust.has_thruster;
  s.gravity = sim.gravity().kind;
  s.harmonics_available = !sim.gravity().field_path.empty();
  s.thrust_coupling = thrust.coupling;
  s.force_evaluations = sim.force_evaluations();
  s.theory = theory;
  return s;
}

void SnapshotProducer::produce() {
  try {
    run_lattice();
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

void SnapshotProducer::run_lattice() {
  // The Earth's orientation and the Sun's direction only dress the picture; they come from the
  // same models as the forces (uniform rotation from the epoch angle, ERFA's Sun).
  const EarthRotation earth(setup_.gravity.epoch, true);
  const ChebyshevEphemeris sun(Body::sun, setup_.gravity.epoch);
  TheoryTracker theory(sim_);
  for (long long k = 0;; ++k) {
    double t_tu = 0.0;
    long long q = 0, i = 0;
    {
      std::lock_guard lock(mutex_);  // retime() may move later frames meanwhile
      if (k > last_index()) break;
      std::tie(q, i) = frame_of(k);
      t_tu = lattice_time(k);
    }
    const RunStatus status = sim_.advance_to(t_tu);
    std::vector<ParameterChange> changes;
    {
      std::unique_lock lock(mutex_);
      if (gated_ && i == 0) changed_.wait(lock, [&] { return stop_ || opened_ >= q; });
      if (stop_) return;
      passed_ = k + 1;  // from here on, changes go to later indices
      const auto [first, end] = scheduled_.equal_range(k);
      for (auto it = first; it != end; ++it) changes.push_back(std::move(it->second));
      scheduled_.erase(first, end);
    }
    if (status == RunStatus::ok)
      for (const ParameterChange& change : changes) sim_.apply(change);
    Snapshot s = simulation_snapshot(sim_, theory.update(sim_, !changes.empty()));
    s.final_state = status != RunStatus::ok;
    s.earth_angle_rad = earth.angle_rad(s.t_tu);
    s.sun_direction = sun.position(s.t_tu).normalized();
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [this] { return stop_ || queue_.size() < capacity_; });
    if (stop_) return;
    queue_.push_back(std::move(s));
    evaluations_ = sim_.force_evaluations();
    if (status != RunStatus::ok) {
      status_ = status;
      end_ = run_end(sim_, std::string(to_string(status)));
      return;
    }
    lock.unlock();
    changed_.notify_all();
  }
}

std::pair<long long, long long> SnapshotProducer::frame_of(long long k) const {
  if (first_index_.empty()) return {k / per_frame_, k % per_frame_};
  const auto it = std::upper_bound(first_index_.begin(), first_index_.end(), k) - 1;
  return {it - first_index_.begin(), k - *it};
}

long long SnapshotProducer::last_index() const {
  return first_index_.empty() ? (frames_ - 1) * per_frame_ : first_index_[static_cast<std::size_t>(frames_ - 1)];
}

long long SnapshotProducer::frame_index(long long q) const {
  if (first_index_.empty()) return q * per_frame_;
  std::lock_guard lock(mutex_);
  return first_index_.at(static_cast<std::size_t>(q));
}

bool SnapshotProducer::is_frame_index(long long k) const {
  if (first_index_.empty()) return k % per_frame_ == 0;
  std::lock_guard lock(mutex_);
  return std::binary_search(first_index_.begin(), first_index_.end(), k);
}

double SnapshotProducer::lattice_time(long long k) const {
  const auto [q, i] = frame_of(k);
  if (frame_times_tu_.empty()) {
    if (i == 0) return static_cast<double>(q) * frame_tu_;
    return trail_snapshot_time(static_cast<double>(q) * frame_tu_, frame_tu_, i, per_frame_, feed_tu_);
  }
  const double t0 = frame_times_tu_[static_cast<std::size_t>(q)];
  if (i == 0) return t0;
  const double t1 = frame_times_tu_[static_cast<std::size_t>(q + 1)];
  const long long per_frame = first_index_[static_cast<std::size_t>(q + 1)] - first_index_[static_cast<std::size_t>(q)];
  return trail_snapshot_time(t0, t1 - t0, i, per_frame, feed_tu_);
}

void SnapshotProducer::open_frame(long long q) {
  {
    std::lock_guard lock(mutex_);
    opened_ = std::max(opened_, q);
  }
  changed_.notify_all();
}

void SnapshotProducer::retime(long long from_frame, const std::vector<double>& times,
                              const std::vector<long long>& per_frame) {
  std::lock_guard lock(mutex_);
  if (!gated_ || frame_times_tu_.empty() || from_frame < 1 || from_frame - 1 <= opened_)
    throw std::logic_error("snapshot producer: frame " + std::to_string(from_frame) + " can no longer be moved");
  if (times.size() != frame_times_tu_.size() || per_frame.size() != frame_times_tu_.size())
    throw std::invalid_argument("snapshot producer: retime needs one time and one snapshot count per frame");
  const auto from = static_cast<std::size_t>(from_frame);
  for (std::size_t q = from; q < times.size(); ++q)
    if (!std::isfinite(times[q]) || times[q] < (q == from ? frame_times_tu_[q - 1] : times[q - 1]))
      throw std::invalid_argument("snapshot producer: frame times must be finite and non-decreasing (frame " +
                                  std::to_string(q) + ")");
  // The simulation thread reads lattice times under this mutex, and frame from_frame - 1's
  // trail only after that frame is released, so nothing it has used moves.
  std::copy(times.begin() + static_cast<std::ptrdiff_t>(from), times.end(),
            frame_times_tu_.begin() + static_cast<std::ptrdiff_t>(from));
  for (std::size_t q = from - 1; q < per_frame.size(); ++q)
    first_index_[q + 1] = first_index_[q] + std::max<long long>(per_frame[q], 1);
}

std::optional<Snapshot> SnapshotProducer::next() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !queue_.empty() || done_; });
  if (queue_.empty()) {
    if (error_) std::rethrow_exception(error_);
    return std::nullopt;
  }
  Snapshot s = std::move(queue_.front());
  queue_.pop_front();
  lock.unlock();
  changed_.notify_all();
  return s;
}

void SnapshotProducer::check(const ParameterChange& change) const {
  // What decides validity (check_change) is never altered by a change, so the set-up's own
  // descriptions serve, with no lock and no look at the simulation thread's current ones.
  check_change(change, setup_.gravity, setup_.thrust, setup_.initial.size());
}

void SnapshotProducer::schedule(long long index, ParameterChange change) {
  if (index < 0)
    throw std::invalid_argument("cannot schedule a change at lattice index " + std::to_string(index) + " (< 0)");
  check(change);
  std::lock_guard lock(mutex_);
  if (index < passed_)
    throw std::invalid_argument("cannot schedule a change at lattice index " + std::to_string(index) +
                                ": the simulation has passed index " + std::to_string(passed_ - 1));
  scheduled_.emplace(index, std::move(change));
}

long long SnapshotProducer::submit_asap(ParameterChange change) {
  check(change);
  std::lock_guard lock(mutex_);
  scheduled_.emplace(passed_, std::move(change));
  return passed_;
}

RunEnd SnapshotProducer::end() const {
  std::lock_guard lock(mutex_);
  return end_;
}

RunStatus SnapshotProducer::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

std::uint64_t SnapshotProducer::force_evaluations() const {
  std::lock_guard lock(mutex_);
  return evaluations_;
}

}  // namespace ff

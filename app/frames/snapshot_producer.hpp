#pragma once
// The simulation thread: advances a Simulation through a fixed lattice of times and
// publishes an immutable Snapshot at each into a bounded queue, which the render thread drains.
// The simulation never looks at the consumer: the lattice is fixed in advance, so whether and
// how fast frames are drawn changes no bit of the trajectory. The queue is bounded (the producer
// waits when it is full), so memory stays flat.
//
// Parameter changes are tied to lattice indices, never to wall time: a change scheduled at index
// k is applied by the simulation thread right after it has computed the state at index k and
// before it advances past it (Simulation::apply), so a scripted change gives the same trajectory
// whatever the thread timing. Snapshot k already carries the parameters in force after it.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>
#include <vector>

#include "app/run/run_end.hpp"
#include "sim/simulation.hpp"
#include "sim/snapshot.hpp"

namespace ff {

// The snapshot of `sim`'s current state: t, r, v, the pairs' diagnostics, the parameters in force
// (thrust law, thrusters, gravity model) and the theory of the parameters in force. The caller
// dresses it (Earth angle, Sun direction) and sets time_scale where it has one. Shared by
// SnapshotProducer and LiveProducer.
Snapshot simulation_snapshot(const Simulation& sim, const SnapshotTheory& theory);

// The theory of the pair (1, 2) from `sim`'s current state and parameters (predict_setup_theta):
// computed at the start and after each parameter change, not per snapshot.
SnapshotTheory snapshot_theory(const Simulation& sim);

// The theory of the parameters in force, for a producer thread: computed at the start, and again
// after the producer applied a change or the schedule applied one inside advance_to.
class TheoryTracker {
 public:
  explicit TheoryTracker(const Simulation& sim)
      : theory_(snapshot_theory(sim)), scheduled_applied_(sim.scheduled_changes_applied()) {}
  // applied: the producer applied a parameter change since the last call.
  const SnapshotTheory& update(const Simulation& sim, bool applied) {
    if (applied || sim.scheduled_changes_applied() != scheduled_applied_) {
      theory_ = snapshot_theory(sim);
      scheduled_applied_ = sim.scheduled_changes_applied();
    }
    return theory_;
  }

 private:
  SnapshotTheory theory_;
  std::size_t scheduled_applied_;
};

// A change and the lattice index it is applied at.
struct ScheduledChange {
  long long index = 0;
  ParameterChange change;
};

class SnapshotProducer {
 public:
  // Snapshots at t = q * frame_tu + i * (frame_tu / per_frame), q = 0..frames - 1, i = 0..per_frame - 1
  // (the last frame has i = 0 only): frame times are exactly q * frame_tu, as a run sampled every
  // frame_tu computes them, and the snapshots in between feed the trails. Snapshot number
  // k = q * per_frame + i is lattice index k. `schedule` holds changes known in advance (e.g. a
  // script's), checked like schedule() before the thread starts, so index 0 can be targeted.
  // feed_tu: the trails' length; where frames are further apart, the snapshots between them cover
  // only the last feed_tu before the next frame (trail_snapshot_time, render_pipeline.hpp).
  SnapshotProducer(const SimulationSetup& setup, double frame_tu, long long per_frame, long long frames,
                   std::size_t capacity = kDefaultCapacity, const std::vector<ScheduledChange>& schedule = {},
                   double feed_tu = std::numeric_limits<double>::infinity());
  // Frames at the given times instead (a replay's time-scale changes and pauses), non-decreasing
  // and finite, at least one (else std::invalid_argument): frame q at frame_times_tu[q], its
  // per_frame[q] (>= 1; one entry per frame) snapshots evenly between frame_times_tu[q] and
  // frame_times_tu[q + 1] (all at the same time while paused), so the trail's density can follow
  // the time-scale as live mode's does. `gated`: the simulation thread waits at each frame's index until
  // open_frame() has released that frame, so changes for frame q + 1 can be scheduled while frame q
  // is drawn (a replay's overlay input), whatever the thread timing.
  SnapshotProducer(const SimulationSetup& setup, std::vector<double> frame_times_tu, std::vector<long long> per_frame,
                   std::size_t capacity, const std::vector<ScheduledChange>& schedule, bool gated,
                   double feed_tu = std::numeric_limits<double>::infinity());
  static constexpr std::size_t kDefaultCapacity = 256;
  ~SnapshotProducer();  // stops and joins the thread
  SnapshotProducer(const SnapshotProducer&) = delete;
  SnapshotProducer& operator=(const SnapshotProducer&) = delete;

  // The next snapshot in time order; nullopt once the lattice is done or the run stopped. When
  // the simulation thread failed (e.g. a gravity field file that became unreadable), rethrows its
  // exception after the snapshots made before it.
  std::optional<Snapshot> next();
  // After next() returned nullopt: how the run ended, and the last good state.
  RunStatus status() const;
  // How the simulation ended (status "ok" while it runs), with the located event if there is one.
  RunEnd end() const;
  std::uint64_t force_evaluations() const;

  // Applies `change` at lattice index `index` (changes at one index apply in the order they were
  // scheduled). Throws std::invalid_argument when the simulation thread has already passed that
  // index (applying it later would make the trajectory depend on timing), or when the change
  // cannot be applied to this set-up (check_change). An index after the last is never applied.
  void schedule(long long index, ParameterChange change);
  // Schedules `change` at the first index the simulation thread has not yet passed, and returns
  // that index (for live input, to be logged so a replay can schedule it at the same index). The
  // simulation runs ahead of the display by up to `capacity` snapshots, so the change shows up
  // that many snapshots after the frame on screen. Throws std::invalid_argument as schedule().
  long long submit_asap(ParameterChange change);
  // The lattice index of frame q (its first snapshot).
  long long frame_index(long long q) const;
  // Whether lattice index k is a frame's first snapshot (the others only feed the trails).
  bool is_frame_index(long long k) const;
  // Gated producers: every change for frames up to q has been scheduled; the simulation thread may
  // apply frame q's changes and go on to frame q + 1's index. Ungated ones ignore it.
  void open_frame(long long q);
  // Gated producers with frame times: frames from `from_frame` on move to times[from_frame..], and
  // the snapshots from frame from_frame - 1 on become per_frame[from_frame - 1..] (a time-scale
  // the overlay changed while frame from_frame - 2 was drawn, effective from frame from_frame - 1
  // on). Only frames the thread cannot have looked at yet may move: from_frame - 1 must not be
  // released (std::logic_error otherwise); times must keep the frames non-decreasing
  // (std::invalid_argument). Both vectors hold one entry per frame.
  void retime(long long from_frame, const std::vector<double>& times, const std::vector<long long>& per_frame);

 private:
  void produce();
  void run_lattice();
  void check(const ParameterChange& change) const;

  SimulationSetup setup_;
  Simulation sim_;
  // Under mutex_: lattice index k's frame q and place i in it, and its time.
  std::pair<long long, long long> frame_of(long long k) const;
  double lattice_time(long long k) const;
  long long last_index() const;

  double frame_tu_;
  double feed_tu_;
  std::vector<double> frame_times_tu_;  // empty: frame q at q * frame_tu_
  std::vector<long long> first_index_;  // with frame times: frame q's first lattice index (and one past the end)
  long long per_frame_, frames_;
  bool gated_ = false;
  long long opened_ = -1;  // gated: the last frame released by open_frame
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Snapshot> queue_;
  std::multimap<long long, ParameterChange> scheduled_;  // by index; equal keys keep their order
  long long passed_ = 0;      // indices below this have been applied (or are being applied) already
  std::exception_ptr error_;  // what stopped the simulation thread, rethrown by next()
  bool done_ = false, stop_ = false;
  RunStatus status_ = RunStatus::ok;
  RunEnd end_;
  std::uint64_t evaluations_ = 0;
  std::thread thread_;
};

}  // namespace ff

#pragma once
// The simulation thread of `formflight live`: a frame lattice whose step follows the time-scale.
//
// Frame q is at t_q = t_k + (q - k) * dt, where k is the last frame at which the time-scale
// changed (k = 0, t_0 = 0 at the start) and dt = time_scale_s / fps / time_unit_s is the simulated
// time per frame; while the time-scale stays put this is exactly SnapshotProducer's lattice
// (t = q * frame_tu). Between frames q and q + 1 there are per_frame - 1 trail snapshots at
// t_q + i * (dt / per_frame), per_frame = trail_snapshots_per_frame(initial, dt).
//
// Changes (parameter changes and time-scale changes) are applied at frame boundaries only: a change
// for frame m is applied right after the state at t_m is computed, before anything later (the
// snapshot of frame m already carries it; a new time-scale sets the step from frame m on). submit()
// picks the first frame >= `earliest` that the thread has not begun, and returns it, so a live
// change lands on a frame that a replay can name ("applied" lines). Whether and how fast frames are
// consumed changes no bit of the trajectory: it depends only on the changes and their frames.
//
// Lockstep with the display, one frame ahead: the thread computes the state at t_{q+1} (and the
// trail towards it) while the display draws frame q, but takes the changes of frame q + 1 only
// after the display has called finish_frame(q). So a change made while drawing frame q (the
// overlay's answer to that frame's input) always lands on frame q + 1, as the replay format's
// semantics ask, and the simulation is never more than one frame ahead of the picture.
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "sim/simulation.hpp"
#include "sim/snapshot.hpp"

namespace ff {

// What happens at one frame boundary; either part may be absent.
struct LiveChange {
  std::optional<ParameterChange> parameters;
  std::optional<double> time_scale;  // simulated seconds per wall second, > 0
};

// One frame: the trail snapshots since the previous frame (in time order), then the frame's own.
struct LiveFrameSnapshots {
  long long frame = 0;
  std::vector<Snapshot> trail;
  Snapshot snapshot;  // snapshot.time_scale: the time-scale in force from this frame on
};

class LiveProducer {
 public:
  // fps > 0: frames per wall second; time_scale > 0: simulated s per wall s.
  // Throws std::invalid_argument for values out of range.
  LiveProducer(const SimulationSetup& setup, double fps, double time_scale);
  ~LiveProducer();  // stops and joins the thread
  LiveProducer(const LiveProducer&) = delete;
  LiveProducer& operator=(const LiveProducer&) = delete;

  // The next frame; nullopt after the run stopped (a physical event: see status()) or stop().
  // Rethrows the simulation thread's exception after the frames made before it.
  std::optional<LiveFrameSnapshots> next();
  // Applies `change` at the first frame >= earliest that the simulation has not begun and returns
  // that frame. Throws std::invalid_argument (check_change; a non-positive time-scale) before
  // anything is scheduled.
  long long submit(long long earliest, LiveChange change);
  // The display has drawn frame q and made its changes: the thread may take frame q + 1's changes
  // and go on. Call once per frame, in order, after next() returned frame q.
  void finish_frame(long long q);
  void stop();
  RunStatus status() const;

  // Simulated time per frame (tu) for a time-scale: time_scale_s / fps / time_unit_s.
  static double frame_tu(double time_scale, double fps);

 private:
  void produce();
  void run_frames();
  Snapshot snapshot_of(double time_scale) const;  // the current state, with the time-scale in force

  SimulationSetup setup_;
  Simulation sim_;
  SnapshotTheory theory_;  // of the parameters in force (the producer thread's)
  double fps_, time_scale_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<LiveFrameSnapshots> queue_;
  std::multimap<long long, LiveChange> scheduled_;  // by frame; equal keys keep their order
  long long begun_ = 0;                             // frames below this have taken their changes
  long long finished_ = -1;                         // the last frame the display has finished
  std::exception_ptr error_;
  bool done_ = false, stop_ = false;
  RunStatus status_ = RunStatus::ok;
  std::thread thread_;
};

}  // namespace ff

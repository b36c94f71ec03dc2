#pragma once
// Wall-clock pacing of the live frame loop: frame q is due at base_s + (q - base_frame) / fps.
// The loop sleeps until a frame is due, so the lattice (and with it the simulation, which runs a
// bounded number of frames ahead) advances in real time at the time-scale. When a frame is
// finished more than max_lag_frames periods after it was due (the machine was busy, the renderer is
// slower than fps), the schedule is rebased to now instead of rushing through the backlog: the
// simulation then runs slower than real time for a moment, and never bursts.
// Pure logic on times in seconds (any monotonic clock), so it is tested without sleeping.
namespace ff {

class LivePacer {
 public:
  // fps > 0 (frames per wall second); max_lag_frames >= 0; start_s: when frame 0 is due.
  LivePacer(double fps, double start_s, double max_lag_frames = 2.0);

  // Seconds to wait at `now_s` before the next frame may be drawn (0 when it is due or late).
  // When the next frame is late by more than max_lag_frames periods, rebases (the next frame is due
  // now) and returns 0.
  double wait_s(double now_s);
  // The next frame has been drawn.
  void advance() { ++next_frame_; }

  long long next_frame() const { return next_frame_; }
  double due_s() const;                           // when the next frame is due
  long long rebases() const { return rebases_; }  // how often the schedule was given up

 private:
  double period_s_, max_lag_s_;
  double base_s_;
  long long base_frame_ = 0, next_frame_ = 0, rebases_ = 0;
};

}  // namespace ff

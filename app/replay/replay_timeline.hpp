#pragma once
// A replay script resolved against its scenario (docs/REPLAY.md): how many frames, the simulated
// time of every frame (time-scale changes and pauses included), and what happens at each frame,
// with @t stamps rounded up to frames and ramps expanded into one `set` per frame. Everything
// the scenario decides is checked here, before anything runs: a thruster that does not exist,
// harmonics without a field file, a law the coupling does not admit, a stamp past the end or a
// time the run never reaches. Errors throw ReplayError at the statement.
#include <map>
#include <optional>
#include <vector>

#include "app/replay/replay_script.hpp"
#include "app/scenario/scenario.hpp"
#include "sim/simulation.hpp"

namespace ff {

// The frame times: a time-scale set or a pause at frame q governs the interval from frame q to
// q + 1 on. Times are taken from the start of the current rate (its anchor frame),
// t_q = t_anchor + (q - anchor) * rate with rate = S / fps / units::time_unit_s (tu per frame for
// S simulated seconds per video second), so they do not drift over many frames; live mode's
// lattice (app/live/live_producer.hpp) is computed by the same expressions, bit for bit.
class ReplayFrameClock {
 public:
  ReplayFrameClock() = default;
  ReplayFrameClock(long long frames, double time_per_frame_tu, int fps)
      : frames_(frames), fps_(fps), initial_tu_(time_per_frame_tu) {}

  // From frame q on, S = seconds_per_second (> 0) simulated seconds per video second.
  void set_time_scale(long long q, double seconds_per_second);
  void pause(long long q) { changes_[q].push_back({{}, 0.0, true}); }
  void resume(long long q) { changes_[q].push_back({{}, 0.0, false}); }

  // Fills times() and scales() from the changes made so far.
  void compute();
  // The first frame q >= from whose time is >= t_tu, with the changes made so far (later
  // statements sit at the current frame or after it, so they cannot move an answer at or after
  // the current frame; an answer before it is an error of the caller's); nullopt when none.
  std::optional<long long> first_frame_at(double t_tu, long long from);

  const std::vector<double>& times() const { return times_; }    // per frame, tu
  const std::vector<double>& scales() const { return scales_; }  // per frame, the S in force
  const std::vector<double>& rates() const { return rates_; }    // per frame, the tu per frame in force (pauses aside)

 private:
  struct Change {
    std::optional<double> rate_tu;
    double seconds_per_second = 0.0;  // with rate_tu
    std::optional<bool> paused;
  };
  long long frames_ = 0;
  int fps_ = 30;
  double initial_tu_ = 1.0;
  std::map<long long, std::vector<Change>> changes_;
  std::vector<double> times_, scales_, rates_;
};

struct ReplayFrame {
  // In file order: set (ramps expanded: their steps carry the ramp's position), pause, resume,
  // snapshot, chapter, input, click, drag. In recordings, `applied` lines that follow a `set` of
  // the same frame are attached to it (echo) and the others are in `overlay_applied`.
  std::vector<ReplayStatement> statements;
  std::vector<std::optional<ReplayStatement>> echo;  // parallel to statements
  std::vector<ReplayStatement> overlay_applied;      // changes the overlay made in this frame (take effect at the next)
};

struct ReplayTimeline {
  ReplayScript script;
  Scenario scenario;
  SimulationSetup setup;
  long long frames = 0;
  std::vector<double> frame_times_tu;  // per frame
  std::vector<double> time_scale;      // per frame: simulated seconds per video second in force (display)
  ReplayFrameClock clock;              // what made frame_times_tu (before a --frames cut), for the overlay's changes
  double initial_time_per_frame_tu = 0.0;
  std::map<long long, ReplayFrame> at;  // frames with anything to do
  bool recording = false;               // the script holds `applied` lines
};

// Reads the scenario (ScenarioError on a bad one) and resolves the script.
// size_override replaces the header's size; frames_override (>= 1) keeps only the first frames of
// the timeline (checked in full first; a larger value changes nothing).
ReplayTimeline resolve_replay(ReplayScript script, const std::filesystem::path& asset_dir,
                              std::optional<std::pair<int, int>> size_override = std::nullopt,
                              std::optional<long long> frames_override = std::nullopt);

}  // namespace ff

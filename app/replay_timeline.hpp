#pragma once
// A replay script resolved against its scenario (docs/REPLAY.md): how many frames, the simulated
// time of every frame (time-scale changes and pauses included), and what happens at each frame,
// with @t stamps rounded up to frames and ramps expanded into one `set` per frame. Everything
// the scenario decides is checked here, before anything runs: a thruster that does not exist,
// harmonics without a field file, a law the coupling does not admit, a stamp past the end or a
// time the run never reaches. Errors throw ReplayError at the statement.
#include <map>
#include <vector>

#include "app/replay_script.hpp"
#include "app/scenario.hpp"
#include "sim/simulation.hpp"

namespace ff {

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

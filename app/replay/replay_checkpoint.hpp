#pragma once
// Checkpoints of `formflight replay` into a PNG folder (docs/REPLAY.md, "Interrupting and
// resuming"): DIR/checkpoint.ffck holds the command line that matters for the output (replay
// file, size, frame count, frames folder, record file, GL back-end) and how many frames are on
// disk, with their image hashes. The input hash covers the replay file, its scenario and, with
// harmonics, the gravity field file, so that a changed input is refused.
//
// A resume runs the replay again from frame 0 and writes only the frames after the checkpoint:
// the frames before it are computed, drawn and checked against their saved image hashes. This
// is exact by construction (the simulation thread, the trails, the Hill panel, the overlay's strip
// chart and its ImGui widget state, drags in progress, the time-scale clock and the recorder all
// go through the same steps), at the cost of redrawing the frames before the checkpoint; what it
// saves is their PNG encoding and writing (docs/REPLAY.md gives the measured share).
#include <cstdint>
#include <filesystem>
#include <string>

#include "app/frames/frames_checkpoint.hpp"
#include "app/replay/replay_timeline.hpp"

namespace ff {

struct ReplayCheckpointOptions {
  std::string file;      // the replay file as given
  std::string size;      // --size as given ("" = the header's)
  long long frames = 0;  // --frames (0 = the header's)
  std::string frames_dir, record, gl;
};

struct ReplayCheckpointState {
  ReplayCheckpointOptions options;
  FramesOnDisk frames;
};

// FNV-1a 64 of the replay file, its scenario and the gravity field file it uses (if any).
// Throws IoError when one cannot be read.
std::uint64_t replay_input_hash(const ReplayTimeline& timeline);

// Written atomically to frames_checkpoint_path(out_dir). Throws IoError.
void write_replay_checkpoint(const std::filesystem::path& out_dir, const ReplayCheckpointState& state,
                             std::uint64_t input_hash);
// Throws CheckpointError (missing, damaged, another command or version). The input hash is
// returned for require_same_inputs once the timeline is resolved.
ReplayCheckpointState read_replay_checkpoint(const std::filesystem::path& out_dir, std::uint64_t& input_hash);

}  // namespace ff

#pragma once
// Checkpoints of `formflight render` into a PNG folder (docs/RELIABILITY.md, "Other commands"):
// DIR/checkpoint.ffck holds the options that shape the output (scenario, size, frame rate, frame
// count and time per frame as resolved, Hill layout and centre, camera, layers, overlay, GL back-end,
// --frames-dir and --timeseries) and the frames on disk with their image hashes
// (app/frames/frames_checkpoint.hpp). The input hash covers the scenario and, with harmonics, the
// gravity field file, so that a changed input is refused.
#include <cstdint>
#include <filesystem>
#include <string>

#include "app/frames/frames_checkpoint.hpp"
#include "render/render_settings.hpp"
#include "sim/simulation.hpp"

namespace ff {

struct RenderCheckpointOptions {
  std::string scenario_path;  // as first given
  std::string size;           // WIDTHxHEIGHT
  long long fps = 0, frames = 0;
  double time_per_frame_tu = 0.0;  // as resolved (bit for bit)
  std::string layout, hill_centre, camera, gl;
  bool no_overlay = false;
  std::string frames_dir, timeseries;  // "" = none
  render::ViewLayers layers;
};

struct RenderCheckpointState {
  RenderCheckpointOptions options;
  FramesOnDisk frames;
};

// FNV-1a 64 of the scenario file and the gravity field file it uses (if any). Throws IoError.
std::uint64_t render_input_hash(const std::filesystem::path& scenario_path, const SimulationSetup& setup);

// Written atomically to frames_checkpoint_path(out_dir). Throws IoError.
void write_render_checkpoint(const std::filesystem::path& out_dir, const RenderCheckpointState& state,
                             std::uint64_t input_hash);
// Throws CheckpointError (missing, damaged, another command or version). The input hash is
// returned for require_same_inputs once the scenario is loaded.
RenderCheckpointState read_render_checkpoint(const std::filesystem::path& out_dir, std::uint64_t& input_hash);

}  // namespace ff

// Checkpoints of `formflight replay` (see replay_checkpoint.hpp).
#include "app/replay/replay_checkpoint.hpp"

#include "app/io/checkpoint.hpp"
#include "sim/state_stream.hpp"

namespace ff {

std::uint64_t replay_input_hash(const ReplayTimeline& timeline) {
  std::vector<std::filesystem::path> files = {timeline.script.file, timeline.script.header.scenario};
  if (!timeline.setup.gravity.field_path.empty()) files.emplace_back(timeline.setup.gravity.field_path);
  return checkpoint_input_hash(files);
}

void write_replay_checkpoint(const std::filesystem::path& out_dir, const ReplayCheckpointState& state,
                             std::uint64_t input_hash) {
  const ReplayCheckpointOptions& o = state.options;
  write_frames_checkpoint(out_dir, "replay", input_hash, o.file, state.frames, [&](StateWriter& w) {
    w.text(o.file);
    w.text(o.size);
    w.i64(o.frames);
    w.text(o.frames_dir);
    w.text(o.record);
    w.text(o.gl);
  });
}

ReplayCheckpointState read_replay_checkpoint(const std::filesystem::path& out_dir, std::uint64_t& input_hash) {
  ReplayCheckpointState state;
  ReplayCheckpointOptions& o = state.options;
  state.frames = read_frames_checkpoint(out_dir, "replay", input_hash, [&](StateReader& r) {
    o.file = r.text();
    o.size = r.text();
    o.frames = r.i64();
    o.frames_dir = r.text();
    o.record = r.text();
    o.gl = r.text();
  });
  return state;
}

}  // namespace ff

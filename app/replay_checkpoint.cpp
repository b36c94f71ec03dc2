// Checkpoints of `formflight replay` (see replay_checkpoint.hpp).
#include "app/replay_checkpoint.hpp"

#include "app/checkpoint_file.hpp"
#include "sim/state_stream.hpp"

namespace ff {

std::uint64_t replay_input_hash(const ReplayTimeline& timeline) {
  std::vector<std::filesystem::path> files = {timeline.script.file, timeline.script.header.scenario};
  if (!timeline.setup.gravity.field_path.empty()) files.emplace_back(timeline.setup.gravity.field_path);
  return checkpoint_input_hash(files);
}

void write_replay_checkpoint(const std::filesystem::path& out_dir, const ReplayCheckpointState& state,
                             std::uint64_t input_hash) {
  StateWriter w;
  w.tag("replay");
  const ReplayCheckpointOptions& o = state.options;
  w.text(o.file);
  w.text(o.size);
  w.i64(o.frames);
  w.text(o.frames_dir);
  w.text(o.record);
  w.text(o.gl);
  write_frames_on_disk(w, state.frames);
  w.tag("end");
  write_checkpoint(frames_checkpoint_path(out_dir), {"replay", input_hash, o.file, w.bytes()});
}

ReplayCheckpointState read_replay_checkpoint(const std::filesystem::path& out_dir, std::uint64_t& input_hash) {
  const std::filesystem::path file = frames_checkpoint_path(out_dir);
  const Checkpoint c = read_checkpoint(file, "replay");
  input_hash = c.input_hash;
  ReplayCheckpointState state;
  try {
    StateReader r(c.payload);
    r.tag("replay");
    ReplayCheckpointOptions& o = state.options;
    o.file = r.text();
    o.size = r.text();
    o.frames = r.i64();
    o.frames_dir = r.text();
    o.record = r.text();
    o.gl = r.text();
    state.frames = read_frames_on_disk(r);
    r.tag("end");
  } catch (const StateFormatError& e) {
    throw CheckpointError(file.string() + ": " + e.what());
  }
  return state;
}

}  // namespace ff

// `formflight replay FILE.replay --out DIR|FILE.mp4`: plays a replay file headless
// (docs/REPLAY.md). Bad lines are reported before anything runs (exit 2, no output).
// `formflight replay --resume DIR`: continues a replay into a PNG folder that was interrupted
// (SIGINT/SIGTERM: exit 130/143 after a checkpoint) or killed (app/replay/replay_checkpoint.hpp).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/cli/long_command.hpp"
#include "app/frames/frame_sink.hpp"
#include "app/frames/frame_size.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/checkpoint.hpp"
#include "app/io/interrupt_guard.hpp"
#include "app/replay/replay_checkpoint.hpp"
#include "app/replay/replay_parser.hpp"
#include "app/replay/replay_runner.hpp"
#include "app/replay/replay_timeline.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"

namespace ff {

namespace {

struct ReplayCommandOptions {
  std::string file, size;
  long long frames = 0;  // 0: the header's
  bool hash = false;
  ReplayRunOptions run;
  std::string out, frames_dir, record;
  std::string resume;              // --resume DIR
  double checkpoint_every_s = 10;  // wall seconds between checkpoints (PNG output); 0: only on SIGINT/SIGTERM
};

const LongCommand kReplayCommand("replay");

// The command line, or the checkpoint of --resume, whose options shape the output.
int read_replay_options(ReplayCommandOptions& o, ReplayCheckpointState& resumed, std::uint64_t& checkpoint_hash) {
  if (!o.resume.empty()) {
    o.out = kReplayCommand.output_folder(o.out, o.resume, "");
    resumed = read_replay_checkpoint(o.resume, checkpoint_hash);
    if (!o.file.empty() && o.file != resumed.options.file)
      throw std::invalid_argument("the checkpoint in " + o.resume + " is of " + resumed.options.file + ", not " +
                                  o.file);
    o.file = resumed.options.file;
    o.size = resumed.options.size;
    o.frames = resumed.options.frames;
    o.frames_dir = resumed.options.frames_dir;
    o.record = resumed.options.record;
    o.run.gl = resumed.options.gl;
  } else {
    if (o.file.empty()) throw std::invalid_argument("a replay file is required (or --resume DIR)");
    if (o.out.empty()) throw std::invalid_argument("--out DIR|FILE.mp4 is required (or --resume DIR)");
    check_output_path(o.out, "--out");
  }
  if (!(o.checkpoint_every_s >= 0.0)) throw std::invalid_argument("--checkpoint-every must be >= 0 seconds");
  return kExitOk;
}

// The replay file, resolved against its scenario and the options; a resume checks its inputs, a
// new replay its outputs.
int read_replay_timeline(const ReplayCommandOptions& o, const ReplayRunOptions& run, std::uint64_t checkpoint_hash,
                         ReplayTimeline& timeline) {
  std::optional<std::pair<int, int>> size;
  if (!o.size.empty()) size = parse_frame_size(o.size);
  timeline = resolve_replay(parse_replay_file(o.file), asset_directory(), size,
                            o.frames > 0 ? std::optional<long long>(o.frames) : std::nullopt);
  if (!o.resume.empty())
    require_same_inputs({"replay", checkpoint_hash, o.file, ""}, replay_input_hash(timeline),
                        frames_checkpoint_path(o.resume));
  else check_replay_outputs(timeline, run);
  return kExitOk;
}

// Plays the replay into its outputs; PNG output is checkpointed (every checkpoint_every_s of wall
// time and on SIGINT/SIGTERM; an MP4 cannot be appended to, docs/REPLAY.md).
int play(const ReplayCommandOptions& o, const ReplayTimeline& timeline, ReplayRunOptions run,
         const ReplayCheckpointState& resumed) {
  const bool checkpointed = !is_video_path(o.out);
  std::optional<InterruptGuard> interrupts;
  std::uint64_t input_hash = 0;
  ReplayCheckpointState state;
  FrameCheckpointer checkpointer(o.checkpoint_every_s, resumed.frames.frames_done, [&](const FramesOnDisk& on_disk) {
    state.frames = on_disk;
    write_replay_checkpoint(o.out, state, input_hash);
  });
  if (checkpointed) {
    interrupts.emplace();
    state.options = {o.file, o.size, o.frames, o.frames_dir, o.record, o.run.gl};
    run.resume_from = resumed.frames.frames_done;
    run.resume_image_hashes = resumed.frames.image_hashes;
    run.frame_written = [&](long long frames, const std::vector<std::uint64_t>& hashes) {
      checkpointer.frame_written(frames, hashes);
    };
  }
  try {
    if (checkpointed) input_hash = replay_input_hash(timeline);
    if (checkpointed && o.resume.empty()) {
      // At once, so that `--resume DIR` works from the start (a replay with no frame on disk yet
      // just starts again) and a stale checkpoint of a --force run is replaced.
      std::filesystem::create_directories(o.out);
      write_replay_checkpoint(o.out, state, input_hash);
    }
    const ReplayResult result = run_replay(timeline, run);
    // Every frame is on disk: the checkpoint goes (a kill just before this resumes and rewrites nothing).
    if (checkpointed) remove_frames_checkpoint(o.out);
    for (const auto& w : result.warnings) std::fprintf(stderr, "formflight replay: %s\n", w.c_str());
    if (o.hash) std::fputs(hash_lines(result).c_str(), stdout);
    if (result.status != RunStatus::ok) {
      std::fprintf(stderr, "the simulation stopped: %s (the replay ends at the last good state)\n",
                   std::string(to_string(result.status)).c_str());
      return kExitPhysicalEvent;
    }
    return kExitOk;
  } catch (const FramesInterrupted& e) {
    return kReplayCommand.interrupted(e.signal, frames_interrupted_state(e), o.out);
  } catch (const ReplayError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    return kReplayCommand.io_failure(e.what(), checkpointed && frames_checkpoint_kept(o.out), o.out);
  }
}

int replay(const ReplayCommandOptions& given) {
  ReplayCommandOptions o = given;
  ReplayCheckpointState resumed;
  std::uint64_t checkpoint_hash = 0;
  if (const int code =
          kReplayCommand.read_inputs<ScenarioError>([&] { return read_replay_options(o, resumed, checkpoint_hash); }))
    return code;
  ReplayRunOptions run = o.run;
  run.out = o.out;
  run.frames_dir = o.frames_dir;
  run.record = o.record;
  ReplayTimeline timeline;
  if (const int code = kReplayCommand.read_inputs<SourceError>(
          [&] { return read_replay_timeline(o, run, checkpoint_hash, timeline); }))
    return code;
  return play(o, timeline, run, resumed);
}

}  // namespace

void add_replay_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<ReplayCommandOptions>();
  CLI::App* cmd =
      root.add_subcommand("replay", "play a replay file headless into PNG frames or an MP4 (docs/REPLAY.md)");
  cmd->add_option("replay", o->file, "replay file (with --resume: the checkpoint's)");
  cmd->add_option("--out", o->out, "a folder (PNG frames and snapshots) or FILE.mp4 (snapshots beside it)");
  cmd->add_option("--resume", o->resume,
                  "continue the interrupted replay into the PNG folder DIR (its checkpoint's options)");
  cmd->add_option("--checkpoint-every", o->checkpoint_every_s,
                  "PNG output: seconds of wall time between checkpoints (0: only on SIGINT/SIGTERM)")
      ->capture_default_str();
  cmd->add_option("--frames-dir", o->frames_dir, "also write PNG frames into this folder");
  cmd->add_option("--record", o->record, "write the normalized timeline of what was applied (a replay file)");
  cmd->add_flag("--hash", o->hash, "print the simulation and image hash of every frame on stdout");
  cmd->add_option("--size", o->size, "WIDTHxHEIGHT instead of the header's size");
  cmd->add_option("--frames", o->frames, "render only the first N frames (the whole replay is still checked)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--gl", o->run.gl, "osmesa | egl | automatic")
      ->capture_default_str()
      ->check(CLI::IsMember({"osmesa", "egl", "automatic"}));
  cmd->add_option("--crf", o->run.crf, "H.264 quality, 0..51")->capture_default_str();
  cmd->add_option("--preset", o->run.preset, "x264 preset")->capture_default_str();
  cmd->add_flag("--sequential", o->run.sequential, "draw and encode on one thread (the reference loop)");
  cmd->add_flag("--quiet", o->run.quiet, "no progress output");
  cmd->add_flag("--force", o->run.force, "overwrite existing outputs");
  cmd->callback([o, &exit_code] { exit_code = replay(*o); });
}

}  // namespace ff

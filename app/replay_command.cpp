// `formflight replay FILE.replay --out DIR|FILE.mp4`: plays a replay file headless
// (docs/REPLAY.md). Bad lines are reported before anything runs (exit 2, no output).
#include <cstdio>
#include <memory>
#include <string>

#include "app/atomic_file.hpp"
#include "app/commands.hpp"
#include "app/frame_size.hpp"
#include "app/replay_parser.hpp"
#include "app/replay_runner.hpp"
#include "app/replay_timeline.hpp"
#include "app/scenario_setup.hpp"

namespace ff {

namespace {

struct ReplayCommandOptions {
  std::string file, size;
  long long frames = 0;  // 0: the header's
  bool hash = false;
  ReplayRunOptions run;
  std::string out, frames_dir, record;
};

int replay(const ReplayCommandOptions& o) {
  ReplayTimeline timeline;
  ReplayRunOptions run = o.run;
  run.out = o.out;
  run.frames_dir = o.frames_dir;
  run.record = o.record;
  try {
    std::optional<std::pair<int, int>> size;
    if (!o.size.empty()) size = parse_frame_size(o.size);
    timeline = resolve_replay(parse_replay_file(o.file), asset_directory(), size,
                              o.frames > 0 ? std::optional<long long>(o.frames) : std::nullopt);
    check_replay_outputs(timeline, run);
  } catch (const SourceError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight replay: %s\n", e.what());
    return kExitBadInput;
  }
  try {
    const ReplayResult result = run_replay(timeline, run);
    for (const auto& w : result.warnings) std::fprintf(stderr, "formflight replay: %s\n", w.c_str());
    if (o.hash) std::fputs(hash_lines(result).c_str(), stdout);
    if (result.status != RunStatus::ok) {
      std::fprintf(stderr, "the simulation stopped: %s (the replay ends at the last good state)\n",
                   std::string(to_string(result.status)).c_str());
      return kExitPhysicalEvent;
    }
    return kExitOk;
  } catch (const ReplayError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight replay: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace

void add_replay_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<ReplayCommandOptions>();
  CLI::App* cmd = root.add_subcommand("replay", "play a replay file headless into PNG frames or an MP4 (docs/REPLAY.md)");
  cmd->add_option("replay", o->file, "replay file")->required();
  cmd->add_option("--out", o->out, "a folder (PNG frames and snapshots) or FILE.mp4 (snapshots beside it)")->required();
  cmd->add_option("--frames-dir", o->frames_dir, "also write PNG frames into this folder");
  cmd->add_option("--record", o->record, "write the normalized timeline of what was applied (a replay file)");
  cmd->add_flag("--hash", o->hash, "print the simulation and image hash of every frame on stdout");
  cmd->add_option("--size", o->size, "WIDTHxHEIGHT instead of the header's size");
  cmd->add_option("--frames", o->frames, "render only the first N frames (the whole replay is still checked)")->check(CLI::PositiveNumber);
  cmd->add_option("--gl", o->run.gl, "osmesa | egl | automatic")->capture_default_str()->check(CLI::IsMember({"osmesa", "egl", "automatic"}));
  cmd->add_option("--crf", o->run.crf, "H.264 quality, 0..51")->capture_default_str();
  cmd->add_option("--preset", o->run.preset, "x264 preset")->capture_default_str();
  cmd->add_flag("--sequential", o->run.sequential, "draw and encode on one thread (the reference loop)");
  cmd->add_flag("--quiet", o->run.quiet, "no progress output");
  cmd->add_flag("--force", o->run.force, "overwrite existing outputs");
  cmd->callback([o, &exit_code] { exit_code = replay(*o); });
}

}  // namespace ff

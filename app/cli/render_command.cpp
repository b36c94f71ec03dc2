// `formflight render SCENARIO.toml --out FILE.mp4|DIR`: the formation as an animation.
// The simulation thread (SnapshotProducer) publishes snapshots on a fixed lattice of times;
// RenderPipeline draws every frame-th one off screen on this thread and encodes on another.
// `formflight render --resume DIR`: continues a render into a PNG folder that was interrupted
// (SIGINT/SIGTERM: exit 130/143 after a checkpoint) or killed (app/frames/render_checkpoint.hpp): it
// renders again from frame 0, checks the frames on disk by their image hashes without writing
// them, and writes the rest. MP4 output is not resumable (an MP4 cannot be appended to).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include "app/cli/commands.hpp"
#include "app/frames/frame_sink.hpp"
#include "app/frames/frame_size.hpp"
#include "app/frames/png_sequence_writer.hpp"
#include "app/frames/render_checkpoint.hpp"
#include "app/frames/render_pipeline.hpp"
#include "app/frames/snapshot_producer.hpp"
#include "app/frames/video_writer.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/checkpoint.hpp"
#include "app/io/interrupt_guard.hpp"
#include "app/io/progress.hpp"
#include "app/run/run_end.hpp"
#include "app/run/timeseries_csv.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/overlay.hpp"
#include "sim/diagnostics/run_statistics.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

struct RenderOptions {
  std::string scenario_path, out, frames_dir, timeseries, size = "1280x720", gl = "automatic";
  std::string layout = "inset", hill_centre = "satellite1", camera = "formation", preset = "veryfast";
  int fps = 30, crf = 18;
  long long frames = 0;                         // 0: from --duration
  double duration_s = 10.0;                     // video length when --frames is not given
  double time_per_frame_tu = 0.0, speed = 0.0;  // 0: the scenario's duration spread over the frames
  bool quiet = false, force = false, stats = false, sequential = false, no_overlay = false;
  std::string resume;              // --resume DIR
  double checkpoint_every_s = 10;  // wall seconds between checkpoints (PNG output); 0: only on SIGINT/SIGTERM
};

// The options a checkpoint keeps, as resolved (frames and time per frame as numbers, so that a
// resume computes the same frame times bit for bit).
RenderCheckpointOptions checkpoint_options(const RenderOptions& o, long long frames, double time_per_frame_tu) {
  return {o.scenario_path, o.size,   o.fps, frames,       time_per_frame_tu, o.layout,
          o.hill_centre,   o.camera, o.gl,  o.no_overlay, o.frames_dir,      o.timeseries};
}

// A resume renders what the checkpoint describes: its options replace the command line's.
void adopt_checkpoint_options(RenderOptions& o, const RenderCheckpointOptions& c) {
  o.scenario_path = c.scenario_path;
  o.size = c.size;
  o.fps = static_cast<int>(c.fps);
  o.frames = c.frames;
  o.time_per_frame_tu = c.time_per_frame_tu;
  o.speed = 0.0;
  o.layout = c.layout;
  o.hill_centre = c.hill_centre;
  o.camera = c.camera;
  o.gl = c.gl;
  o.no_overlay = c.no_overlay;
  o.frames_dir = c.frames_dir;
  o.timeseries = c.timeseries;
}

render::RenderSettings settings_from(const RenderOptions& o) {
  render::RenderSettings s;
  std::tie(s.width_px, s.height_px) = parse_frame_size(o.size);
  s.hill_layout = o.layout == "split" ? render::HillLayout::split : render::HillLayout::inset;
  s.hill_centre = o.hill_centre == "barycentre" ? render::HillCentre::barycentre : render::HillCentre::satellite1;
  s.camera_target = o.camera == "earth" ? render::CameraTarget::earth : render::CameraTarget::formation;
  return s;
}

// Limits of the options (docs/RELIABILITY.md, "Limits"); each failure names the option.
// Sides are 2..16384 (parse_frame_size), so a frame's RGBA bytes (at most 2^30) fit in 32 bits.
// An H.264 frame holds at most 139264 macroblocks of 16x16 pixels (level 6.2, ITU-T H.264
// Table A-1), so larger MP4 frames are refused here rather than by the encoder.
constexpr long long kLargestVideoPixels = 139264LL * 256;
constexpr double kLongestRenderTu = 1e7;

std::string short_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

void check_render_limits(const RenderOptions& o, const render::RenderSettings& settings) {
  if (o.frames <= 0 && !(o.duration_s > 0.0 && o.duration_s <= 1e7 / o.fps))
    throw std::invalid_argument("--duration must be positive and give at most 1e7 frames, got " +
                                short_number(o.duration_s));
  if (o.time_per_frame_tu != 0.0 && !(o.time_per_frame_tu > 0.0 && std::isfinite(o.time_per_frame_tu)))
    throw std::invalid_argument("--time-per-frame must be a positive number of tu, got " +
                                short_number(o.time_per_frame_tu));
  if (o.speed != 0.0 && !(o.speed > 0.0 && std::isfinite(o.speed)))
    throw std::invalid_argument("--speed must be a positive number, got " + short_number(o.speed));
  const long long pixels = static_cast<long long>(settings.width_px) * settings.height_px;
  if (is_video_path(o.out) && pixels > kLargestVideoPixels)
    throw std::invalid_argument("--size " + o.size + ": " + std::to_string(pixels) +
                                " pixels per frame exceed H.264's largest frame (35651584 pixels, e.g. 8192x4352)");
}

int render_animation(const RenderOptions& given) {
  ignore_file_size_signal();  // a file-size limit is reported like a full disk (docs/RELIABILITY.md)
  RenderOptions o = given;
  const bool resuming = !o.resume.empty();
  RenderCheckpointState resumed;
  std::uint64_t checkpoint_hash = 0;
  try {
    if (resuming) {
      if (is_video_path(o.resume) || is_video_path(o.out))
        throw std::invalid_argument("MP4 output is not resumable (an MP4 cannot be appended to); render it again");
      if (!o.out.empty() && o.out != o.resume) throw std::invalid_argument("--out and --resume name different folders");
      resumed = read_render_checkpoint(o.resume, checkpoint_hash);
      if (!o.scenario_path.empty() && o.scenario_path != resumed.options.scenario_path)
        throw std::invalid_argument("the checkpoint in " + o.resume + " is of " + resumed.options.scenario_path +
                                    ", not " + o.scenario_path);
      o.out = o.resume;
      adopt_checkpoint_options(o, resumed.options);
    } else {
      if (o.scenario_path.empty()) throw std::invalid_argument("a scenario file is required (or --resume DIR)");
      if (o.out.empty()) throw std::invalid_argument("--out FILE.mp4|DIR is required (or --resume DIR)");
      check_output_path(o.out, "--out");
    }
    if (!(o.checkpoint_every_s >= 0.0)) throw std::invalid_argument("--checkpoint-every must be >= 0 seconds");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight render: %s\n", e.what());
    return kExitBadInput;
  }
  Scenario scenario;
  SimulationSetup setup;
  render::RenderSettings settings;
  long long frames = 0;
  double time_per_frame = 0.0;
  try {
    scenario = load_scenario(o.scenario_path, asset_directory());
    setup = simulation_setup(scenario);
    settings = settings_from(o);
    if (o.fps < 1 || o.fps > 240) throw std::invalid_argument("--fps must be 1..240");
    check_render_limits(o, settings);
    frames = o.frames > 0 ? o.frames : std::llround(o.duration_s * o.fps);
    if (frames < 1 || frames > 10'000'000) throw std::invalid_argument("the video needs 1 to 1e7 frames");
    time_per_frame = o.time_per_frame_tu > 0 ? o.time_per_frame_tu
                     : o.speed > 0           ? o.speed / o.fps / units::time_unit_s
                                             : scenario.run.duration_tu / static_cast<double>(frames);
    if (!(time_per_frame > 0.0) || !std::isfinite(time_per_frame)) throw std::invalid_argument("bad time per frame");
    if (!(static_cast<double>(frames) * time_per_frame <= kLongestRenderTu))
      throw std::invalid_argument("the frames span " + short_number(static_cast<double>(frames) * time_per_frame) +
                                  " tu of simulated time; at most 1e7 tu (the longest scenario duration)");
    if (resuming)
      require_same_inputs({"render", checkpoint_hash, o.scenario_path, ""}, render_input_hash(o.scenario_path, setup),
                          frames_checkpoint_path(o.resume));
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight render: %s\n", e.what());
    return kExitBadInput;
  }
  const std::filesystem::path out(o.out);
  // PNG output is checkpointed (every checkpoint_every_s of wall time and on SIGINT/SIGTERM).
  const bool checkpointed = !is_video_path(out);
  std::error_code ignored;
  if (!o.force && !resuming && checkpointed && std::filesystem::exists(frames_checkpoint_path(out), ignored)) {
    std::fprintf(
        stderr,
        "%s: holds an interrupted render (continue with: formflight render --resume %s, or start again with --force)\n",
        out.c_str(), out.c_str());
    return kExitBadInput;
  }
  // A resume continues its own outputs (the frames on disk; --timeseries is written whole at the end).
  if (!o.force && !resuming && std::filesystem::exists(out) &&
      (is_video_path(out) || !std::filesystem::is_empty(out))) {
    std::fprintf(stderr, "%s: output exists (use --force to overwrite)\n", out.c_str());
    return kExitBadInput;
  }
  // The other outputs obey the same rule.
  if (!o.force && !resuming && !o.frames_dir.empty() && std::filesystem::exists(o.frames_dir) &&
      !std::filesystem::is_empty(o.frames_dir, ignored)) {
    std::fprintf(stderr, "%s: output exists (use --force to overwrite)\n", o.frames_dir.c_str());
    return kExitBadInput;
  }
  if (!o.force && !resuming && !o.timeseries.empty() && std::filesystem::exists(o.timeseries)) {
    std::fprintf(stderr, "%s: output exists (use --force to overwrite)\n", o.timeseries.c_str());
    return kExitBadInput;
  }

  std::optional<InterruptGuard> interrupts;
  if (checkpointed) interrupts.emplace();
  try {
    std::uint64_t input_hash = 0;
    RenderCheckpointState state{checkpoint_options(o, frames, time_per_frame), {}};
    if (checkpointed) {
      input_hash = render_input_hash(o.scenario_path, setup);
      // At once, so that `--resume DIR` works from the start (a render with no frame on disk yet
      // just starts again) and a stale checkpoint of a --force render is replaced.
      if (!resuming) {
        std::filesystem::create_directories(out);
        write_render_checkpoint(out, state, input_hash);
      }
    }
    const long long resume_from = resumed.frames.frames_done;
    // Snapshots on a lattice fine enough for trails; every sub-th one is a frame.
    const long long sub = trail_snapshots_per_frame(setup.initial, time_per_frame);
    use_render_thread_defaults();
    auto context = render::make_gl_context(render::parse_gl_backend(o.gl), settings.width_px, settings.height_px);
    render::FrameRenderer renderer(*context, settings, render::default_render_assets());
    for (const auto& w : renderer.warnings()) std::fprintf(stderr, "formflight render: %s\n", w.c_str());
    // The overlay shows the run's state and parameters; `render` has no input, so it makes no
    // changes, but any it returned would go to the simulation at the first index not yet passed.
    std::unique_ptr<render::Overlay> overlay;
    if (!o.no_overlay) {
      const double time_scale = time_per_frame * units::time_unit_s * o.fps;  // simulated s per video s
      overlay = std::make_unique<render::Overlay>(
          *context,
          render::OverlaySettings{settings.width_px, settings.height_px, static_cast<double>(o.fps), time_scale},
          render::default_render_assets());
      for (const auto& w : overlay->warnings()) std::fprintf(stderr, "formflight render: %s\n", w.c_str());
    }

    std::vector<std::unique_ptr<FrameSink>> sinks;
    const VideoWriter* video = nullptr;
    if (is_video_path(out)) {
      if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
      auto writer = std::make_unique<VideoWriter>(out, settings.width_px, settings.height_px, FrameRate(o.fps), o.crf,
                                                  o.preset, kEncoderThreads);
      video = writer.get();
      sinks.push_back(std::move(writer));
    } else {
      std::filesystem::create_directories(out);
      sinks.push_back(std::make_unique<PngSequenceWriter>(out, settings.width_px, settings.height_px, "frame_%06d.png",
                                                          resume_from));
    }
    if (!o.frames_dir.empty()) {
      std::filesystem::create_directories(o.frames_dir);
      sinks.push_back(std::make_unique<PngSequenceWriter>(o.frames_dir, settings.width_px, settings.height_px,
                                                          "frame_%06d.png", resume_from));
    }
    // Checkpoints are taken on the frame-writing side, right after a frame is on disk.
    FrameCheckpointer checkpointer(o.checkpoint_every_s, resume_from, [&](const FramesOnDisk& on_disk) {
      state.frames = on_disk;
      write_render_checkpoint(out, state, input_hash);
    });
    ResumingFrameSink output(std::make_unique<FrameSinks>(std::move(sinks)), resume_from, resumed.frames.image_hashes,
                             [&](long long done, const std::vector<std::uint64_t>& hashes) {
                               if (checkpointed) checkpointer.frame_written(done, hashes);
                             });
    std::unique_ptr<AtomicFile> timeseries;
    std::string rows;
    std::optional<double> last_row_tu;
    if (!o.timeseries.empty()) {
      timeseries = std::make_unique<AtomicFile>(o.timeseries);
      rows = timeseries_header(setup.initial.size());
    }

    SnapshotProducer producer(setup, time_per_frame, sub, frames);
    Progress progress("render " + scenario.path.filename().string(), static_cast<double>(frames), "frames", o.quiet);
    PipelineOptions pipeline_options;
    pipeline_options.snapshots_per_frame = sub;
    pipeline_options.sequential = o.sequential;
    pipeline_options.video = video;
    RenderPipeline pipeline(producer, renderer, output, pipeline_options);
    if (overlay) {
      pipeline.set_overlay([&](const Snapshot& snapshot) {
        overlay->push(snapshot);  // the strip chart takes the frames' snapshots
        if (auto change = overlay->draw(renderer.framebuffer())) producer.submit_asap(std::move(*change));
      });
    }
    pipeline.set_frame_done([&](const Snapshot& snapshot, long long drawn) {
      // The final snapshot of a failure may repeat an earlier time: never a row twice.
      if (timeseries && (!last_row_tu || snapshot.t_tu > *last_row_tu)) {
        const FormationState state{snapshot.t_tu, snapshot.r, snapshot.v};
        append_timeseries_row(rows, diagnose(state));
        last_row_tu = snapshot.t_tu;
      }
      progress.update(static_cast<double>(drawn));
    });
    const long long written = pipeline.run();
    if (timeseries) {
      timeseries->write(rows);
      timeseries->commit();
    }
    // Every output is complete: the checkpoint goes (a kill just before this resumes and rewrites
    // only the time series).
    if (checkpointed) remove_frames_checkpoint(out);
    progress.finish(o.quiet ? "" : "wrote " + std::to_string(written) + " frames to " + out.string());
    if (o.stats) std::printf("%s\n", format_stats(pipeline.stats()).c_str());
    if (producer.status() != RunStatus::ok) {
      const RunEnd end = producer.end();
      std::fprintf(stderr, "the simulation stopped at t = %.9f tu: %s (the animation ends %s)\n", end.t_tu,
                   describe(end).c_str(), end.located ? "at the event" : "at the last good state");
      return kExitPhysicalEvent;
    }
    return kExitOk;
  } catch (const FramesInterrupted& e) {
    std::fprintf(stderr, "%s\n", interrupted_line("render", e, out).c_str());
    return 128 + e.signal;
  } catch (const FramesDiverged& e) {
    std::fprintf(stderr,
                 "formflight render: %s: render diverged (another build or machine?); start again with --force\n",
                 e.what());
    return kExitFailure;
  } catch (const IoError& e) {
    std::fprintf(stderr, "%s\n",
                 failure_line("render", e.what(), checkpointed ? out : std::filesystem::path()).c_str());
    return kExitFailure;
  } catch (const std::invalid_argument& e) {
    // An option the GL context or the encoder refuses (size above the GL limit, crf, preset).
    std::fprintf(stderr, "formflight render: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight render: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace

void add_render_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = root.add_subcommand("render", "draw a scenario off screen into an MP4 or a PNG sequence");
  cmd->add_option("scenario", o->scenario_path, "scenario file (TOML; with --resume: the checkpoint's)");
  cmd->add_option("--out", o->out, "FILE.mp4 (H.264) or a folder for PNG frames");
  cmd->add_option("--resume", o->resume,
                  "continue the interrupted render into the PNG folder DIR (its checkpoint's options)");
  cmd->add_option("--checkpoint-every", o->checkpoint_every_s,
                  "PNG output: seconds of wall time between checkpoints (0: only on SIGINT/SIGTERM)")
      ->capture_default_str();
  cmd->add_option("--frames-dir", o->frames_dir, "also write PNG frames into this folder");
  cmd->add_option("--timeseries", o->timeseries,
                  "also write the diagnostics at the frame times (timeseries.csv format)");
  cmd->add_option("--size", o->size, "WIDTHxHEIGHT (even sides)")->capture_default_str();
  cmd->add_option("--fps", o->fps, "frames per second")->capture_default_str();
  // --frames and --duration both set the length, --time-per-frame and --speed both the pace:
  // one of each pair at most.
  CLI::Option* frames = cmd->add_option("--frames", o->frames, "number of frames (default: --duration x --fps)")
                            ->check(CLI::PositiveNumber);
  cmd->add_option("--duration", o->duration_s, "video length in seconds (instead of --frames)")
      ->capture_default_str()
      ->excludes(frames);
  CLI::Option* time_per_frame =
      cmd->add_option("--time-per-frame", o->time_per_frame_tu,
                      "simulated time per frame (tu); default: the scenario's duration over the frames");
  cmd->add_option("--speed", o->speed, "simulated seconds per video second (instead of --time-per-frame)")
      ->excludes(time_per_frame);
  cmd->add_option("--crf", o->crf, "H.264 quality, 0..51")->capture_default_str();
  cmd->add_option("--preset", o->preset, "x264 preset")->capture_default_str();
  cmd->add_option("--gl", o->gl, "osmesa | egl | automatic")
      ->capture_default_str()
      ->check(CLI::IsMember({"osmesa", "egl", "automatic"}));
  cmd->add_option("--layout", o->layout, "Hill panel: inset | split")
      ->capture_default_str()
      ->check(CLI::IsMember({"inset", "split"}));
  cmd->add_option("--hill-centre", o->hill_centre, "satellite1 | barycentre")
      ->capture_default_str()
      ->check(CLI::IsMember({"satellite1", "barycentre"}));
  cmd->add_option("--camera", o->camera, "formation | earth")
      ->capture_default_str()
      ->check(CLI::IsMember({"formation", "earth"}));
  cmd->add_flag("--no-overlay", o->no_overlay, "frames without the status and parameter panels");
  cmd->add_flag("--quiet", o->quiet, "no progress output");
  cmd->add_flag("--stats", o->stats, "print the frame rate and the time per frame of each stage");
  cmd->add_flag("--sequential", o->sequential,
                "draw and encode one frame after the other on one thread (the reference; slower)");
  cmd->add_flag("--force", o->force, "overwrite existing outputs");
  cmd->callback([o, &exit_code] { exit_code = render_animation(*o); });
}

}  // namespace ff

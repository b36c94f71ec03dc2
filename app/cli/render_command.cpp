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
#include <vector>

#include "app/cli/commands.hpp"
#include "app/cli/long_command.hpp"
#include "app/cli/view_layer_options.hpp"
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
  render::ViewLayers layers;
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
  return {o.scenario_path, o.size, o.fps,        frames,       time_per_frame_tu, o.layout, o.hill_centre,
          o.camera,        o.gl,   o.no_overlay, o.frames_dir, o.timeseries,      o.layers};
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
  o.layers = c.layers;
}

render::RenderSettings settings_from(const RenderOptions& o) {
  render::RenderSettings s;
  std::tie(s.width_px, s.height_px) = parse_frame_size(o.size);
  s.hill_layout = o.layout == "split" ? render::HillLayout::split : render::HillLayout::inset;
  s.hill_centre = o.hill_centre == "barycentre" ? render::HillCentre::barycentre : render::HillCentre::satellite1;
  s.camera_target = o.camera == "earth" ? render::CameraTarget::earth : render::CameraTarget::formation;
  static_cast<render::ViewLayers&>(s) = o.layers;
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

const LongCommand kRenderCommand("render");

// What a render starts from: the options as resolved (a resume's from its checkpoint), the
// scenario, the frame count and the simulated time per frame.
struct RenderInputs {
  RenderOptions o;
  bool resuming = false;
  RenderCheckpointState resumed;
  std::uint64_t checkpoint_hash = 0;
  Scenario scenario;
  SimulationSetup setup;
  render::RenderSettings settings;
  long long frames = 0;
  double time_per_frame = 0.0;
};

// The command line, or the checkpoint of --resume.
int read_render_options(RenderInputs& in) {
  RenderOptions& o = in.o;
  if (in.resuming) {
    if (is_video_path(o.resume) || is_video_path(o.out))
      throw std::invalid_argument("MP4 output is not resumable (an MP4 cannot be appended to); render it again");
    o.out = kRenderCommand.output_folder(o.out, o.resume, "");
    in.resumed = read_render_checkpoint(o.resume, in.checkpoint_hash);
    if (!o.scenario_path.empty() && o.scenario_path != in.resumed.options.scenario_path)
      throw std::invalid_argument("the checkpoint in " + o.resume + " is of " + in.resumed.options.scenario_path +
                                  ", not " + o.scenario_path);
    adopt_checkpoint_options(o, in.resumed.options);
  } else {
    if (o.scenario_path.empty()) throw std::invalid_argument("a scenario file is required (or --resume DIR)");
    if (o.out.empty()) throw std::invalid_argument("--out FILE.mp4|DIR is required (or --resume DIR)");
    check_output_path(o.out, "--out");
  }
  if (!(o.checkpoint_every_s >= 0.0)) throw std::invalid_argument("--checkpoint-every must be >= 0 seconds");
  return kExitOk;
}

// The scenario, the picture's settings, the frame count and the time per frame.
int read_render_scenario(RenderInputs& in) {
  const RenderOptions& o = in.o;
  in.scenario = load_scenario(o.scenario_path, asset_directory());
  in.setup = simulation_setup(in.scenario);
  in.settings = settings_from(o);
  if (o.fps < 1 || o.fps > 240) throw std::invalid_argument("--fps must be 1..240");
  check_render_limits(o, in.settings);
  in.frames = o.frames > 0 ? o.frames : std::llround(o.duration_s * o.fps);
  if (in.frames < 1 || in.frames > 10'000'000) throw std::invalid_argument("the video needs 1 to 1e7 frames");
  in.time_per_frame = o.time_per_frame_tu > 0 ? o.time_per_frame_tu
                      : o.speed > 0           ? o.speed / o.fps / units::time_unit_s
                                              : in.scenario.run.duration_tu / static_cast<double>(in.frames);
  if (!(in.time_per_frame > 0.0) || !std::isfinite(in.time_per_frame))
    throw std::invalid_argument("bad time per frame");
  const double span_tu = static_cast<double>(in.frames) * in.time_per_frame;
  if (!(span_tu <= kLongestRenderTu))
    throw std::invalid_argument("the frames span " + short_number(span_tu) +
                                " tu of simulated time; at most 1e7 tu (the longest scenario duration)");
  if (in.resuming)
    require_same_inputs({"render", in.checkpoint_hash, o.scenario_path, ""},
                        render_input_hash(o.scenario_path, in.setup), frames_checkpoint_path(o.resume));
  return kExitOk;
}

// The outputs-exist rule of `render` (a resume continues its own outputs: the frames on disk;
// --timeseries is written whole at the end). Returns an exit code when the render is not to start.
std::optional<int> check_render_outputs(const RenderInputs& in) {
  const RenderOptions& o = in.o;
  if (o.force || in.resuming) return std::nullopt;
  const std::filesystem::path out(o.out);
  std::error_code ignored;
  if (!is_video_path(out) && std::filesystem::exists(frames_checkpoint_path(out), ignored)) {
    std::fprintf(
        stderr,
        "%s: holds an interrupted render (continue with: formflight render --resume %s, or start again with --force)\n",
        out.c_str(), out.c_str());
    return kExitBadInput;
  }
  if (std::filesystem::exists(out) && (is_video_path(out) || !std::filesystem::is_empty(out)))
    return kRenderCommand.outputs_exist(out);
  // The other outputs obey the same rule.
  if (!o.frames_dir.empty() && std::filesystem::exists(o.frames_dir) &&
      !std::filesystem::is_empty(o.frames_dir, ignored))
    return kRenderCommand.outputs_exist(o.frames_dir);
  if (!o.timeseries.empty() && std::filesystem::exists(o.timeseries)) return kRenderCommand.outputs_exist(o.timeseries);
  return std::nullopt;
}

// The frame sinks: the MP4 or the PNG folder of --out, and the PNG folder of --frames-dir.
struct RenderSinks {
  std::vector<std::unique_ptr<FrameSink>> sinks;
  const VideoWriter* video = nullptr;
};

RenderSinks make_sinks(const RenderInputs& in, long long resume_from) {
  const RenderOptions& o = in.o;
  const std::filesystem::path out(o.out);
  const int w = in.settings.width_px, h = in.settings.height_px;
  RenderSinks r;
  if (is_video_path(out)) {
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    auto writer = std::make_unique<VideoWriter>(out, w, h, FrameRate(o.fps), o.crf, o.preset, kEncoderThreads);
    r.video = writer.get();
    r.sinks.push_back(std::move(writer));
  } else {
    std::filesystem::create_directories(out);
    r.sinks.push_back(std::make_unique<PngSequenceWriter>(out, w, h, "frame_%06d.png", resume_from));
  }
  if (!o.frames_dir.empty()) {
    std::filesystem::create_directories(o.frames_dir);
    r.sinks.push_back(std::make_unique<PngSequenceWriter>(o.frames_dir, w, h, "frame_%06d.png", resume_from));
  }
  return r;
}

// The overlay shows the run's state and parameters; `render` has no input, so it makes no changes,
// but any it returned would go to the simulation at the first index not yet passed.
std::unique_ptr<render::Overlay> make_overlay(const RenderInputs& in, render::GlContext& context,
                                              const render::FrameRenderer& renderer) {
  if (in.o.no_overlay) return nullptr;
  const double time_scale = in.time_per_frame * units::time_unit_s * in.o.fps;  // simulated s per video s
  auto overlay = std::make_unique<render::Overlay>(
      context,
      render::OverlaySettings{in.settings.width_px, in.settings.height_px, static_cast<double>(in.o.fps), time_scale},
      render::default_render_assets());
  for (const auto& w : overlay->warnings()) std::fprintf(stderr, "formflight render: %s\n", w.c_str());
  overlay->set_area(renderer.view_rect(), renderer.hill_panel_rect());
  return overlay;
}

// --timeseries: the diagnostics at the frame times, written whole at the end.
class FrameTimeseries {
 public:
  FrameTimeseries(const std::string& path, std::size_t satellites) {
    if (path.empty()) return;
    file_ = std::make_unique<AtomicFile>(path);
    rows_ = timeseries_header(satellites);
  }
  // The final snapshot of a failure may repeat an earlier time: never a row twice.
  void add(const Snapshot& snapshot) {
    if (!file_ || (last_tu_ && !(snapshot.t_tu > *last_tu_))) return;
    append_timeseries_row(rows_, diagnose(FormationState{snapshot.t_tu, snapshot.r, snapshot.v}));
    last_tu_ = snapshot.t_tu;
  }
  void commit() {
    if (!file_) return;
    file_->write(rows_);
    file_->commit();
  }

 private:
  std::unique_ptr<AtomicFile> file_;
  std::string rows_;
  std::optional<double> last_tu_;
};

// Draws and writes every frame (checkpointed for PNG output); returns the exit code.
int draw_frames(const RenderInputs& in, bool checkpointed) {
  const RenderOptions& o = in.o;
  const std::filesystem::path out(o.out);
  std::uint64_t input_hash = 0;
  RenderCheckpointState state{checkpoint_options(o, in.frames, in.time_per_frame), {}};
  if (checkpointed) {
    input_hash = render_input_hash(o.scenario_path, in.setup);
    // At once, so that `--resume DIR` works from the start (a render with no frame on disk yet
    // just starts again) and a stale checkpoint of a --force render is replaced.
    if (!in.resuming) {
      std::filesystem::create_directories(out);
      write_render_checkpoint(out, state, input_hash);
    }
  }
  const long long resume_from = in.resumed.frames.frames_done;
  // Snapshots on a lattice fine enough for trails; every sub-th one is a frame.
  const double feed_tu = in.settings.trail_length_tu;
  const long long sub = trail_snapshots_per_frame(in.setup.initial, in.time_per_frame, feed_tu);
  use_render_thread_defaults();
  auto context = render::make_gl_context(render::parse_gl_backend(o.gl), in.settings.width_px, in.settings.height_px);
  render::FrameRenderer renderer(*context, in.settings, render::default_render_assets());
  for (const auto& w : renderer.warnings()) std::fprintf(stderr, "formflight render: %s\n", w.c_str());
  std::unique_ptr<render::Overlay> overlay = make_overlay(in, *context, renderer);
  RenderSinks sinks = make_sinks(in, resume_from);
  // Checkpoints are taken on the frame-writing side, right after a frame is on disk.
  FrameCheckpointer checkpointer(o.checkpoint_every_s, resume_from, [&](const FramesOnDisk& on_disk) {
    state.frames = on_disk;
    write_render_checkpoint(out, state, input_hash);
  });
  ResumingFrameSink output(std::make_unique<FrameSinks>(std::move(sinks.sinks)), resume_from,
                           in.resumed.frames.image_hashes, [&](long long done, const std::vector<std::uint64_t>& h) {
                             if (checkpointed) checkpointer.frame_written(done, h);
                           });
  FrameTimeseries timeseries(o.timeseries, in.setup.initial.size());
  SnapshotProducer producer(in.setup, in.time_per_frame, sub, in.frames, SnapshotProducer::kDefaultCapacity, {},
                            feed_tu);
  Progress progress("render " + in.scenario.path.filename().string(), static_cast<double>(in.frames), "frames",
                    o.quiet);
  PipelineOptions pipeline_options;
  pipeline_options.snapshots_per_frame = sub;
  pipeline_options.sequential = o.sequential;
  pipeline_options.video = sinks.video;
  RenderPipeline pipeline(producer, renderer, output, pipeline_options);
  if (overlay) {
    pipeline.set_overlay([&](const Snapshot& snapshot) {
      overlay->push(snapshot);  // the strip chart takes the frames' snapshots
      if (auto change = overlay->draw(renderer.framebuffer())) producer.submit_asap(std::move(*change));
    });
    pipeline.set_sample_hook([&](const Snapshot& snapshot) { overlay->add_sample(snapshot); });
  }
  pipeline.set_frame_done([&](const Snapshot& snapshot, long long drawn) {
    timeseries.add(snapshot);
    progress.update(static_cast<double>(drawn));
  });
  const long long written = pipeline.run();
  timeseries.commit();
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
}

int render_animation(const RenderOptions& given) {
  ignore_file_size_signal();  // a file-size limit is reported like a full disk (docs/RELIABILITY.md)
  RenderInputs in;
  in.o = given;
  in.resuming = !given.resume.empty();
  if (const int code = kRenderCommand.read_inputs<ScenarioError>([&] { return read_render_options(in); })) return code;
  if (const int code = kRenderCommand.read_inputs<ScenarioError>([&] { return read_render_scenario(in); })) return code;
  if (const auto code = check_render_outputs(in)) return *code;
  const std::filesystem::path out(in.o.out);
  // PNG output is checkpointed (every checkpoint_every_s of wall time and on SIGINT/SIGTERM).
  const bool checkpointed = !is_video_path(out);
  std::optional<InterruptGuard> interrupts;
  if (checkpointed) interrupts.emplace();
  try {
    return draw_frames(in, checkpointed);
  } catch (const FramesInterrupted& e) {
    return kRenderCommand.interrupted(e.signal, frames_interrupted_state(e), out);
  } catch (const FramesDiverged& e) {
    return kRenderCommand.failure(std::string(e.what()) +
                                  ": render diverged (another build or machine?); start again with --force");
  } catch (const IoError& e) {
    return kRenderCommand.io_failure(e.what(), checkpointed && frames_checkpoint_kept(out), out);
  } catch (const std::invalid_argument& e) {
    // An option the GL context or the encoder refuses (size above the GL limit, crf, preset).
    return kRenderCommand.bad_input(e.what());
  } catch (const std::exception& e) {
    return kRenderCommand.failure(e.what());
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
  add_view_layer_options(*cmd, o->layers);
  cmd->add_flag("--no-overlay", o->no_overlay, "frames without the status and parameter panels");
  cmd->add_flag("--quiet", o->quiet, "no progress output");
  cmd->add_flag("--stats", o->stats, "print the frame rate and the time per frame of each stage");
  cmd->add_flag("--sequential", o->sequential,
                "draw and encode one frame after the other on one thread (the reference; slower)");
  cmd->add_flag("--force", o->force, "overwrite existing outputs");
  cmd->callback([o, &exit_code] { exit_code = render_animation(*o); });
}

}  // namespace ff

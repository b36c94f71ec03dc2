// `formflight bench render [--size WxH] [--frames N] [--peer]`: how fast `formflight render` is on
// this machine. Renders a fixed scenario (the default tandem pair under J2, the README's time per
// frame) end to end (simulation, off-screen drawing, H.264 veryfast into a temporary MP4) at
// 1280x720 and 1920x1080, or at --size, and prints the frame rate, the time per stage and the peak
// resident memory. --peer also times bench/peers/matplotlib_animation.py (matplotlib + ffmpeg) at
// the same size and frame count and prints the ratio.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/bench/bench_commands.hpp"
#include "app/cli/commands.hpp"
#include "app/frames/frame_size.hpp"
#include "app/frames/render_pipeline.hpp"
#include "app/frames/snapshot_producer.hpp"
#include "app/frames/video_writer.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/overlay.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

// assets/scenarios/tandem.toml (the README's first command), inlined so the benchmark does not
// change when the file does.
constexpr const char* kBenchScenario =
    "title = \"bench: tandem, J2, two thrusters\"\n"
    "[model]\ngravity = \"j2\"\n"
    "[thrust]\nepsilon = 1e-6\npower = 1\nthrusters = \"all\"\n"
    "[formation]\nsatellites = 2\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\ni_deg = 30.0\n"
    "[run]\nduration_tu = 3000.0\nsample_tu = 0.5\n";
// The README renders 3000 tu into 6 s at 30 fps: 16.7 tu (2.3 revolutions, 149 trail samples) per frame.
constexpr double kBenchTimePerFrameTu = 3000.0 / 180.0;
constexpr int kBenchFps = 30, kBenchCrf = 18;

struct BenchOptions {
  std::string what, size, gl = "automatic";
  long long frames = 150;
  int encoder_threads = kEncoderThreads;
  bool peer = false, sequential = false, no_overlay = false, layers = false;
};

// A layer of the picture that --layers times by rendering without it.
struct BenchLayer {
  const char* name;
  void (*off)(render::RenderSettings&);
  bool overlay = false;  // the layer is the ImGui overlay
};

const BenchLayer kBenchLayers[] = {
    {"stars", [](render::RenderSettings& s) { s.stars = false; }},
    {"Earth", [](render::RenderSettings& s) { s.earth = false; }},
    {"night lights", [](render::RenderSettings& s) { s.night_lights = false; }},
    {"orbit rings", [](render::RenderSettings& s) { s.orbit_rings = render::OrbitRings::off; }},
    {"ground tracks", [](render::RenderSettings& s) { s.ground_tracks = false; }},
    {"trails", [](render::RenderSettings& s) { s.trail_length_tu = 0.0; }},
    {"labels and links",
     [](render::RenderSettings& s) {
       s.labels = false;
       s.links = false;
     }},
    {"overlay", [](render::RenderSettings&) {}, true},
};

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "formflight_bench_XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw IoError("cannot make a temporary folder in " + pattern);
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

PipelineStats render_once(const SimulationSetup& setup, const BenchOptions& o, int width, int height,
                          const std::filesystem::path& video_path, const BenchLayer* without = nullptr) {
  render::RenderSettings settings;
  settings.width_px = width;
  settings.height_px = height;
  // --layers times every layer, so the ground tracks (off by default) are on in its frames.
  settings.ground_tracks = o.layers;
  if (without) without->off(settings);
  const bool with_overlay = !o.no_overlay && !(without && without->overlay);
  auto context = render::make_gl_context(render::parse_gl_backend(o.gl), width, height);
  render::FrameRenderer renderer(*context, settings, render::default_render_assets());
  VideoWriter video(video_path, width, height, FrameRate(kBenchFps), kBenchCrf, "veryfast", o.encoder_threads);
  const long long sub = trail_snapshots_per_frame(setup.initial, kBenchTimePerFrameTu, settings.trail_length_tu);
  SnapshotProducer producer(setup, kBenchTimePerFrameTu, sub, o.frames, SnapshotProducer::kDefaultCapacity, {},
                            settings.trail_length_tu);
  PipelineOptions options;
  options.snapshots_per_frame = sub;
  options.sequential = o.sequential;
  options.video = &video;
  RenderPipeline pipeline(producer, renderer, video, options);
  // The full picture includes the overlay, as `formflight render` draws it by default.
  std::unique_ptr<render::Overlay> overlay;
  if (with_overlay) {
    const double time_scale = kBenchTimePerFrameTu * units::time_unit_s * kBenchFps;
    overlay = std::make_unique<render::Overlay>(
        *context, render::OverlaySettings{width, height, static_cast<double>(kBenchFps), time_scale},
        render::default_render_assets());
    overlay->set_area(renderer.view_rect(), renderer.hill_panel_rect());
    pipeline.set_overlay([&](const Snapshot& snapshot) {
      overlay->push(snapshot);
      overlay->draw(renderer.framebuffer());
    });
    pipeline.set_sample_hook([&](const Snapshot& snapshot) { overlay->add_sample(snapshot); });
  }
  pipeline.run();
  return pipeline.stats();
}

// The first of python3 (PATH) and /usr/bin/python3 that imports matplotlib, or empty.
std::string python_with_matplotlib() {
  for (const char* python : {"python3", "/usr/bin/python3"}) {
    const std::string probe = std::string(python) + " -c 'import matplotlib' >/dev/null 2>&1";
    const int status = std::system(probe.c_str());
    if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0) return python;
  }
  return {};
}

// Runs the peer and returns its frames per second (its last output line is "fps F").
// The peer's x264 gets as many threads as formflight's.
std::optional<double> run_peer(const std::string& python, const std::filesystem::path& script, int width, int height,
                               long long frames, int encoder_threads, const std::filesystem::path& video_path) {
  const std::string command = python + " '" + script.string() + "' --size " + std::to_string(width) + "x" +
                              std::to_string(height) + " --frames " + std::to_string(frames) + " --threads " +
                              std::to_string(encoder_threads) + " --out '" + video_path.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return std::nullopt;
  std::optional<double> fps;
  char line[512];
  while (std::fgets(line, sizeof line, pipe)) {
    double value = 0.0;
    if (std::sscanf(line, "fps %lf", &value) == 1) fps = value;
    else std::fprintf(stderr, "peer: %s", line);
  }
  const int status = pclose(pipe);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return fps;
}

// Each layer's cost: the frame without it against the full frame, in CPU time per frame (what
// the layer costs the machine) and in wall time per frame (what it costs the frame rate).
void time_layers(const SimulationSetup& setup, const BenchOptions& o, int width, int height,
                 const std::filesystem::path& video_path, const PipelineStats& all) {
  const auto per_frame_ms = [](double seconds, long long frames) {
    return frames > 0 ? 1e3 * seconds / static_cast<double>(frames) : 0.0;
  };
  for (const BenchLayer& layer : kBenchLayers) {
    const PipelineStats without = render_once(setup, o, width, height, video_path, &layer);
    std::printf("  layer %-16s CPU %+6.2f ms/frame, wall %+6.2f ms/frame (%.1f fps without it)\n", layer.name,
                per_frame_ms(all.cpu_s, all.frames) - per_frame_ms(without.cpu_s, without.frames),
                per_frame_ms(all.wall_s, all.frames) - per_frame_ms(without.wall_s, without.frames),
                without.wall_s > 0 ? static_cast<double>(without.frames) / without.wall_s : 0.0);
    std::fflush(stdout);
  }
}

int bench_render(const BenchOptions& o) {
  std::vector<std::pair<int, int>> sizes = {{1280, 720}, {1920, 1080}};
  if (!o.size.empty()) {
    try {
      sizes = {parse_frame_size(o.size)};
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "formflight bench render: %s\n", e.what());
      return kExitBadInput;
    }
  }
  if (o.encoder_threads < 1 || o.encoder_threads > 16) {
    std::fprintf(stderr, "formflight bench render: --encoder-threads must be 1..16\n");
    return kExitBadInput;
  }
  try {
    const Scenario scenario = parse_scenario(kBenchScenario, "bench scenario", ".", asset_directory());
    const SimulationSetup setup = simulation_setup(scenario);
    use_render_thread_defaults();
    const char* lp_threads = std::getenv("LP_NUM_THREADS");
    std::printf(
        "bench render: tandem J2, %lld frames, %.2f tu per frame, x264 veryfast crf %d, %d encoder thread(s), "
        "LP_NUM_THREADS=%s, %s\n",
        o.frames, kBenchTimePerFrameTu, kBenchCrf, o.encoder_threads, lp_threads ? lp_threads : "(unset)",
        o.sequential ? "sequential" : "pipeline");
    const std::filesystem::path peer_script = std::filesystem::path(FORMFLIGHT_DEFAULT_ASSET_DIR).parent_path() /
                                              "bench" / "peers" / "matplotlib_animation.py";
    std::string python;
    if (o.peer) {
      python = std::filesystem::exists(peer_script) ? python_with_matplotlib() : "";
      if (python.empty()) {
        std::printf("peer skipped: %s\n", std::filesystem::exists(peer_script)
                                              ? "no python3 that imports matplotlib"
                                              : ("no " + peer_script.string()).c_str());
      }
    }
    TempFolder folder;
    for (const auto& [width, height] : sizes) {
      const PipelineStats stats = render_once(setup, o, width, height, folder.path() / "bench.mp4");
      const double fps = stats.wall_s > 0 ? static_cast<double>(stats.frames) / stats.wall_s : 0.0;
      std::printf("%dx%d: %.1f fps, peak RSS %.0f MB\n  %s\n", width, height, fps, peak_rss_mb(),
                  format_stats(stats).c_str());
      if (o.layers) time_layers(setup, o, width, height, folder.path() / "bench.mp4", stats);
      if (!python.empty()) {
        const auto peer_fps =
            run_peer(python, peer_script, width, height, o.frames, o.encoder_threads, folder.path() / "peer.mp4");
        if (peer_fps && *peer_fps > 0) {
          std::printf("%dx%d peer (matplotlib + ffmpeg): %.2f fps; formflight / peer = %.2f\n", width, height,
                      *peer_fps, fps / *peer_fps);
        } else {
          std::printf("%dx%d peer (matplotlib + ffmpeg) failed\n", width, height);
        }
      }
      std::fflush(stdout);
    }
    return kExitOk;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight bench render: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace

void add_bench_command(CLI::App& root, int& exit_code) {
  CLI::App* bench = root.add_subcommand("bench", "measure formflight on this machine");
  bench->require_subcommand(1);
  auto o = std::make_shared<BenchOptions>();
  CLI::App* render =
      bench->add_subcommand("render", "frames per second of `formflight render` (tandem, J2, H.264 veryfast)");
  render->add_option("--size", o->size, "WIDTHxHEIGHT (default: 1280x720 and 1920x1080)");
  render->add_option("--frames", o->frames, "frames per size")->capture_default_str()->check(CLI::Range(1LL, 100000LL));
  render->add_option("--encoder-threads", o->encoder_threads, "x264 frame threads")->capture_default_str();
  render->add_option("--gl", o->gl, "osmesa | egl | automatic")
      ->capture_default_str()
      ->check(CLI::IsMember({"osmesa", "egl", "automatic"}));
  render->add_flag("--sequential", o->sequential, "the reference loop: draw and encode on one thread");
  render->add_flag("--no-overlay", o->no_overlay, "measure without the ImGui overlay");
  render->add_flag("--layers", o->layers,
                   "also time each layer of the picture (stars, Earth, night lights, orbit rings, trails, labels and "
                   "links, overlay) by rendering without it");
  render->add_flag("--peer", o->peer, "also time the matplotlib + ffmpeg peer (bench/peers/matplotlib_animation.py)");
  render->callback([o, &exit_code] { exit_code = bench_render(*o); });
  add_bench_propagate_command(*bench, exit_code);
  add_bench_scaling_command(*bench, exit_code);
  add_bench_resources_commands(*bench, exit_code);
  add_live_bench_command(*bench, exit_code);
}

}  // namespace ff

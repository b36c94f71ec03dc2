// `formflight bench memory` and `formflight bench startup`: resources of `formflight run` and
// `formflight render`, measured from this (parent) process on child processes of the same binary.
//  - memory: the peak resident set (wait4's ru_maxrss, the child's VmHWM) of the paper's full run
//    (two satellites, full model, --span tu, outputs written to a temporary folder) and of a
//    --render-duration seconds video of the tandem pair, against a 1 tu run of the same binary
//    (the cost of the process and its libraries alone: the peer measured in the same run).
//  - startup: the time from fork to the first progress line of `formflight run` on the full
//    model (the 36x36 field is read), median of --repeat runs, against the same measure for
//    `/bin/sh -c 'echo >&2'` (the machine's fork + exec floor).
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "app/bench/bench_commands.hpp"
#include "app/io/child_process.hpp"
#include "app/io/exit_codes.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

struct ResourceOptions {
  double span_tu = 1e5;
  double render_duration_s = 600.0;
  std::string render_size = "640x360";
  int repeat = 7;
};

// A temporary folder removed with everything in it when the object goes.
class Scratch {
 public:
  Scratch() : path_(std::filesystem::temp_directory_path() / ("formflight_resources_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto file = path_ / name;
    std::ofstream(file) << text;
    return file;
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string self() { return executable_folder() + "/formflight"; }

// The tandem pair under J2 (the README's first command), for the render measurement.
constexpr const char* kRenderScenario =
    "title = \"bench: tandem, J2, two thrusters\"\n"
    "[model]\ngravity = \"j2\"\n"
    "[thrust]\nepsilon = 1e-6\npower = 1\nthrusters = \"all\"\n"
    "[formation]\nsatellites = 2\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\ni_deg = 30.0\n"
    "[run]\nduration_tu = 3000.0\nsample_tu = 0.5\n";

int bench_memory(const ResourceOptions& o) {
  try {
    Scratch scratch;
    const auto full = scratch.write("full.toml", full_model_scenario(2, o.span_tu));
    const auto tiny = scratch.write("tiny.toml", full_model_scenario(2, 1.0));
    const auto render = scratch.write("render.toml", kRenderScenario);
    std::printf("bench memory: peak resident set (ru_maxrss of the child process)\n");
    const ChildRun base =
        run_child({self(), "run", tiny.string(), "--out", (scratch.path() / "tiny").string(), "--quiet"});
    std::printf("formflight run, full model, 1 tu (process and libraries): %.1f MB\n", base.peak_rss_mb);
    const ChildRun run =
        run_child({self(), "run", full.string(), "--out", (scratch.path() / "full").string(), "--quiet"});
    std::uintmax_t csv_bytes = 0;
    std::error_code ec;
    csv_bytes = std::filesystem::file_size(scratch.path() / "full" / "timeseries.csv", ec);
    std::printf(
        "formflight run, full model, %.6g tu: %s, %.1f MB (x%.2f the 1 tu run), %.1f s CPU, timeseries.csv %.0f MB\n",
        o.span_tu, run.ok ? "ok" : "FAILED", run.peak_rss_mb, run.peak_rss_mb / base.peak_rss_mb, run.cpu_s,
        static_cast<double>(csv_bytes) / 1e6);
    std::fflush(stdout);
    char duration[32];
    std::snprintf(duration, sizeof duration, "%g", o.render_duration_s);
    const ChildRun video =
        run_child({self(), "render", render.string(), "--out", (scratch.path() / "video.mp4").string(), "--duration",
                   duration, "--size", o.render_size, "--quiet"});
    std::printf(
        "formflight render, tandem J2, %s s of video at %s, 30 fps: %s, %.1f MB (x%.2f the 1 tu run), %.1f s wall\n",
        duration, o.render_size.c_str(), video.ok ? "ok" : "FAILED", video.peak_rss_mb,
        video.peak_rss_mb / base.peak_rss_mb, video.wall_s);
    return run.ok && video.ok && base.ok ? kExitOk : kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight bench memory: %s\n", e.what());
    return kExitFailure;
  }
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

int bench_startup(const ResourceOptions& o) {
  try {
    Scratch scratch;
    const auto full = scratch.write("full.toml", full_model_scenario(2, 1e5));
    std::vector<double> ours, floor;
    for (int i = 0; i < o.repeat; ++i) {
      ours.push_back(seconds_to_first_stderr_line(
          {self(), "run", full.string(), "--out", (scratch.path() / "out").string(), "--force"}));
      floor.push_back(seconds_to_first_stderr_line({"/bin/sh", "-c", "echo ready >&2"}));
    }
    const double ours_s = median(ours), floor_s = median(floor);
    std::printf(
        "bench startup: fork to the first progress line of `formflight run` (full model, 36x36 field read), "
        "median of %d: %.3f s (min %.3f, max %.3f); fork + exec of /bin/sh to its first line: %.4f s; ratio %.0f\n",
        o.repeat, ours_s, *std::min_element(ours.begin(), ours.end()), *std::max_element(ours.begin(), ours.end()),
        floor_s, ours_s / floor_s);
    return ours_s > 0 ? kExitOk : kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight bench startup: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace

void add_bench_resources_commands(CLI::App& bench, int& exit_code) {
  auto o = std::make_shared<ResourceOptions>();
  CLI::App* memory = bench.add_subcommand("memory", "peak resident memory of the full run and of a long render");
  memory->add_option("--span", o->span_tu, "simulated time of the full run, tu")->capture_default_str();
  memory->add_option("--render-duration", o->render_duration_s, "video length, s")->capture_default_str();
  memory->add_option("--render-size", o->render_size, "video size")->capture_default_str();
  memory->callback([o, &exit_code] { exit_code = bench_memory(*o); });
  CLI::App* startup = bench.add_subcommand("startup", "time to the first progress line of `formflight run`");
  startup->add_option("--repeat", o->repeat, "runs (the median is reported)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  startup->callback([o, &exit_code] { exit_code = bench_startup(*o); });
}

}  // namespace ff

#include "app/frames/render_pipeline.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

#include "app/frames/render_pipeline_queue.hpp"
#include "app/frames/video_writer.hpp"
#include "render/orbit_trail.hpp"
#include "sim/diagnostics/run_statistics.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto seconds = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec);
  };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

// Adds the wall time of its scope to `total_s`.
class StageTimer {
 public:
  explicit StageTimer(double& total_s) : total_s_(total_s), start_(Clock::now()) {}
  ~StageTimer() { total_s_ += seconds_since(start_); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  double& total_s_;
  Clock::time_point start_;
};

}  // namespace

void use_render_thread_defaults() { setenv("LP_NUM_THREADS", std::to_string(kLlvmpipeThreads).c_str(), 0); }

long long trail_snapshots_per_frame(const FormationState& initial, double time_per_frame_tu, double feed_tu) {
  time_per_frame_tu = std::min(time_per_frame_tu, feed_tu);
  // States 1.8 degrees of true anomaly apart at most, where the orbit is fastest: the mean
  // anomaly's rate times (1 + e)^2 / (1 - e^2)^1.5 at perigee, for the most eccentric and the
  // shortest orbit of the formation (eccentricities above 0.9 count as 0.9).
  constexpr double kStepDeg = 0.9 * render::kTrailMaxArcDeg;
  double samples_per_tu = 0.0;
  for (const SatelliteDiagnostics& s : diagnose(initial).satellites) {
    if (!(s.a > 0.0) || !std::isfinite(s.a)) continue;
    const double e = std::clamp(s.e, 0.0, 0.9);
    const double perigee_rate = std::pow(1.0 + e, 2) / std::pow(1.0 - e * e, 1.5);
    const double revolution_tu = units::two_pi * std::pow(s.a, 1.5);
    samples_per_tu = std::max(samples_per_tu, 360.0 / kStepDeg * perigee_rate / revolution_tu);
  }
  if (samples_per_tu == 0.0) return 1;
  return std::max(1LL, static_cast<long long>(std::ceil(time_per_frame_tu * samples_per_tu)));
}

double trail_snapshot_time(double t0, double span_tu, long long i, long long per_frame, double feed_tu) {
  const auto n = static_cast<double>(per_frame);
  if (!(span_tu > feed_tu)) return t0 + static_cast<double>(i) * (span_tu / n);
  return (t0 + span_tu) - static_cast<double>(per_frame - i) * (feed_tu / n);
}

std::string format_stats(const PipelineStats& s) {
  const double n = s.frames > 0 ? static_cast<double>(s.frames) : 1.0;
  const auto ms = [n](double seconds) { return 1e3 * seconds / n; };
  char line[640];
  std::snprintf(line, sizeof line,
                "render stats: %lld frames in %.2f s, %.1f fps, CPU %.1f ms/frame (%.2f cores) | GL thread ms/frame: "
                "sim wait %.2f, push %.2f, draw %.2f, overlay %.2f, buffer wait %.2f, readback %.2f; CPU %.1f | "
                "encoder thread ms/frame: frame wait %.2f, convert %.2f, encode %.2f; CPU %.1f",
                s.frames, s.wall_s, s.wall_s > 0 ? static_cast<double>(s.frames) / s.wall_s : 0.0, ms(s.cpu_s),
                s.wall_s > 0 ? s.cpu_s / s.wall_s : 0.0, ms(s.sim_wait_s), ms(s.push_s), ms(s.draw_s), ms(s.overlay_s),
                ms(s.buffer_wait_s), ms(s.readback_s), ms(s.gl_thread_cpu_s), ms(s.frame_wait_s), ms(s.convert_s),
                ms(s.encode_s), ms(s.encoder_thread_cpu_s));
  return line;
}

RenderPipeline::RenderPipeline(SnapshotProducer& producer, render::FrameRenderer& renderer, FrameSink& sink,
                               PipelineOptions options)
    : producer_(producer), renderer_(renderer), sink_(sink), options_(options) {
  if (options_.snapshots_per_frame < 1)
    throw std::invalid_argument("render pipeline: snapshots_per_frame must be >= 1");
  if (options_.frame_buffers < 1) throw std::invalid_argument("render pipeline: frame_buffers must be >= 1");
  if (sink.width_px() != renderer.width() || sink.height_px() != renderer.height()) {
    throw std::invalid_argument("render pipeline: the output is " + std::to_string(sink.width_px()) + "x" +
                                std::to_string(sink.height_px()) + " but the renderer draws " +
                                std::to_string(renderer.width()) + "x" + std::to_string(renderer.height()));
  }
}

long long RenderPipeline::run() {
  if (ran_) throw std::logic_error("RenderPipeline::run() called twice");
  ran_ = true;
  const auto start = Clock::now();
  const double cpu_start = process_cpu_s(), gl_cpu_start = thread_cpu_s();
  const long long frames = options_.sequential ? run_sequential() : run_overlapped();
  stats_.gl_thread_cpu_s = thread_cpu_s() - gl_cpu_start;
  stats_.cpu_s = process_cpu_s() - cpu_start;
  stats_.wall_s = seconds_since(start);
  stats_.frames = frames;
  if (options_.video) {
    stats_.convert_s = options_.video->conversion_s();
    stats_.encode_s -= stats_.convert_s;
  }
  return frames;
}

bool RenderPipeline::advance_to_frame(Snapshot& frame) {
  for (;;) {
    std::optional<Snapshot> snapshot;
    {
      StageTimer timer(stats_.sim_wait_s);
      snapshot = producer_.next();
    }
    if (!snapshot) return false;
    {
      StageTimer timer(stats_.push_s);
      renderer_.push(*snapshot);
    }
    const long long k = stats_.snapshots++;
    if (snapshot->final_state || (options_.is_frame ? options_.is_frame(k) : k % options_.snapshots_per_frame == 0)) {
      frame = std::move(*snapshot);
      return true;
    }
    if (sample_hook_) sample_hook_(*snapshot);
  }
}

void RenderPipeline::draw_frame(const Snapshot& frame) {
  {
    StageTimer timer(stats_.draw_s);
    renderer_.draw();
  }
  if (overlay_) {
    StageTimer timer(stats_.overlay_s);
    overlay_(frame);
  }
}

long long RenderPipeline::run_sequential() {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(renderer_.width()) * renderer_.height() * 4);
  Snapshot frame;
  long long frames = 0;
  while (advance_to_frame(frame)) {
    draw_frame(frame);
    {
      StageTimer timer(stats_.readback_s);
      renderer_.read_rgba(rgba);
    }
    {
      StageTimer timer(stats_.encode_s);
      sink_.write(rgba.data());
    }
    ++frames;
    if (frame_done_) frame_done_(frame, frames);
  }
  StageTimer timer(stats_.encode_s);
  sink_.finish();
  return frames;
}

long long RenderPipeline::run_overlapped() {
  const std::size_t frame_bytes = static_cast<std::size_t>(renderer_.width()) * renderer_.height() * 4;
  std::vector<std::vector<std::uint8_t>> buffers(options_.frame_buffers, std::vector<std::uint8_t>(frame_bytes));
  // Buffer indices: `free` holds the ones the GL thread may fill, `ready` the drawn frames in order.
  BoundedQueue<std::size_t> free(buffers.size()), ready(buffers.size());
  for (std::size_t i = 0; i < buffers.size(); ++i) free.push(i);

  std::exception_ptr encoder_error;
  long long written = 0;
  double encoder_cpu_s = 0.0;
  std::thread encoder([&] {
    const double cpu_start = thread_cpu_s();
    try {
      for (;;) {
        std::optional<std::size_t> index;
        {
          StageTimer timer(stats_.frame_wait_s);
          index = ready.pop();
        }
        if (!index) break;
        {
          StageTimer timer(stats_.encode_s);
          sink_.write(buffers[*index].data());
        }
        ++written;
        free.push(*index);
      }
      if (!ready.aborted()) {
        StageTimer timer(stats_.encode_s);
        sink_.finish();
      }
    } catch (...) {
      encoder_error = std::current_exception();
      free.abort();
      ready.abort();
    }
    encoder_cpu_s = thread_cpu_s() - cpu_start;
  });

  std::exception_ptr gl_error;
  try {
    Snapshot frame;
    long long drawn = 0;
    while (advance_to_frame(frame)) {
      draw_frame(frame);
      std::optional<std::size_t> index;
      {
        StageTimer timer(stats_.buffer_wait_s);
        index = free.pop();
      }
      if (!index) break;  // the encoder failed
      {
        StageTimer timer(stats_.readback_s);
        renderer_.read_rgba(buffers[*index]);
      }
      if (!ready.push(*index)) break;
      ++drawn;
      if (frame_done_) frame_done_(frame, drawn);
    }
    ready.close();
  } catch (...) {
    gl_error = std::current_exception();
    ready.abort();
    free.abort();
  }
  encoder.join();
  stats_.encoder_thread_cpu_s = encoder_cpu_s;
  if (gl_error) std::rethrow_exception(gl_error);
  if (encoder_error) std::rethrow_exception(encoder_error);
  return written;
}

}  // namespace ff

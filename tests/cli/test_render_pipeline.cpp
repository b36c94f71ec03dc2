// The render pipeline (app/frames/render_pipeline.hpp): the bounded queue between its threads
// (order, back-pressure, shutdown while full or empty); the pipeline gives the same frames and the
// same MP4 bytes as the sequential loop; the overlay hook draws into the frames; a failing stage
// stops the others (no hang: every run has a deadline) and leaves no output under its final name.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <future>
#include <thread>
#include <vector>

#include "app/frames/render_pipeline.hpp"
#include "app/frames/render_pipeline_queue.hpp"
#include "app/frames/snapshot_producer.hpp"
#include "app/io/atomic_file.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl_context.hpp"
#include "support/process_runner.hpp"

namespace ff::test {
namespace {

using namespace std::chrono_literals;

// Runs f on another thread and waits up to `limit`; a stage that deadlocks would otherwise hang
// the whole test executable, so on timeout the test process aborts (a failure, never a hang).
void within_deadline(const std::function<void()>& f, std::chrono::seconds limit = 60s) {
  std::packaged_task<void()> task(f);
  auto done = task.get_future();
  std::thread worker(std::move(task));
  if (done.wait_for(limit) != std::future_status::ready) {
    std::fprintf(stderr, "deadline of %lld s exceeded: the pipeline hangs\n", static_cast<long long>(limit.count()));
    std::abort();
  }
  worker.join();
  done.get();  // rethrows what f threw
}

// ---- BoundedQueue ---------------------------------------------------------------------------

TEST(BoundedQueue, HandsOutItemsInOrder) {
  BoundedQueue<int> q(3);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(q.push(i));
  EXPECT_EQ(q.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(q.pop(), i);
  EXPECT_EQ(q.size(), 0u);
  EXPECT_THROW(BoundedQueue<int>(0), std::invalid_argument);
}

TEST(BoundedQueue, PushWaitsWhileFullUntilAnItemIsTaken) {
  BoundedQueue<int> q(2);
  q.push(1);
  q.push(2);
  std::atomic<bool> third_in{false};
  within_deadline([&] {
    std::thread producer([&] {
      q.push(3);
      third_in = true;
    });
    // Give the producer time to reach push(); whether it got there or not, it must not be done.
    std::this_thread::sleep_for(50ms);
    EXPECT_FALSE(third_in.load());
    EXPECT_EQ(q.size(), 2u);
    EXPECT_EQ(q.pop(), 1);  // makes room
    producer.join();
    EXPECT_TRUE(third_in.load());
    EXPECT_EQ(q.pop(), 2);
    EXPECT_EQ(q.pop(), 3);
  });
}

TEST(BoundedQueue, CloseDrainsWhatIsQueuedThenEnds) {
  BoundedQueue<int> q(4);
  q.push(7);
  q.push(8);
  q.close();
  EXPECT_EQ(q.pop(), 7);
  EXPECT_EQ(q.pop(), 8);
  EXPECT_EQ(q.pop(), std::nullopt);
  EXPECT_EQ(q.pop(), std::nullopt);
  EXPECT_THROW(q.push(9), std::logic_error);
}

TEST(BoundedQueue, CloseWakesAConsumerWaitingOnAnEmptyQueue) {
  BoundedQueue<int> q(2);
  within_deadline([&] {
    auto popped = std::async(std::launch::async, [&] { return q.pop(); });
    std::this_thread::sleep_for(20ms);
    q.close();
    EXPECT_EQ(popped.get(), std::nullopt);
  });
}

TEST(BoundedQueue, AbortWakesAProducerWaitingOnAFullQueueAndDropsTheItems) {
  BoundedQueue<int> q(1);
  q.push(1);
  within_deadline([&] {
    auto pushed = std::async(std::launch::async, [&] { return q.push(2); });
    std::this_thread::sleep_for(20ms);
    q.abort();
    EXPECT_FALSE(pushed.get());
  });
  EXPECT_TRUE(q.aborted());
  EXPECT_EQ(q.pop(), std::nullopt);  // the queued 1 is dropped
  EXPECT_FALSE(q.push(3));
}

TEST(BoundedQueue, TwoThreadsPassTenThousandItemsInOrderWithinTheBound) {
  BoundedQueue<int> q(3);
  std::vector<int> received;
  std::size_t largest = 0;
  within_deadline([&] {
    std::thread producer([&] {
      for (int i = 0; i < 10000; ++i) q.push(i);
      q.close();
    });
    while (auto item = q.pop()) {
      largest = std::max(largest, q.size());
      received.push_back(*item);
    }
    producer.join();
  });
  ASSERT_EQ(received.size(), 10000u);
  for (int i = 0; i < 10000; ++i) ASSERT_EQ(received[i], i);
  EXPECT_LE(largest, 3u);  // what was left queued after a pop never exceeds the capacity
}

// ---- The pipeline, in process ---------------------------------------------------------------

constexpr int kWidth = 96, kHeight = 54;
constexpr double kTimePerFrameTu = 0.5;

const std::string kScenario =
    "title = \"pipeline test\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\n"
    "[formation]\nsatellites = 2\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\ni_deg = 30.0\n"
    "[run]\nduration_tu = 10.0\nsample_tu = 0.5\n";

SimulationSetup setup_of(const std::string& text) {
  return simulation_setup(parse_scenario(text, "test", ".", asset_directory()));
}

// Keeps a copy of every frame; optionally slow, or failing at one frame.
class RecordingSink final : public FrameSink {
 public:
  long long fail_at = -1;  // write() of this frame index throws IoError
  std::chrono::microseconds delay{0};
  std::vector<std::vector<std::uint8_t>> frames;
  bool finished = false;

  void write(const std::uint8_t* rgba) override {
    if (static_cast<long long>(frames.size()) == fail_at)
      throw IoError("test sink: cannot write frame " + std::to_string(fail_at));
    std::this_thread::sleep_for(delay);
    frames.emplace_back(rgba, rgba + static_cast<std::size_t>(kWidth) * kHeight * 4);
    ++written_;
  }
  void finish() override { finished = true; }
  long long frames_written() const override { return written_.load(); }
  int width_px() const override { return kWidth; }
  int height_px() const override { return kHeight; }

 private:
  std::atomic<long long> written_{0};
};

struct PipelineRun {
  std::vector<std::vector<std::uint8_t>> frames;
  std::vector<double> overlay_times_tu;
  long long most_frames_ahead = 0;  // drawn minus written, largest over the run
  bool finished = false;
  PipelineStats stats;
};

struct RunSettings {
  bool sequential = false;
  std::size_t buffers = 4;
  long long frames = 12;
  std::string scenario = kScenario;
  std::chrono::microseconds sink_delay{0};
  long long sink_fails_at = -1;
  long long overlay_fails_at = -1;
};

// Renders `frames` frames of the scenario at 0.5 tu per frame; the overlay paints the top-left
// 4 x 4 pixels magenta (GL's rows count from the bottom).
PipelineRun render_with(render::GlContext& context, const RunSettings& r) {
  render::RenderSettings settings;
  settings.width_px = kWidth;
  settings.height_px = kHeight;
  render::FrameRenderer renderer(context, settings, render::default_render_assets());
  const SimulationSetup setup = setup_of(r.scenario);
  const long long sub = trail_snapshots_per_frame(setup.initial, kTimePerFrameTu);
  SnapshotProducer producer(setup, kTimePerFrameTu, sub, r.frames);
  RecordingSink sink;
  sink.delay = r.sink_delay;
  sink.fail_at = r.sink_fails_at;
  PipelineOptions options;
  options.snapshots_per_frame = sub;
  options.sequential = r.sequential;
  options.frame_buffers = r.buffers;
  RenderPipeline pipeline(producer, renderer, sink, options);
  PipelineRun out;
  const render::GlApi& gl = context.gl();
  pipeline.set_overlay([&](const Snapshot& s) {
    if (static_cast<long long>(out.overlay_times_tu.size()) == r.overlay_fails_at)
      throw std::runtime_error("test overlay fails");
    out.overlay_times_tu.push_back(s.t_tu);
    gl.Enable(GL_SCISSOR_TEST);
    gl.Scissor(0, kHeight - 4, 4, 4);
    gl.ClearColor(1.0f, 0.0f, 1.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.Disable(GL_SCISSOR_TEST);
  });
  pipeline.set_frame_done([&](const Snapshot&, long long drawn) {
    out.most_frames_ahead = std::max(out.most_frames_ahead, drawn - sink.frames_written());
  });
  pipeline.run();
  out.frames = sink.frames;
  out.finished = sink.finished;
  out.stats = pipeline.stats();
  return out;
}

// The check of the equality tests, also shown to reject different frames.
bool same_frames(const std::vector<std::vector<std::uint8_t>>& a, const std::vector<std::vector<std::uint8_t>>& b) {
  return a == b;
}

class RenderPipelineTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    context_ = render::make_gl_context(render::GlBackend::osmesa, kWidth, kHeight).release();
  }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static PipelineRun render(const RunSettings& r) { return render_with(*context_, r); }
  static render::GlContext* context_;
};
render::GlContext* RenderPipelineTest::context_ = nullptr;

TEST_F(RenderPipelineTest, GivesTheFramesOfTheSequentialLoopWithTheOverlayInThem) {
  PipelineRun sequential, overlapped, one_buffer;
  within_deadline([&] {
    sequential = render({.sequential = true});
    overlapped = render({});
    one_buffer = render({.buffers = 1});
  });
  ASSERT_EQ(sequential.frames.size(), 12u);
  EXPECT_TRUE(same_frames(overlapped.frames, sequential.frames));
  EXPECT_TRUE(same_frames(one_buffer.frames, sequential.frames));
  EXPECT_TRUE(sequential.finished && overlapped.finished && one_buffer.finished);
  // The overlay ran once per frame at the frame times q * 0.5 tu, and its pixels are in the frames.
  ASSERT_EQ(overlapped.overlay_times_tu.size(), 12u);
  for (std::size_t q = 0; q < 12; ++q) EXPECT_EQ(overlapped.overlay_times_tu[q], 0.5 * static_cast<double>(q));
  for (const auto& frame : overlapped.frames) {
    EXPECT_EQ(frame[0], 255);
    EXPECT_EQ(frame[1], 0);
    EXPECT_EQ(frame[2], 255);
  }
  EXPECT_EQ(overlapped.stats.frames, 12);
  std::printf("%s\n", format_stats(overlapped.stats).c_str());
}

TEST_F(RenderPipelineTest, DesignedToFailFramesOfAnotherTrajectoryAreSeen) {
  std::string other = kScenario;
  other.replace(other.find("delta_a_km = 1.0"), 16, "delta_a_km = 3.0");
  PipelineRun a, b;
  within_deadline([&] {
    a = render({});
    b = render({.scenario = other});
  });
  ASSERT_EQ(a.frames.size(), b.frames.size());
  EXPECT_FALSE(same_frames(a.frames, b.frames));
}

TEST_F(RenderPipelineTest, ASlowEncoderHoldsBackTheDrawingToTheBufferCount) {
  PipelineRun run;
  within_deadline([&] { run = render({.buffers = 2, .frames = 10, .sink_delay = 5ms}); });
  EXPECT_EQ(run.frames.size(), 10u);
  // A frame is drawn only into a free buffer, so at most 2 are drawn and not yet written.
  EXPECT_LE(run.most_frames_ahead, 2);
  std::printf("most frames drawn ahead of the encoder: %lld (bound 2)\n", run.most_frames_ahead);
}

TEST_F(RenderPipelineTest, AnEncoderFailureStopsThePipelineWithItsError) {
  for (const std::size_t buffers : {std::size_t{1}, std::size_t{4}}) {
    bool threw = false;
    within_deadline([&] {
      try {
        render({.buffers = buffers, .frames = 40, .sink_fails_at = 3});
      } catch (const IoError& e) {
        threw = std::string(e.what()).find("cannot write frame 3") != std::string::npos;
      }
    });
    EXPECT_TRUE(threw) << buffers << " buffers";
  }
}

TEST_F(RenderPipelineTest, ADrawingFailureStopsTheEncoderWithoutFinishingTheOutput) {
  for (const bool sequential : {false, true}) {
    bool threw = false;
    within_deadline([&] {
      try {
        render({.sequential = sequential, .frames = 40, .sink_delay = 1ms, .overlay_fails_at = 5});
      } catch (const std::runtime_error& e) {
        threw = std::string(e.what()) == "test overlay fails";
      }
    });
    EXPECT_TRUE(threw) << (sequential ? "sequential" : "pipeline");
  }
}

// ---- formflight render, end to end ------------------------------------------------------------

// `formflight ARGS` with a deadline of 120 s (coreutils timeout: exit code 124 when it had to stop it).
ProcessResult run_with_deadline(const std::string& args) {
  TempDir capture;
  const std::string command = std::string("timeout -k 5 120 '") + FORMFLIGHT_BINARY + "' " + args + " >'" +
                              (capture / "stdout").string() + "' 2>'" + (capture / "stderr").string() + "' </dev/null";
  const int status = std::system(command.c_str());
  ProcessResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(capture / "stdout");
  r.err = read_text(capture / "stderr");
  return r;
}

bool same_file_bytes(const std::filesystem::path& a, const std::filesystem::path& b) {
  return read_text(a) == read_text(b);
}

std::string render_args(const TempDir& dir, const std::string& out, const std::string& extra) {
  return "render '" + (dir / "s.toml").string() + "' --out '" + (dir / out).string() +
         "' --time-per-frame 0.5 --size 160x90 --quiet " + extra;
}

TEST(RenderPipelineCommand, TheMp4IsByteForByteThatOfTheSequentialLoop) {
  TempDir dir;
  write_text(dir / "s.toml", kScenario);
  const auto piped = run_with_deadline(render_args(dir, "piped.mp4", "--frames 20 --stats"));
  const auto sequential = run_with_deadline(render_args(dir, "sequential.mp4", "--frames 20 --sequential"));
  const auto shorter = run_with_deadline(render_args(dir, "shorter.mp4", "--frames 19"));
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  ASSERT_EQ(sequential.exit_code, 0) << sequential.err;
  ASSERT_EQ(shorter.exit_code, 0) << shorter.err;
  EXPECT_TRUE(same_file_bytes(dir / "piped.mp4", dir / "sequential.mp4"));
  // Designed to fail: one frame less is a different file.
  EXPECT_FALSE(same_file_bytes(dir / "piped.mp4", dir / "shorter.mp4"));
  EXPECT_NE(piped.out.find("render stats: 20 frames"), std::string::npos) << piped.out;
  std::printf("%s", piped.out.c_str());
}

// Starts `args` in the background, removes `victim` once `witness` exists, and returns the exit code.
ProcessResult run_and_remove_when_seen(const std::string& args, const std::function<bool()>& witness,
                                       const std::filesystem::path& victim) {
  std::atomic<bool> stop{false};
  std::thread remover([&] {
    while (!stop && !witness()) std::this_thread::sleep_for(1ms);
    // The writer keeps adding files while the folder is removed, so one remove_all can meet a
    // folder that is no longer empty (ENOTEMPTY): repeat until it is gone.
    std::error_code ignored;
    while (!stop && std::filesystem::exists(victim)) std::filesystem::remove_all(victim, ignored);
  });
  const auto r = run_with_deadline(args);
  stop = true;
  remover.join();
  return r;
}

bool nothing_named_like(const std::filesystem::path& folder, const std::string& prefix) {
  if (!std::filesystem::exists(folder)) return true;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) return false;
  return true;
}

TEST(RenderPipelineCommand, AFramesFolderRemovedMidRunEndsWithExitOneAndNoVideo) {
  TempDir dir;
  write_text(dir / "s.toml", kScenario);
  const auto frames = dir / "frames";
  const auto r = run_and_remove_when_seen(
      render_args(dir, "v.mp4", "--frames 5000 --frames-dir '" + frames.string() + "'"),
      [&] { return std::filesystem::exists(frames / "frame_000002.png"); }, frames);
  EXPECT_EQ(r.exit_code, 1) << r.err;  // 124 would mean it hung until the deadline
  EXPECT_NE(r.err.find("frame_"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "v.mp4"));
  EXPECT_TRUE(nothing_named_like(dir.path(), "v.mp4")) << "a temporary video was left behind";
  std::printf("%s", r.err.c_str());
}

TEST(RenderPipelineCommand, AVideoFolderRemovedMidRunEndsWithExitOneAndNoVideo) {
  TempDir dir;
  write_text(dir / "s.toml", kScenario);
  const auto out = dir / "videos";
  const auto r = run_and_remove_when_seen(
      render_args(dir, "videos/v.mp4", "--frames 600"), [&] { return !nothing_named_like(out, "v.mp4.tmp-"); }, out);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "v.mp4"));
  std::printf("%s", r.err.c_str());
}

TEST(BenchRenderCommand, PrintsTheFrameRateTheStagesAndThePeakMemory) {
  const auto r = run_with_deadline("bench render --size 160x90 --frames 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("160x90: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("render stats: 5 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("peak RSS"), std::string::npos) << r.out;
  std::printf("%s", r.out.c_str());
  EXPECT_EQ(run_with_deadline("bench render --size 161x90").exit_code, 2);
}

}  // namespace
}  // namespace ff::test

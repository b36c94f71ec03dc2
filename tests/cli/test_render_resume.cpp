// `formflight render` into a PNG folder, killed and resumed: a 160-frame render at 320x180 with
// the overlay and --timeseries, checkpointed after every frame, is killed with SIGKILL a few
// milliseconds after frame 30 is on disk, resumed and killed again with SIGKILL once frame 75 is,
// resumed and stopped with SIGTERM once frame 120 is (exit 143, the resume hint), then resumed to
// the end. Every frame PNG and the time series are byte-identical to an uninterrupted render's,
// compared file by file (temporary files a SIGKILL caught mid-write, `*.tmp-PID`, are left out;
// docs/RELIABILITY.md). A damaged checkpoint, a changed scenario, a fresh render into the
// interrupted folder without --force and --resume of MP4 output are refused (exit 2). About 10 s.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "support/frames_resume_support.hpp"
#include "support/reliability_support.hpp"
#include "support/replay_support.hpp"

namespace ff {
namespace {

namespace fs = std::filesystem;
using test::frame_file;
using test::same_folder;
using namespace std::chrono_literals;

constexpr const char* kScenario =
    "title = \"render resume\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\nthrusters = \"all\"\n"
    "[formation]\nsatellites = 2\na_km = 7000.0\ne = 0.01\ni_deg = 30.0\n[run]\nduration_tu = 300.0\nsample_tu = 0.5\n";

std::vector<std::string> render_args(const fs::path& scenario, const fs::path& out) {
  return {"render",
          scenario.string(),
          "--out",
          out.string(),
          "--size",
          "320x180",
          "--frames",
          "160",
          "--timeseries",
          (out / "timeseries.csv").string(),
          "--checkpoint-every",
          "1e-9",  // after every frame
          "--quiet"};
}

std::vector<std::string> resume_args(const fs::path& out) {
  return {"render", "--resume", out.string(), "--checkpoint-every", "1e-9", "--quiet"};
}

class RenderResume : public test::ResumeSuite {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    test::write_text(path("s.toml"), kScenario);
    const fs::path ref = path("ref");
    reference_ = new test::ProcessResult(test::run_formflight(
        "render " + test::quoted(path("s.toml")) + " --out " + test::quoted(ref) +
        " --size 320x180 --frames 160 --timeseries " + test::quoted(ref / "timeseries.csv") + " --quiet"));
  }
};

TEST_F(RenderResume, KilledAndResumedRenderWritesTheSameFrames) {
  ASSERT_EQ(reference_->exit_code, 0) << reference_->err;
  ASSERT_TRUE(fs::exists(frame_file(path("ref"), 159)));
  ASSERT_FALSE(fs::exists(path("ref") / "checkpoint.ffck")) << "a finished render removes its checkpoint";
  const fs::path out = path("killed");
  bool hit = false;

  // Session 1: SIGKILL 3 ms after frame 30 is on disk.
  pid_t pid = test::spawn_formflight(render_args(path("s.toml"), out), path("log1"));
  int code = test::signal_when(
      pid, [&] { return fs::exists(frame_file(out, 30)); }, 3ms, SIGKILL, hit);
  ASSERT_TRUE(hit) << "the render ended before the first kill (exit " << code << ")";
  ASSERT_TRUE(fs::exists(out / "checkpoint.ffck"));
  // Frames before a checkpoint are checked, never written again: frame 0 keeps its file.
  const fs::file_time_type frame0_time = fs::last_write_time(frame_file(out, 0));

  // A copy with its checkpoint damaged by one bit: refused, nothing written.
  test::expect_damaged_checkpoint_refused("render", out, path("damaged"));

  // A fresh render into the folder is refused and points at --resume.
  {
    const test::ProcessResult r = test::run_formflight("render " + test::quoted(path("s.toml")) +
                                                       " --quiet --frames 160 --out " + test::quoted(out));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("formflight render --resume"), std::string::npos) << r.err;
  }

  // Session 2: resumed, SIGKILL once frame 75 is on disk (no delay: the kill may land inside a write).
  pid = test::spawn_formflight(resume_args(out), path("log2"));
  code = test::signal_when(
      pid, [&] { return fs::exists(frame_file(out, 75)); }, 0ms, SIGKILL, hit);
  ASSERT_TRUE(hit) << "the resumed render ended before the second kill (exit " << code << ")";

  // Session 3: resumed, SIGTERM once frame 120 is on disk: a checkpoint, exit 143, the hint.
  pid = test::spawn_formflight(resume_args(out), path("log3"));
  code = test::signal_when(
      pid, [&] { return fs::exists(frame_file(out, 120)); }, 3ms, SIGTERM, hit);
  ASSERT_TRUE(hit) << "the resumed render ended before the SIGTERM (exit " << code << ")";
  EXPECT_EQ(code, 128 + SIGTERM) << test::read_text(path("log3"));
  EXPECT_NE(test::read_text(path("log3"))
                .find("checkpoint written; continue with: formflight render --resume " + out.string()),
            std::string::npos)
      << test::read_text(path("log3"));
  EXPECT_FALSE(fs::exists(frame_file(out, 159))) << "the SIGTERM came too late to test anything";
  EXPECT_FALSE(fs::exists(out / "timeseries.csv")) << "the time series is written at the end";

  // Session 4: to the end, naming the scenario (optional) as well.
  const test::ProcessResult last =
      test::run_formflight("render --quiet --resume " + test::quoted(out) + " " + test::quoted(path("s.toml")));
  ASSERT_EQ(last.exit_code, 0) << last.err;
  EXPECT_FALSE(fs::exists(out / "checkpoint.ffck"));
  std::string why;
  EXPECT_TRUE(same_folder(out, path("ref"), why)) << why;
  EXPECT_EQ(test::final_names(out).size(), 161u);  // 160 frames and timeseries.csv
  EXPECT_EQ(fs::last_write_time(frame_file(out, 0)), frame0_time) << "a resume wrote frame 0 again";
}

TEST_F(RenderResume, ChangedScenarioIsRefused) {
  const fs::path scenario = path("changed.toml"), out = path("changed");
  test::write_text(scenario, kScenario);
  bool hit = false;
  const pid_t pid = test::spawn_formflight(render_args(scenario, out), path("log_changed"));
  test::signal_when(
      pid, [&] { return fs::exists(frame_file(out, 5)); }, 0ms, SIGKILL, hit);
  ASSERT_TRUE(hit);
  test::write_text(scenario, std::string(kScenario) + "# changed\n");
  const test::ProcessResult r = test::run_formflight("render --quiet --resume " + test::quoted(out));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("changed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(frame_file(out, 159)));
}

TEST_F(RenderResume, Mp4OutputIsNotResumable) {
  const fs::path folder = path("video");
  fs::create_directories(folder);
  const test::ProcessResult r = test::run_formflight("render --quiet --resume " + test::quoted(folder / "v.mp4"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("MP4 output is not resumable"), std::string::npos) << r.err;
  const test::ProcessResult with_out = test::run_formflight("render --quiet --resume " + test::quoted(folder) +
                                                            " --out " + test::quoted(folder / "v.mp4"));
  EXPECT_EQ(with_out.exit_code, 2) << with_out.err;
  EXPECT_NE(with_out.err.find("MP4 output is not resumable"), std::string::npos) << with_out.err;
  // A folder without a checkpoint (an MP4 render writes none) is refused too.
  const test::ProcessResult none = test::run_formflight("render --quiet --resume " + test::quoted(folder));
  EXPECT_EQ(none.exit_code, 2) << none.err;
}

// Designed to fail: the folder comparison notices one changed byte in one frame.
TEST_F(RenderResume, ComparisonRejectsAChangedFrame) {
  ASSERT_EQ(reference_->exit_code, 0) << reference_->err;
  std::string why;
  EXPECT_FALSE(test::same_folder_accepts_a_changed_frame(path("ref"), path("copy"), 100, why)) << why;
}

}  // namespace
}  // namespace ff

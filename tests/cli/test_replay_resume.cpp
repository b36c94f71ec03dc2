// `formflight replay` into a PNG folder, killed and resumed: a replay with overlay drags, clicks,
// thruster sets and a snapshot, checkpointed after every frame, is killed with SIGKILL once frame
// 40 is on disk, resumed and killed again once frame 110 is, resumed and stopped with SIGTERM once
// frame 170 is (exit 143, the resume hint), then resumed to the end with --hash. Every frame PNG
// and the snapshot are byte-identical to an uninterrupted run's, no other file is left (but the
// `*.tmp-PID` of a write a SIGKILL interrupted, which may be deleted), and the
// --hash output (simulation and image hash of every frame) is identical. A damaged checkpoint and
// a changed replay file are refused (exit 2). An MP4 replay killed with SIGKILL leaves no file
// under its name (MP4 output is not resumable). About 10 s.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "support/frames_resume_support.hpp"
#include "support/reliability_support.hpp"
#include "support/replay_support.hpp"

namespace ff {
namespace {

namespace fs = std::filesystem;
using test::frame_file;
using test::same_folder;
using namespace std::chrono_literals;

// 240 frames of 10 tu at 480x270: a drag of the Epsilon slider over frames 8..28, satellite 1's
// thruster off at frame 12 and on at 30, a click on satellite 2's thruster at frame 40, so that
// the trails, the Hill panel, the strip chart and ImGui's state before each kill point differ
// from a fresh start.
std::string replay_text() {
  return "scenario \"" + test::scenario_asset("tandem.toml").string() +
         "\"\nsize 480x270\nfps 30\noverlay on\ntime-per-frame 10tu\nframes 240\nchapter \"start\"\n"
         "@frame 8\ndrag \"Epsilon\" 0.5 0.6 over 20 frames\n@frame 12\nset thruster.1 off\nsnapshot \"off\"\n"
         "@frame 30\nset thruster.1 on\n@frame 40\nclick \"Thrusters/Satellite 2\"\n";
}

class ReplayResume : public test::ResumeSuite {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    test::write_text(dir_->path() / "t.replay", replay_text());
    reference_ =
        new test::ProcessResult(test::run_formflight("replay " + test::quoted(dir_->path() / "t.replay") +
                                                     " --quiet --hash --out " + test::quoted(dir_->path() / "ref")));
  }
};

TEST_F(ReplayResume, KilledAndResumedReplayWritesTheSameFramesAndHashes) {
  ASSERT_EQ(reference_->exit_code, 0) << reference_->err;
  const fs::path out = path("killed");
  const std::string replay = path("t.replay").string(), out_arg = out.string();
  bool hit = false;

  // Session 1: SIGKILL a few milliseconds after frame 40 is on disk.
  pid_t pid = test::spawn_formflight({"replay", replay, "--out", out_arg, "--checkpoint-every", "1e-9", "--quiet"},
                                     path("log1"));
  int code = test::signal_when(
      pid, [&] { return fs::exists(frame_file(out, 40)); }, 3ms, SIGKILL, hit);
  ASSERT_TRUE(hit) << "the replay ended before the first kill (exit " << code << ")";
  ASSERT_TRUE(fs::exists(out / "checkpoint.ffck"));

  // A copy with its checkpoint damaged by one bit: refused, nothing written.
  test::expect_damaged_checkpoint_refused("replay", out, path("damaged"));

  // A fresh start into the folder is refused and points at --resume.
  {
    const test::ProcessResult r =
        test::run_formflight("replay " + test::quoted(path("t.replay")) + " --quiet --out " + test::quoted(out));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("formflight replay --resume"), std::string::npos) << r.err;
  }

  // Session 2: resumed, SIGKILL once frame 110 is on disk.
  pid = test::spawn_formflight({"replay", "--resume", out_arg, "--checkpoint-every", "1e-9", "--quiet"}, path("log2"));
  code = test::signal_when(
      pid, [&] { return fs::exists(frame_file(out, 110)); }, 3ms, SIGKILL, hit);
  ASSERT_TRUE(hit) << "the resumed replay ended before the second kill (exit " << code << ")";

  // Session 3: resumed, SIGTERM once frame 170 is on disk: a checkpoint, exit 143, the hint.
  pid = test::spawn_formflight({"replay", "--resume", out_arg, "--checkpoint-every", "1e-9", "--quiet"}, path("log3"));
  code = test::signal_when(
      pid, [&] { return fs::exists(frame_file(out, 170)); }, 3ms, SIGTERM, hit);
  ASSERT_TRUE(hit) << "the resumed replay ended before the SIGTERM (exit " << code << ")";
  EXPECT_EQ(code, 128 + SIGTERM) << test::read_text(path("log3"));
  EXPECT_NE(
      test::read_text(path("log3")).find("checkpoint written; continue with: formflight replay --resume " + out_arg),
      std::string::npos)
      << test::read_text(path("log3"));
  EXPECT_FALSE(fs::exists(frame_file(out, 239))) << "the SIGTERM came too late to test anything";

  // Session 4: to the end, with the hash log.
  const test::ProcessResult last = test::run_formflight("replay --quiet --hash --resume " + test::quoted(out));
  ASSERT_EQ(last.exit_code, 0) << last.err;
  EXPECT_EQ(last.out, reference_->out) << "the --hash output differs from the uninterrupted run's";
  std::string why;
  EXPECT_TRUE(same_folder(out, path("ref"), why)) << why;
}

TEST_F(ReplayResume, ChangedReplayFileIsRefused) {
  const fs::path replay = path("changed.replay"), out = path("changed");
  test::write_text(replay, replay_text());
  bool hit = false;
  const pid_t pid = test::spawn_formflight(
      {"replay", replay.string(), "--out", out.string(), "--checkpoint-every", "1e-9", "--quiet"}, path("log_changed"));
  test::signal_when(
      pid, [&] { return fs::exists(frame_file(out, 5)); }, 0ms, SIGKILL, hit);
  ASSERT_TRUE(hit);
  test::write_text(replay, replay_text() + "# changed\n");
  const test::ProcessResult r = test::run_formflight("replay --quiet --resume " + test::quoted(out));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("changed"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(frame_file(out, 239)));
}

TEST_F(ReplayResume, KilledMp4ReplayLeavesNoFileUnderItsName) {
  const fs::path folder = path("video"), video = folder / "v.mp4";
  fs::create_directories(folder);
  bool hit = false;
  const auto temporary_written = [&] {
    for (const std::string& name : test::file_names(folder))
      if (name.rfind("v.mp4.tmp-", 0) == 0 && test::size_or_zero(folder / name) > 0) return true;
    return false;
  };
  const pid_t pid = test::spawn_formflight({"replay", path("t.replay").string(), "--out", video.string(), "--quiet"},
                                           path("log_video"));
  test::signal_when(pid, temporary_written, 20ms, SIGKILL, hit);
  ASSERT_TRUE(hit) << "the MP4 replay ended before the kill";
  EXPECT_FALSE(fs::exists(video));
  EXPECT_FALSE(fs::exists(folder / "checkpoint.ffck")) << "MP4 output is not checkpointed";
  const test::ProcessResult r = test::run_formflight("replay --quiet --resume " + test::quoted(folder));
  EXPECT_EQ(r.exit_code, 2) << r.err;
}

// Designed to fail: the folder comparison notices one changed byte in one frame.
TEST_F(ReplayResume, ComparisonRejectsAChangedFrame) {
  ASSERT_EQ(reference_->exit_code, 0) << reference_->err;
  std::string why;
  EXPECT_FALSE(test::same_folder_accepts_a_changed_frame(path("ref"), path("copy"), 100, why)) << why;
}

}  // namespace
}  // namespace ff

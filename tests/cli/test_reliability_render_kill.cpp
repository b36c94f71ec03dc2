// A render killed in the middle (SIGKILL: no chance to clean up; SIGTERM) leaves no unplayable
// file under the final name: the previous MP4 is byte for byte intact, and only the temporary
// NAME.mp4.tmp-PID (never a valid name for a player to pick up) can remain after SIGKILL.
#include <gtest/gtest.h>

#include <string>

#include "support/reliability_support.hpp"

namespace ff::test {
namespace {

using namespace std::chrono_literals;

constexpr const char* kScenario =
    "title = \"render kill\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\nthrusters = \"all\"\n"
    "[formation]\nsatellites = 2\na_km = 7000.0\ne = 0.01\ni_deg = 30.0\n[run]\nduration_tu = 300.0\nsample_tu = 0.5\n";

// True once a file whose name starts with `prefix` exists in `folder` and is not empty.
bool temporary_started(const std::filesystem::path& folder, const std::string& prefix) {
  for (const auto& name : file_names(folder))
    if (name.rfind(prefix, 0) == 0 && size_or_zero(folder / name) > 0) return true;
  return false;
}

void killed_render_keeps_previous_video(int signal) {
  TempDir dir;
  write_text(dir / "s.toml", kScenario);
  const auto video = dir / "movie.mp4";
  ASSERT_EQ(run_formflight("render " + quoted(dir / "s.toml") + " --out " + quoted(video) +
                           " --size 160x90 --frames 4 --quiet")
                .exit_code,
            0);
  const std::string previous = read_text(video);
  ASSERT_GT(previous.size(), 500u);
  const pid_t pid = spawn_formflight({"render", (dir / "s.toml").string(), "--out", video.string(), "--size", "320x240",
                                      "--frames", "3000", "--quiet", "--force"},
                                     dir / "log");
  bool hit = false;
  const int rc = signal_when(
      pid, [&] { return temporary_started(dir.path(), "movie.mp4.tmp-"); }, 50ms, signal, hit);
  ASSERT_TRUE(hit) << "the render ended before the signal";
  EXPECT_NE(rc, 0);
  EXPECT_TRUE(read_text(video) == previous) << "the final name changed";
  for (const auto& name : file_names(dir.path()))
    EXPECT_TRUE(name == "movie.mp4" || name == "s.toml" || name == "log" || name.rfind("movie.mp4.tmp-", 0) == 0)
        << name;
}

TEST(RenderKill, SigkillLeavesThePreviousVideo) { killed_render_keeps_previous_video(SIGKILL); }
TEST(RenderKill, SigtermLeavesThePreviousVideo) { killed_render_keeps_previous_video(SIGTERM); }

}  // namespace
}  // namespace ff::test

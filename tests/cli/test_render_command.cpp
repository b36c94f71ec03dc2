// `formflight render` end to end: the MP4 decodes back with the right frames, size and duration;
// drawing frames changes no bit of the simulation (the render's diagnostics at the frame times
// equal those of `formflight run` sampled at the same times); PNG output; bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/process_runner.hpp"
#include "support/video_decoder.hpp"

namespace ff::test {
namespace {

const std::string kScenario =
    "title = \"render test\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\n"
    "[formation]\nsatellites = 3\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\ni_deg = 30.0\n"
    "[run]\nduration_tu = 5.5\nsample_tu = 0.5\n";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(RenderCommand, VideoDecodesAndTheTrajectoryIsThatOfRun) {
  TempDir dir;
  write_text(dir / "s.toml", kScenario);
  const auto r = run_formflight("render '" + (dir / "s.toml").string() + "' --out '" + (dir / "a.mp4").string() +
                                "' --frames 12 --fps 24 --time-per-frame 0.5 --size 160x90 --quiet --timeseries '" +
                                (dir / "render.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto video = decode(dir / "a.mp4");
  EXPECT_EQ(video.pts.size(), 12u);
  EXPECT_EQ(video.width, 160);
  EXPECT_EQ(video.height, 90);
  EXPECT_EQ(video.stream_duration * video.time_base.num * 24, 12 * video.time_base.den);  // 12 frames at 24 fps

  const auto run =
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "run").string() + "' --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // Bitwise: the same rows, character for character (shortest round-trip decimals).
  EXPECT_EQ(lines_of(read_text(dir / "render.csv")), lines_of(read_text(dir / "run" / "timeseries.csv")));
}

TEST(RenderCommand, DesignedToFailADifferentTrajectoryIsSeen) {
  // The comparison above must see a run with another time step between frames.
  TempDir dir;
  write_text(dir / "s.toml", kScenario);
  ASSERT_EQ(run_formflight("render '" + (dir / "s.toml").string() + "' --out '" + (dir / "f").string() +
                           "' --frames 12 --time-per-frame 0.5 --size 64x36 --quiet --timeseries '" +
                           (dir / "render.csv").string() + "'")
                .exit_code,
            0);
  std::string other = kScenario;
  other.replace(other.find("epsilon = 1e-6"), 14, "epsilon = 2e-6");
  write_text(dir / "other.toml", other);
  ASSERT_EQ(run_formflight("run '" + (dir / "other.toml").string() + "' --out '" + (dir / "run").string() + "' --quiet")
                .exit_code,
            0);
  EXPECT_NE(lines_of(read_text(dir / "render.csv")), lines_of(read_text(dir / "run" / "timeseries.csv")));
}

TEST(RenderCommand, WritesNumberedPngFrames) {
  TempDir dir;
  write_text(dir / "s.toml", kScenario);
  const auto r = run_formflight("render '" + (dir / "s.toml").string() + "' --out '" + (dir / "frames").string() +
                                "' --frames 5 --size 64x36 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int k = 0; k < 5; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    EXPECT_TRUE(std::filesystem::exists(dir / "frames" / name)) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "frames" / "frame_000005.png"));
}

TEST(RenderCommand, BadInputExitsTwoAndWritesNothing) {
  TempDir dir;
  write_text(dir / "s.toml", kScenario);
  for (const char* args : {"--size 0x90", "--size 161x90", "--size big", "--fps 0", "--frames -3", "--gl vulkan"}) {
    const auto r = run_formflight("render '" + (dir / "s.toml").string() + "' --out '" + (dir / "x.mp4").string() +
                                  "' " + args + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.mp4")) << args;
  }
}

}  // namespace
}  // namespace ff::test

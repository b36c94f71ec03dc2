// Full-size replays (label "long"): every example replay whole, at its own size (1280x720),
// through the command into an MP4, decoded back (frame count and size); every frame's sim hash
// against tests/data/replay_hashes/NAME_full.txt, and the first frames' against the 320x180 run of
// the fast suite (NAME.txt): the frame size does not change the simulation. The epsilon sweep
// drags a slider, whose value depends on the frame size (docs/REPLAY.md), so its first frames are
// compared only up to the first drag's release. FORMFLIGHT_UPDATE_GOLDEN=1 rewrites NAME_full.txt.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "support/process_runner.hpp"
#include "support/replay_support.hpp"
#include "support/video_decoder.hpp"

namespace ff::test {
namespace {

std::filesystem::path hashes(const std::string& file) {
  return (std::filesystem::path(FORMFLIGHT_ASSET_DIR) / ".." / "tests" / "data" / "replay_hashes" / file)
      .lexically_normal();
}

// The first `lines` lines of a hash listing (the `final` line dropped).
std::string first_lines(const std::string& text, std::size_t lines) {
  std::istringstream in(text);
  std::string line, out;
  for (std::size_t i = 0; i < lines && std::getline(in, line); ++i)
    if (line.rfind("frame ", 0) == 0) out += line + "\n";
  return out;
}

void full_size(const std::string& name, long long frames, std::size_t size_independent_frames) {
  TempDir dir;
  const auto out = dir / (name + ".mp4");
  const ProcessResult r = run_formflight("replay '" + replay_asset(name + ".replay").string() + "' --out '" +
                                         out.string() + "' --hash --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto video = decode(out);
  EXPECT_EQ(static_cast<long long>(video.pts.size()), frames);
  EXPECT_EQ(video.width, 1280);
  EXPECT_EQ(video.height, 720);

  const char* update = std::getenv("FORMFLIGHT_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    write_text(hashes(name + "_full.txt"), r.out);
    return;
  }
  EXPECT_EQ(hash_mismatch(read_text(hashes(name + "_full.txt")), r.out, false), "")
      << name << ": full-length sim hashes";
  const std::string fast = read_text(hashes(name + ".txt"));
  EXPECT_EQ(
      hash_mismatch(first_lines(fast, size_independent_frames), first_lines(r.out, size_independent_frames), false), "")
      << name << ": 1280x720 and 320x180 give different simulations";
}

TEST(ReplayFullSize, Fig1ThetaStarts) { full_size("fig1_theta_starts", 600, 130); }
TEST(ReplayFullSize, ThrusterFailure) { full_size("thruster_failure", 900, 305); }
TEST(ReplayFullSize, EpsilonSweepGravity) { full_size("epsilon_sweep_gravity", 600, 60); }
TEST(ReplayFullSize, TriangleBarycentre) { full_size("triangle_barycentre", 900, 40); }

}  // namespace
}  // namespace ff::test

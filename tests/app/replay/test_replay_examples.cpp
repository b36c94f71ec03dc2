// CI frame dumps: every example replay of assets/replays/ at 320x180, its first frames (the
// fast subset; tests/long runs them whole), compared on chosen frames with golden images (the
// renderer's metric: worst 8x8 tile RGB RMS <= 6 levels, test_render_support.hpp) and, frame by
// frame, with the committed simulation hashes in tests/data/replay_hashes/NAME.txt. A changed picture
// writes the candidate into build/tests/data/golden_candidates/ and prints its path; a changed hash
// prints the first differing line. FORMFLIGHT_UPDATE_GOLDEN=1 rewrites both baselines.
#include <gtest/gtest.h>

#include "app/io/state_hash.hpp"
#include "support/render_support.hpp"
#include "support/replay_support.hpp"

namespace ff::test {
namespace {

struct Example {
  std::string name;               // assets/replays/NAME.replay
  long long frames;               // the fast subset: the first frames
  std::vector<long long> golden;  // frames compared with tests/data/golden/replay_NAME_fQ.png
};

const std::vector<Example>& examples() {
  static const std::vector<Example> list = {
      {"fig1_theta_starts", 130, {60, 129}},     // all five starts; the theta = 0 chapter and the camera swing
      {"thruster_failure", 305, {150, 304}},     // two thrusters; satellite 1's thruster off (frame 300)
      {"epsilon_sweep_gravity", 100, {75, 99}},  // the Epsilon slider mid-drag; the applied value
      {"triangle_barycentre", 40, {39}},         // the barycentric split view at 2.7e6 s/s
  };
  return list;
}

std::filesystem::path hash_file(const std::string& name) {
  return (std::filesystem::path(FORMFLIGHT_ASSET_DIR) / ".." / "tests" / "data" / "replay_hashes" / (name + ".txt"))
      .lexically_normal();
}

class ReplayExamples : public ::testing::TestWithParam<Example> {};

TEST_P(ReplayExamples, GoldenFramesAndSimulationHashes) {
  const Example& e = GetParam();
  TempDir dir;
  const ReplayTimeline tl = resolve_replay(parse_replay_file(replay_asset(e.name + ".replay")), asset_directory(),
                                           std::pair{320, 180}, e.frames);
  const ReplayResult result = run_in_process(tl, dir / "out");
  ASSERT_EQ(static_cast<long long>(result.frames.size()), e.frames);
  for (long long q : e.golden) {
    char file[32];
    std::snprintf(file, sizeof file, "frame_%06lld.png", q);
    render::test::expect_matches_golden("replay_" + e.name + "_f" + std::to_string(q),
                                        render::read_image(dir / "out" / file));
  }
  const std::string actual = hash_lines(result);
  if (render::test::golden_update_requested()) {
    std::filesystem::create_directories(hash_file(e.name).parent_path());
    write_text(hash_file(e.name), actual);
    std::printf("wrote %s\n", hash_file(e.name).c_str());
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(hash_file(e.name)))
      << "no committed hashes " << hash_file(e.name) << " (FORMFLIGHT_UPDATE_GOLDEN=1 writes them)";
  const std::string expected = read_text(hash_file(e.name));
  const std::string mismatch = hash_mismatch(expected, actual, false);
  EXPECT_EQ(mismatch, "") << "simulation hashes of " << e.name << " differ from " << hash_file(e.name);
  // Image hashes are exact for one Mesa build only; the golden images above are the portable check.
  std::printf("%s: %lld frames, final sim %s; image hashes %s the committed ones\n", e.name.c_str(), e.frames,
              hash_hex(result.final_sim).c_str(),
              hash_mismatch(expected, actual, true).empty() ? "equal" : "differ from");
}

INSTANTIATE_TEST_SUITE_P(Assets, ReplayExamples, ::testing::ValuesIn(examples()),
                         [](const ::testing::TestParamInfo<Example>& info) { return info.param.name; });

// Designed to fail: a committed hash file with one bit changed, or one frame short, is rejected,
// and a golden frame moved by 3 pixels fails the image metric.
TEST(ReplayExampleChecks, PerturbedBaselinesAreRejected) {
  const std::string committed = read_text(hash_file("fig1_theta_starts"));
  ASSERT_FALSE(committed.empty());
  EXPECT_EQ(hash_mismatch(committed, committed, true), "");
  std::string flipped = committed;
  const std::size_t at = flipped.find(" sim ", flipped.find("frame 7 ")) + 5;
  flipped[at] = static_cast<char>(flipped[at] ^ 0x01);  // one bit of one hex digit ('0' <-> '1', 'a' <-> '`', ...)
  const std::string message = hash_mismatch(committed, flipped, false);
  std::printf("one bit changed: %s\n", message.c_str());
  EXPECT_NE(message.find("line 8: expected 'frame 7 sim "), std::string::npos) << message;
  EXPECT_NE(hash_mismatch(committed, committed.substr(0, committed.rfind("frame ")), false), "");

  const render::RgbaImage golden = render::read_image(render::test::golden_dir() / "replay_fig1_theta_starts_f129.png");
  render::RgbaImage moved = golden;
  for (int y = 0; y < golden.height; ++y)
    for (int x = 0; x < golden.width; ++x)
      for (int c = 0; c < 4; ++c)
        moved.rgba[(static_cast<std::size_t>(y) * golden.width + x) * 4 + c] =
            golden.rgba[(static_cast<std::size_t>(y) * golden.width + std::max(0, x - 3)) * 4 + c];
  EXPECT_TRUE(render::test::matches_golden(golden, golden));
  const double rms = render::test::worst_tile_rms(moved, golden);
  std::printf("frame moved by 3 px: worst tile RMS %.1f levels (threshold %.1f)\n", rms,
              render::test::golden_threshold_levels);
  EXPECT_FALSE(render::test::matches_golden(moved, golden));
}

}  // namespace
}  // namespace ff::test

// Full-size renders (label "long"): the default scenario at 1280x720 and 1920x1080, decoded
// back: frame count, size and duration; and the barycentric split view of the triangle.
#include <gtest/gtest.h>

#include <string>

#include "support/process_runner.hpp"
#include "support/video_decoder.hpp"

namespace ff::test {
namespace {

void render_and_check(const std::string& scenario, const std::string& extra, int width, int height) {
  TempDir dir;
  const auto out = dir / "v.mp4";
  const auto r = run_formflight("render '" + std::string(FORMFLIGHT_ASSET_DIR) + "/scenarios/" + scenario +
                                "' --out '" + out.string() + "' --frames 90 --fps 30 --size " + std::to_string(width) +
                                "x" + std::to_string(height) + " " + extra + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto video = decode(out);
  EXPECT_EQ(video.pts.size(), 90u);
  EXPECT_EQ(video.width, width);
  EXPECT_EQ(video.height, height);
  EXPECT_EQ(video.stream_duration * video.time_base.num * 30, 90 * video.time_base.den);  // 3 s
}

TEST(RenderFullSize, Tandem720p) { render_and_check("tandem.toml", "", 1280, 720); }
TEST(RenderFullSize, Tandem1080p) { render_and_check("tandem.toml", "--camera earth", 1920, 1080); }
TEST(RenderFullSize, TriangleBarycentricSplit) {
  render_and_check("triangle.toml", "--layout split --hill-centre barycentre --time-per-frame 20", 1280, 720);
}

}  // namespace
}  // namespace ff::test

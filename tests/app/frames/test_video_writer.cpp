// VideoWriter (app/frames/video_writer.hpp) and FrameSinks (app/frames/frame_sink.hpp): the MP4 is decoded
// back here with libavformat/libavcodec and compared with the frames that went in; atomicity
// and argument checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/frames/png_sequence_writer.hpp"
#include "app/frames/video_writer.hpp"
#include "support/temp_files.hpp"
#include "support/video_decoder.hpp"

namespace ff {
namespace {

using test::decode;
using test::DecodedVideo;
using test::kBt601;
using test::kBt709;
using test::Matrix;
using test::read_text;
using test::RgbD;
using test::TempDir;
using test::to_rgb;

constexpr int kWidth = 320, kHeight = 180, kFrames = 24;

// ---- the synthetic clip (320x180): four vertical colour bars, 80 px wide, and a 32x32 square
// moving 4 px a frame to the right ----
struct Rgb {
  int r, g, b;
};
constexpr Rgb kBars[4] = {{200, 40, 40}, {40, 180, 60}, {50, 60, 200}, {128, 128, 128}};
constexpr Rgb kSquare = {240, 220, 40};

constexpr int kBarWidth = 80, kSquareSide = 32, kSquareY0 = 64;
int square_x0(int frame, int square_shift_px) { return 4 * frame + square_shift_px; }
bool in_square(int frame, int x, int y, int square_shift_px) {
  const int x0 = square_x0(frame, square_shift_px);
  return x >= x0 && x < x0 + kSquareSide && y >= kSquareY0 && y < kSquareY0 + kSquareSide;
}

Rgb pattern(int frame, int x, int y, int square_shift_px = 0) {
  if (in_square(frame, x, y, square_shift_px)) return kSquare;
  return kBars[std::clamp(x / kBarWidth, 0, 3)];
}

// True if the (2m+1)x(2m+1) window around (x, y) lies in one colour region of the pattern,
// i.e. the pixel is at least m px from every colour edge (frame borders do not count).
bool far_from_edges(int frame, int x, int y, int square_shift_px, int m) {
  const int x0 = square_x0(frame, square_shift_px);
  const bool window_misses_square =
      x + m < x0 || x - m >= x0 + kSquareSide || y + m < kSquareY0 || y - m >= kSquareY0 + kSquareSide;
  if (in_square(frame, x, y, square_shift_px)) {
    return x - m >= x0 && x + m < x0 + kSquareSide && y - m >= kSquareY0 && y + m < kSquareY0 + kSquareSide;
  }
  const int bar = std::clamp(x / kBarWidth, 0, 3);
  const bool window_in_bar = (bar == 0 || x - m >= bar * kBarWidth) && (bar == 3 || x + m < (bar + 1) * kBarWidth);
  return window_misses_square && window_in_bar;
}

std::vector<std::uint8_t> pattern_frame(int frame) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kWidth * kHeight * 4));
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Rgb c = pattern(frame, x, y);
      std::uint8_t* p = &rgba[static_cast<std::size_t>((y * kWidth + x) * 4)];
      p[0] = static_cast<std::uint8_t>(c.r);
      p[1] = static_cast<std::uint8_t>(c.g);
      p[2] = static_cast<std::uint8_t>(c.b);
      p[3] = static_cast<std::uint8_t>(x);  // varying alpha: the video must ignore it
    }
  }
  return rgba;
}

void write_clip(VideoWriter& writer, int frames) {
  for (int k = 0; k < frames; ++k) writer.write(pattern_frame(k).data());
}

struct Expected {
  int square_shift_px = 0;
  Rgb colour_offset{0, 0, 0};
  Matrix matrix = kBt709;
};

// Which pixels are compared and how closely, in 8-bit levels.
struct ColourCheck {
  int margin_px;     // only pixels at least this far from a colour edge are compared
  double tolerance;  // largest accepted |decoded - expected| of any channel
};
// Lossless coding (crf 0): only the colour conversion differs. Near edges, one chroma sample
// per 2x2 pixels, filtered by swscale over one more pixel, mixes colours: margin 2. Rounding
// Y', Cb, Cr to the nearest code gives at most 0.5 * 255/219 + 0.5 * 1.8556 * 255/224 = 1.64
// levels (blue, the largest matrix coefficient); swscale's fixed-point coefficients may add a
// fraction of a level: 2.0.
constexpr ColourCheck kLossless{2, 2.0};
// The default crf 18: x264 codes chroma in 4x4 transforms over 8x8 pixels, so coding errors at
// an edge spread over the block holding it: margin 8. In flat areas crf 18 changes colours by a
// few levels: 6 (2.4 %), well below the 20-level offsets and the shifted square that the
// designed-to-fail test shows to exceed it.
constexpr ColourCheck kCrf18{8, 6.0};

// The largest |decoded - expected| over the channels of the compared pixels of every frame.
double max_colour_error(const DecodedVideo& video, const Expected& e, const ColourCheck& check) {
  const int m = check.margin_px;
  double worst = 0.0;
  for (std::size_t k = 0; k < video.y.size(); ++k) {
    const int frame = static_cast<int>(k);
    for (int y = m; y < kHeight - m; ++y) {
      for (int x = m; x < kWidth - m; ++x) {
        if (!far_from_edges(frame, x, y, e.square_shift_px, m)) continue;
        const Rgb want = pattern(frame, x, y, e.square_shift_px);
        const int c = (y / 2) * (kWidth / 2) + x / 2;
        const RgbD got = to_rgb(video.y[k][y * kWidth + x], video.u[k][c], video.v[k][c], e.matrix);
        worst =
            std::max({worst, std::abs(got.r - (want.r + e.colour_offset.r)),
                      std::abs(got.g - (want.g + e.colour_offset.g)), std::abs(got.b - (want.b + e.colour_offset.b))});
      }
    }
  }
  return worst;
}

bool colours_match(const DecodedVideo& video, const Expected& e, const ColourCheck& check) {
  return max_colour_error(video, e, check) <= check.tolerance;
}

// Where the square is: per frame, the centroid of the decoded pixels whose colour is nearer
// the square's than any bar's, minus the centroid of the square drawn (shifted by
// square_shift_px); the largest |offset| along x or y over all frames, in pixels. Edge pixels
// are blurred about evenly on both sides of an edge, so the centroid is nearly unbiased.
double max_square_offset_px(const DecodedVideo& video, int square_shift_px) {
  const auto distance2 = [](const RgbD& a, const Rgb& b) {
    return (a.r - b.r) * (a.r - b.r) + (a.g - b.g) * (a.g - b.g) + (a.b - b.b) * (a.b - b.b);
  };
  double worst = 0.0;
  for (std::size_t k = 0; k < video.y.size(); ++k) {
    double sum_x = 0.0, sum_y = 0.0, count = 0.0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        const int c = (y / 2) * (kWidth / 2) + x / 2;
        const RgbD got = to_rgb(video.y[k][y * kWidth + x], video.u[k][c], video.v[k][c], kBt709);
        bool square = true;
        for (const Rgb& bar : kBars) square = square && distance2(got, kSquare) < distance2(got, bar);
        if (!square) continue;
        sum_x += x;
        sum_y += y;
        count += 1.0;
      }
    }
    if (count == 0.0) return 1e9;  // no square at all
    const double centre = (kSquareSide - 1) / 2.0;
    const double x0 = square_x0(static_cast<int>(k), square_shift_px);
    worst = std::max({worst, std::abs(sum_x / count - (x0 + centre)), std::abs(sum_y / count - (kSquareY0 + centre))});
  }
  return worst;
}

// A quarter of the smallest displacement (1 px) the check must see; a few edge pixels of the
// 32x32 square classified the other way move its centroid by hundredths of a pixel.
constexpr double kSquareTolerancePx = 0.25;
bool square_in_place(const DecodedVideo& video, int square_shift_px) {
  return max_square_offset_px(video, square_shift_px) <= kSquareTolerancePx;
}

DecodedVideo encode_and_decode(const std::filesystem::path& file, int crf, int threads = 1) {
  VideoWriter writer(file, kWidth, kHeight, 24, crf, "veryfast", threads);
  write_clip(writer, kFrames);
  EXPECT_EQ(writer.frames_written(), kFrames);
  writer.finish();
  return decode(file);
}

// Encoded once for the content tests: 24 fps, veryfast, 1 thread, crf 18 and crf 0.
class EncodedClip : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    video_ = new DecodedVideo(encode_and_decode(*dir_ / "clip.mp4", 18));
    lossless_ = new DecodedVideo(encode_and_decode(*dir_ / "lossless.mp4", 0));
  }
  static void TearDownTestSuite() {
    delete lossless_;
    delete video_;
    delete dir_;
  }
  static TempDir* dir_;
  static DecodedVideo *video_, *lossless_;
};
TempDir* EncodedClip::dir_ = nullptr;
DecodedVideo* EncodedClip::video_ = nullptr;
DecodedVideo* EncodedClip::lossless_ = nullptr;

TEST_F(EncodedClip, HasTheFrameCountSizeDurationAndPixelFormat) {
  const DecodedVideo& v = *video_;
  EXPECT_EQ(v.width, kWidth);
  EXPECT_EQ(v.height, kHeight);
  EXPECT_EQ(v.pix_fmt, AV_PIX_FMT_YUV420P);
  EXPECT_EQ(v.stream_frames, kFrames);
  ASSERT_EQ(v.pts.size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(av_cmp_q(v.avg_frame_rate, AVRational{24, 1}), 0);
  // Integer ticks: frame k starts at exactly k/24 s, the stream lasts exactly 24/24 s.
  for (int k = 0; k < kFrames; ++k) EXPECT_EQ(v.pts[k] * v.time_base.num * 24, k * v.time_base.den) << k;
  EXPECT_EQ(v.stream_duration * v.time_base.num, v.time_base.den);
  // The container's duration is stored in ms (mvhd time scale 1000): 1 ms.
  EXPECT_NEAR(v.format_duration_us, 1'000'000, 1000);
}

TEST_F(EncodedClip, IsTaggedBt709LimitedRangeSrgbTransfer) {
  EXPECT_EQ(video_->matrix, AVCOL_SPC_BT709);
  EXPECT_EQ(video_->range, AVCOL_RANGE_MPEG);
  EXPECT_EQ(video_->primaries, AVCOL_PRI_BT709);
  EXPECT_EQ(video_->transfer, AVCOL_TRC_IEC61966_2_1);
}

TEST_F(EncodedClip, LosslessPixelsShowTheBt709LimitedRangeConversion) {
  const double error = max_colour_error(*lossless_, Expected{}, kLossless);
  std::printf("crf 0: max colour error %.3f levels (margin %d px)\n", error, kLossless.margin_px);
  EXPECT_TRUE(colours_match(*lossless_, Expected{}, kLossless));
}

TEST_F(EncodedClip, Crf18PixelsStayCloseToTheInput) {
  const double error = max_colour_error(*video_, Expected{}, kCrf18);
  std::printf("crf 18: max colour error %.3f levels (margin %d px)\n", error, kCrf18.margin_px);
  EXPECT_TRUE(colours_match(*video_, Expected{}, kCrf18));
}

TEST_F(EncodedClip, SquareIsWhereItWasDrawnInEveryFrame) {
  std::printf("square centroid offset: crf 18 %.3f px, crf 0 %.3f px\n", max_square_offset_px(*video_, 0),
              max_square_offset_px(*lossless_, 0));
  EXPECT_TRUE(square_in_place(*video_, 0));
  EXPECT_TRUE(square_in_place(*lossless_, 0));
}

// Designed to fail: the same comparisons reject wrong colours, a square shifted by one pixel,
// a square shifted beyond the colour margin, and, for the lossless clip, a decode with the
// BT.601 matrix (so the BT.709 claim is checked, not assumed).
TEST_F(EncodedClip, ChecksRejectWrongColoursShiftedSquareAndWrongMatrix) {
  const Expected wrong_red{0, {20, 0, 0}, kBt709}, wrong_blue{0, {0, 0, -20}, kBt709}, shifted{12, {0, 0, 0}, kBt709};
  EXPECT_FALSE(colours_match(*video_, wrong_red, kCrf18));
  EXPECT_FALSE(colours_match(*video_, wrong_blue, kCrf18));
  EXPECT_FALSE(colours_match(*video_, shifted, kCrf18));
  const Expected slightly_green{0, {0, 5, 0}, kBt709}, shifted_4px{4, {0, 0, 0}, kBt709}, bt601{0, {0, 0, 0}, kBt601};
  EXPECT_FALSE(colours_match(*lossless_, slightly_green, kLossless));
  EXPECT_FALSE(colours_match(*lossless_, shifted_4px, kLossless));
  EXPECT_FALSE(colours_match(*lossless_, bt601, kLossless));
  for (const int shift_px : {1, -1}) {
    EXPECT_FALSE(square_in_place(*video_, shift_px));
    EXPECT_FALSE(square_in_place(*lossless_, shift_px));
  }
  std::printf("crf 18: red +20 %.1f, blue -20 %.1f, square shifted 12 px %.1f levels; 1 px shift %.3f px\n",
              max_colour_error(*video_, wrong_red, kCrf18), max_colour_error(*video_, wrong_blue, kCrf18),
              max_colour_error(*video_, shifted, kCrf18), max_square_offset_px(*video_, 1));
  std::printf("crf 0: green +5 %.1f, square shifted 4 px %.1f, BT.601 decode %.1f levels\n",
              max_colour_error(*lossless_, slightly_green, kLossless),
              max_colour_error(*lossless_, shifted_4px, kLossless), max_colour_error(*lossless_, bt601, kLossless));
}

TEST(VideoWriter, RationalFrameRateGivesExactTimes) {
  TempDir dir;
  VideoWriter writer(dir / "ntsc.mp4", kWidth, kHeight, FrameRate(30000, 1001));
  write_clip(writer, 12);
  writer.finish();
  const DecodedVideo v = decode(dir / "ntsc.mp4");
  ASSERT_EQ(v.pts.size(), 12u);
  EXPECT_EQ(av_cmp_q(v.avg_frame_rate, AVRational{30000, 1001}), 0);
  for (int k = 0; k < 12; ++k) EXPECT_EQ(v.pts[k] * v.time_base.num * 30000, k * 1001LL * v.time_base.den) << k;
  EXPECT_EQ(v.stream_duration * v.time_base.num * 30000, 12 * 1001LL * v.time_base.den);
}

TEST(VideoWriter, TwoEncoderThreadsGiveAFaithfulClip) {
  TempDir dir;
  const DecodedVideo v = encode_and_decode(dir / "two.mp4", 18, 2);
  EXPECT_EQ(v.pts.size(), static_cast<std::size_t>(kFrames));
  EXPECT_TRUE(colours_match(v, Expected{}, kCrf18));
  EXPECT_TRUE(square_in_place(v, 0));
}

std::vector<std::filesystem::path> files_in(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) files.push_back(entry.path());
  return files;
}

TEST(VideoWriter, WritesToATemporaryNameAndLeavesNothingWithoutFinish) {
  TempDir dir;
  {
    VideoWriter writer(dir / "clip.mp4", kWidth, kHeight, 24);
    write_clip(writer, 5);
    const auto files = files_in(dir.path());
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(files[0].filename().string().rfind("clip.mp4.tmp-", 0), 0u) << files[0];
  }
  EXPECT_TRUE(files_in(dir.path()).empty());
}

TEST(VideoWriter, MissingFolderThrowsIoErrorWithTheReason) {
  TempDir dir;
  try {
    VideoWriter writer(dir / "missing" / "clip.mp4", kWidth, kHeight, 24);
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("missing/clip.mp4"), std::string::npos) << message;
    EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
  }
  EXPECT_TRUE(files_in(dir.path()).empty());
}

TEST(VideoWriter, FailureKeepsThePreviousFile) {
  TempDir dir;
  const auto final_path = dir / "clip.mp4";
  write_file_atomically(final_path, "previous video");
  VideoWriter writer(final_path, kWidth, kHeight, 24);
  write_clip(writer, 5);
  for (const auto& file : files_in(dir.path())) {
    if (file != final_path) std::filesystem::remove(file);  // the temporary file vanishes mid-way
  }
  try {
    writer.finish();
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    std::printf("temporary file removed: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("cannot write " + final_path.string()), std::string::npos);
  }
  EXPECT_EQ(read_text(final_path), "previous video");
  EXPECT_EQ(files_in(dir.path()).size(), 1u);
  EXPECT_THROW(writer.write(pattern_frame(0).data()), std::logic_error);
}

TEST(VideoWriter, OutputFolderRemovedMidwayThrowsAndLeavesNoFile) {
  TempDir dir;
  const auto folder = dir / "out";
  std::filesystem::create_directory(folder);
  VideoWriter writer(folder / "clip.mp4", kWidth, kHeight, 24);
  write_clip(writer, 5);
  std::filesystem::remove_all(folder);
  try {
    write_clip(writer, 5);
    writer.finish();
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    std::printf("folder removed: %s\n", e.what());
  }
  EXPECT_FALSE(std::filesystem::exists(folder));
}

TEST(VideoWriter, RenameOntoADirectoryFailsAndKeepsIt) {
  TempDir dir;
  const auto final_path = dir / "clip.mp4";
  std::filesystem::create_directory(final_path);
  write_file_atomically(final_path / "inside.txt", "kept");
  VideoWriter writer(final_path, kWidth, kHeight, 24);
  write_clip(writer, 3);
  try {
    writer.finish();
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("renaming"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(final_path / "inside.txt"), "kept");
  EXPECT_EQ(files_in(dir.path()).size(), 1u);
}

// The message of the std::invalid_argument thrown by constructing a writer.
std::string rejection(int width, int height, FrameRate fps, int crf = 18, const char* preset = "veryfast",
                      int threads = 1) {
  TempDir dir;
  try {
    VideoWriter writer(dir / "clip.mp4", width, height, fps, crf, preset, threads);
  } catch (const std::invalid_argument& e) {
    if (!files_in(dir.path()).empty()) return "a file was created";
    return e.what();
  }
  return "accepted";
}

TEST(VideoWriter, RejectsBadArgumentsWithClearMessages) {
  EXPECT_EQ(rejection(65, 48, 24), "video: frame size 65x48 has an odd side; yuv420p needs even width and height");
  EXPECT_EQ(rejection(64, 47, 24), "video: frame size 64x47 has an odd side; yuv420p needs even width and height");
  EXPECT_EQ(rejection(0, 48, 24), "video: frame size 0x48 is outside 2..16384 pixels per side");
  EXPECT_EQ(rejection(64, 16386, 24), "video: frame size 64x16386 is outside 2..16384 pixels per side");
  const std::string fps_message = " must have a positive numerator and denominator";
  EXPECT_EQ(rejection(64, 48, 0), "video: frame rate 0/1" + fps_message);
  EXPECT_EQ(rejection(64, 48, -24), "video: frame rate -24/1" + fps_message);
  EXPECT_EQ(rejection(64, 48, FrameRate(30, 0)), "video: frame rate 30/0" + fps_message);
  EXPECT_EQ(rejection(64, 48, 24, -1), "video: crf -1 is outside 0..51");
  EXPECT_EQ(rejection(64, 48, 24, 52), "video: crf 52 is outside 0..51");
  EXPECT_EQ(rejection(64, 48, 24, 18, "fastest"),
            "video: unknown x264 preset \"fastest\" (one of ultrafast, superfast, veryfast, faster, fast, medium, "
            "slow, slower, veryslow, placebo)");
  EXPECT_EQ(rejection(64, 48, 24, 18, "veryfast", 0), "video: encoder thread count 0 is outside 1..16");
  EXPECT_EQ(rejection(64, 48, 24, 18, "veryfast", 17), "video: encoder thread count 17 is outside 1..16");
  // The bounds themselves are accepted.
  EXPECT_EQ(rejection(2, 2, FrameRate(1, 1000), 0, "ultrafast", 1), "accepted");
  EXPECT_EQ(rejection(64, 48, 240, 51, "placebo", 16), "accepted");
}

TEST(VideoWriter, MisuseIsALogicError) {
  TempDir dir;
  {
    VideoWriter empty(dir / "empty.mp4", kWidth, kHeight, 24);
    EXPECT_THROW(empty.finish(), std::logic_error);  // no frame: no file
  }
  EXPECT_TRUE(files_in(dir.path()).empty());
  VideoWriter writer(dir / "clip.mp4", kWidth, kHeight, 24);
  EXPECT_THROW(writer.write(nullptr), std::invalid_argument);
  write_clip(writer, 2);
  writer.finish();
  EXPECT_THROW(writer.write(pattern_frame(0).data()), std::logic_error);
  EXPECT_THROW(writer.finish(), std::logic_error);
  EXPECT_EQ(decode(dir / "clip.mp4").pts.size(), 2u);
}

TEST(FrameSinks, FeedsVideoAndPngSequenceTogether) {
  TempDir dir;
  std::vector<std::unique_ptr<FrameSink>> sinks;
  sinks.push_back(std::make_unique<VideoWriter>(dir / "clip.mp4", kWidth, kHeight, 24));
  sinks.push_back(std::make_unique<PngSequenceWriter>(dir.path(), kWidth, kHeight, "f%03d.png", 1));
  FrameSinks both(std::move(sinks));
  EXPECT_EQ(both.width_px(), kWidth);
  EXPECT_EQ(both.height_px(), kHeight);
  for (int k = 0; k < 4; ++k) both.write(pattern_frame(k).data());
  both.finish();
  EXPECT_EQ(both.frames_written(), 4);
  EXPECT_EQ(decode(dir / "clip.mp4").pts.size(), 4u);
  for (const char* name : {"f001.png", "f002.png", "f003.png", "f004.png"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / name)) << name;
  }
  EXPECT_EQ(files_in(dir.path()).size(), 5u);
}

TEST(FrameSinks, RejectsEmptyNullAndMismatchedSinks) {
  TempDir dir;
  EXPECT_THROW(FrameSinks({}), std::invalid_argument);
  std::vector<std::unique_ptr<FrameSink>> with_null;
  with_null.push_back(nullptr);
  EXPECT_THROW(FrameSinks(std::move(with_null)), std::invalid_argument);
  std::vector<std::unique_ptr<FrameSink>> mismatched;
  mismatched.push_back(std::make_unique<PngSequenceWriter>(dir.path(), 64, 48));
  mismatched.push_back(std::make_unique<PngSequenceWriter>(dir.path(), 64, 50));
  try {
    FrameSinks sinks(std::move(mismatched));
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "frame output: sinks of different frame sizes (64x48 and 64x50)");
  }
}

}  // namespace
}  // namespace ff

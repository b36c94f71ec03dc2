#pragma once
// MP4 video of rendered frames: H.264 by libx264 through libavcodec, 4:2:0 (yuv420p), constant
// frame rate (frame k has pts k in a time base of 1/fps, and lasts one frame, so the duration is
// frames / fps), "+faststart" (the index at the front, for streaming and quick seeking).
//
// Colour: the RGBA frames are converted by libswscale with the ITU-R BT.709 matrix into limited
// ("TV", 16..235 / 16..240) range, and the stream is tagged so: matrix BT.709, primaries BT.709,
// range limited, transfer IEC 61966-2-1 (sRGB), since the renderer's pixels are sRGB-encoded.
// Alpha is dropped. Width and height must be even (4:2:0 halves both for chroma); odd sizes
// are rejected rather than padded, so the video shows exactly the rendered frame.
//
// Atomicity: the file is written to "<final>.tmp-<pid>" in the same folder; finish() writes
// the trailer, closes, fsyncs and renames it onto the final path. A writer destroyed without
// finish(), or any failure, removes the temporary file, so the final path holds either a
// complete video or what it held before.
//
// Threads: the encoder uses `threads` x264 frame threads; the default 1 leaves the machine's
// other core to the simulation and the renderer. libav's informational log lines (x264's
// banner and statistics) are silenced by lowering libav's global log level to warnings.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "app/frames/frame_sink.hpp"

namespace ff {

// Frames per second as numerator / denominator: FrameRate(30) or FrameRate(30000, 1001).
struct FrameRate {
  constexpr FrameRate(int frames_per_s) : numerator(frames_per_s), denominator(1) {}  // implicit: FrameRate fps = 30
  constexpr FrameRate(int numerator_, int denominator_) : numerator(numerator_), denominator(denominator_) {}
  int numerator;
  int denominator;
};

class VideoWriter final : public FrameSink {
 public:
  // width_px, height_px: even, 2..16384 (the PNG writer's bound; H.264's highest level allows
  //   up to 16880 pixels per side).
  // fps: numerator and denominator positive.
  // crf: x264's constant rate factor, 0..51 (0 is lossless and needs a High 4:4:4 Predictive
  //   decoder; 18 is visually near-lossless; +6 roughly halves the bit rate).
  // preset: an x264 preset name, ultrafast, superfast, veryfast, faster, fast, medium, slow,
  //   slower, veryslow or placebo (slower ones are smaller at equal crf).
  // threads: x264 frame threads, 1..16 (libav's libx264 wrapper advises against more than 16).
  // Throws std::invalid_argument (naming the value) for bad arguments, before any file is
  // created, and IoError for libav failures (e.g. the folder does not exist).
  VideoWriter(std::filesystem::path final_path, int width_px, int height_px, FrameRate fps, int crf = 18,
              std::string_view preset = "veryfast", int threads = 1);
  ~VideoWriter() override;  // without a successful finish(): removes the temporary file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Encodes one top-down RGBA8 frame (width_px * height_px * 4 bytes). Throws IoError with
  // libav's error text on failure (the writer is then closed and its temporary file removed),
  // std::logic_error after finish() or after a failure.
  void write(const std::uint8_t* rgba) override;
  // Flushes the encoder, writes the trailer, fsyncs and renames onto the final path. Throws
  // IoError on failure (the final path then keeps its previous content) and std::logic_error
  // when no frame was written (an MP4 without frames is not a video) or when called twice.
  void finish() override;
  long long frames_written() const override { return frames_; }
  int width_px() const override { return width_px_; }
  int height_px() const override { return height_px_; }
  const std::filesystem::path& path() const { return final_path_; }
  // Wall time (steady_clock) spent so far converting RGBA to yuv420p in write(), seconds; the
  // rest of write() and finish() is encoding and muxing. For the render pipeline's statistics.
  double conversion_s() const { return conversion_s_; }

 private:
  struct Libav;
  [[noreturn]] void fail(const std::string& what);
  void check(int libav_result, const char* call);
  void send_and_drain(bool flush);

  std::filesystem::path final_path_, temp_path_;
  int width_px_, height_px_;
  std::unique_ptr<Libav> av_;  // null once closed (finished or failed)
  long long frames_ = 0;
  double conversion_s_ = 0.0;
  bool finished_ = false;
};

}  // namespace ff

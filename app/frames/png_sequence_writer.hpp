#pragma once
// PNG output of rendered frames through stb_image_write: RGBA, 8 bits per channel, colour
// type 6, no gamma or colour chunks (the pixels are the renderer's sRGB-encoded values, which
// is what viewers assume for an untagged PNG). Deflate level 8 is set explicitly (stb's
// default; stb's "level" is its hash-chain length) and stb's per-row filter choice is a
// deterministic heuristic, so equal pixels give equal bytes on every run. Each file is
// written atomically (AtomicFile): it appears under its name only when complete.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "app/frames/frame_sink.hpp"

namespace ff {

// The PNG file of one top-down RGBA8 image (width_px * height_px * 4 bytes), in memory.
// width_px, height_px in 1..16384 (bounds the encoder's int arithmetic; larger than any frame
// the renderer makes). Throws std::invalid_argument for bad sizes or a null rgba,
// IoError if stb fails to allocate.
std::string encode_png(int width_px, int height_px, const std::uint8_t* rgba);

// A one-off PNG (a snapshot), written atomically. Throws as encode_png and IoError when the
// file cannot be written; a previous file of the same name then stays intact.
void write_png(const std::filesystem::path& path, int width_px, int height_px, const std::uint8_t* rgba);

// A numbered sequence of PNG frames in an existing folder. The name pattern holds exactly one
// decimal conversion %d, %Nd or %0Nd (N <= 20: the width of the printed index, zero- or
// space-padded as in printf), "%%" for a literal '%', and no '/': e.g. "frame_%06d.png".
// Frame k (0-based) is named with index first_index + k. Existing files of the same names are
// replaced. Each frame is complete once write() returns, so a writer destroyed early leaves the
// frames written so far, each a whole PNG, and nothing partial.
class PngSequenceWriter final : public FrameSink {
 public:
  // first_index >= 0. Throws std::invalid_argument for a bad pattern, size or index and
  // IoError if folder is not an existing directory.
  PngSequenceWriter(std::filesystem::path folder, int width_px, int height_px,
                    std::string_view name_pattern = "frame_%06d.png", long long first_index = 0);

  // Writes the next frame. Throws IoError if the file cannot be written (the previous file of
  // that name, if any, stays intact), std::logic_error after finish().
  void write(const std::uint8_t* rgba) override;
  // Marks the sequence complete (every frame is already on disk).
  void finish() override;
  long long frames_written() const override { return frames_; }
  int width_px() const override { return width_px_; }
  int height_px() const override { return height_px_; }

  // The path of the frame with the given index (not frame number: first_index is included).
  std::filesystem::path frame_path(long long index) const;

 private:
  std::filesystem::path folder_;
  int width_px_, height_px_;
  std::string prefix_, suffix_;  // the pattern around its conversion, "%%" already undone
  int index_width_ = 0;
  bool zero_pad_ = false;
  long long first_index_, frames_ = 0;
  bool finished_ = false;
};

}  // namespace ff

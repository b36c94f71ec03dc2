#pragma once
// Where rendered frames go: an MP4 video (VideoWriter), a numbered PNG sequence
// (PngSequenceWriter), or both (FrameSinks). Every sink takes top-down RGBA8 frames:
// row 0 is the top of the image, each pixel 4 bytes R, G, B, A, rows packed without padding,
// width_px * height_px * 4 bytes per frame.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/io/atomic_file.hpp"  // IoError

namespace ff {

class FrameSink {
 public:
  virtual ~FrameSink() = default;
  // Appends one frame of width_px() * height_px() * 4 bytes (see above).
  // Throws IoError (app/io/atomic_file.hpp) when the output cannot be written.
  virtual void write(const std::uint8_t* rgba) = 0;
  // Completes the output; after it no frame may be written. A sink destroyed without
  // finish() leaves no partial output file under a final name (see each sink).
  virtual void finish() = 0;
  virtual long long frames_written() const = 0;
  virtual int width_px() const = 0;
  virtual int height_px() const = 0;
};

// Several sinks fed with the same frames ("MP4 and PNG sequence"), in the order given.
// A write or finish that throws leaves the remaining sinks unfinished, so their destructors
// clean up as each documents.
class FrameSinks final : public FrameSink {
 public:
  // Throws std::invalid_argument if sinks is empty, holds a null pointer, or the sinks'
  // frame sizes differ.
  explicit FrameSinks(std::vector<std::unique_ptr<FrameSink>> sinks);
  void write(const std::uint8_t* rgba) override;
  void finish() override;
  long long frames_written() const override { return sinks_.front()->frames_written(); }
  int width_px() const override { return sinks_.front()->width_px(); }
  int height_px() const override { return sinks_.front()->height_px(); }

 private:
  std::vector<std::unique_ptr<FrameSink>> sinks_;
};

// Output paths of render and replay --out: a name ending in ".mp4" (any case) is an MP4 video,
// a name without an extension (or an existing folder) a PNG folder. Any other extension
// ("x.avi", "x.png") is refused: it would otherwise become a folder of PNG frames silently.
bool is_video_path(const std::filesystem::path& out);
// Throws std::invalid_argument naming `option` and the extension for any other extension.
void check_output_path(const std::filesystem::path& out, const std::string& option);

}  // namespace ff

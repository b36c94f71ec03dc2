#include "app/frames/png_sequence_writer.hpp"

#include <stdexcept>
#include <system_error>

#include "app/io/atomic_file.hpp"

// The one stb_image_write implementation of the project. STATIC keeps its functions and its
// configuration globals private to this file; NO_STDIO leaves out its own (unchecked) file
// writing, since files go through AtomicFile.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STBI_WRITE_NO_STDIO
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace ff {

namespace {

constexpr int kMaxSidePx = 16384;
constexpr int kDeflateLevel = 8;

void check_size(const char* who, int width_px, int height_px) {
  if (width_px < 1 || height_px < 1 || width_px > kMaxSidePx || height_px > kMaxSidePx) {
    throw std::invalid_argument(std::string(who) + ": frame size " + std::to_string(width_px) + "x" +
                                std::to_string(height_px) + " is outside 1..16384 pixels per side");
  }
}

// stb reads its settings from globals; setting them once, in a thread-safe static
// initialisation, keeps concurrent encoders free of data races.
void configure_stb_once() {
  static const bool configured = [] {
    stbi_write_png_compression_level = kDeflateLevel;
    stbi_write_force_png_filter = -1;  // choose the filter per row (deterministic heuristic)
    return true;
  }();
  (void)configured;
}

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

std::string encode_png(int width_px, int height_px, const std::uint8_t* rgba) {
  check_size("PNG", width_px, height_px);
  if (!rgba) throw std::invalid_argument("PNG: null pixel data");
  configure_stb_once();
  std::string png;
  if (!stbi_write_png_to_func(append_bytes, &png, width_px, height_px, 4, rgba, width_px * 4)) {
    throw IoError("PNG: stb_image_write could not allocate its buffers for " + std::to_string(width_px) + "x" +
                  std::to_string(height_px) + " pixels");
  }
  return png;
}

void write_png(const std::filesystem::path& path, int width_px, int height_px, const std::uint8_t* rgba) {
  write_file_atomically(path, encode_png(width_px, height_px, rgba));
}

PngSequenceWriter::PngSequenceWriter(std::filesystem::path folder, int width_px, int height_px,
                                     std::string_view name_pattern, long long first_index)
    : folder_(std::move(folder)), width_px_(width_px), height_px_(height_px), first_index_(first_index) {
  check_size("PNG sequence", width_px, height_px);
  if (first_index < 0) {
    throw std::invalid_argument("PNG sequence: first index " + std::to_string(first_index) + " is negative");
  }
  const std::string pattern(name_pattern);
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("PNG sequence: name pattern \"" + pattern + "\" " + why);
  };
  if (pattern.find('/') != std::string::npos) bad("must be a file name without '/'");
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    std::string& out = conversions == 0 ? prefix_ : suffix_;
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    const bool zero = j < pattern.size() && pattern[j] == '0';
    if (zero) ++j;
    int width = 0;
    while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9') {
      width = width * 10 + (pattern[j] - '0');
      if (width > 20) bad("has an index width above 20");
      ++j;
    }
    if (j >= pattern.size() || pattern[j] != 'd') bad("has a '%' that is not %d, %Nd, %0Nd or %%");
    if (++conversions > 1) bad("has more than one %d");
    zero_pad_ = zero;
    index_width_ = width;
    i = j;
  }
  if (conversions == 0) bad("has no %d for the frame index");
  std::error_code error;
  if (!std::filesystem::is_directory(folder_, error)) {
    throw IoError("PNG sequence: folder " + folder_.string() + " does not exist or is not a directory");
  }
}

std::filesystem::path PngSequenceWriter::frame_path(long long index) const {
  std::string digits = std::to_string(index);
  if (static_cast<int>(digits.size()) < index_width_) {
    digits.insert(0, static_cast<std::size_t>(index_width_) - digits.size(), zero_pad_ ? '0' : ' ');
  }
  return folder_ / (prefix_ + digits + suffix_);
}

void PngSequenceWriter::write(const std::uint8_t* rgba) {
  if (finished_) throw std::logic_error("PNG sequence: write() after finish()");
  write_png(frame_path(first_index_ + frames_), width_px_, height_px_, rgba);
  ++frames_;
}

void PngSequenceWriter::finish() { finished_ = true; }

}  // namespace ff

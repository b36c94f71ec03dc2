// PNG output (app/frames/png_sequence_writer.hpp): the bytes decode back (stb_image, independent of
// stb_image_write's encoder) to exactly the pixels written; equal pixels give equal bytes;
// sequence names; atomic files and argument checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/frames/png_sequence_writer.hpp"
#include "support/temp_files.hpp"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace ff {
namespace {

using test::read_text;
using test::TempDir;

struct Image {
  int width, height;
  std::vector<std::uint8_t> rgba;
};

// Pseudo-random RGBA (every channel, alpha included, takes all byte values), so filters and
// deflate get no easy runs; seed makes frames differ.
Image noise_image(int width, int height, std::uint32_t seed) {
  Image image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width * height * 4))};
  std::uint32_t state = seed * 2654435761u + 1u;
  for (auto& byte : image.rgba) {
    state = state * 1664525u + 1013904223u;  // Numerical Recipes' LCG
    byte = static_cast<std::uint8_t>(state >> 24);
  }
  return image;
}

// Like a rendered frame: black sky, a few opaque discs, one translucent band.
Image render_like_image(int width, int height) {
  Image image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width * height * 4), 0)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = &image.rgba[static_cast<std::size_t>((y * width + x) * 4)];
      p[3] = 255;
      const int dx = x - width / 3, dy = y - height / 2;
      if (dx * dx + dy * dy < (height / 4) * (height / 4)) {
        p[0] = 30;
        p[1] = static_cast<std::uint8_t>(90 + y % 100);
        p[2] = 200;
      }
      if (y > height - 20) {
        p[0] = 255;
        p[1] = 255;
        p[3] = 128;
      }
    }
  }
  return image;
}

// The check used by every pixel test: the PNG decodes to a 4-channel image of the given size
// with byte-for-byte the given pixels (PNG is lossless: no tolerance).
bool decodes_to(const std::string& png, const Image& image) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(png.data()), static_cast<int>(png.size()),
                                          &width, &height, &channels, 4);
  if (!pixels) return false;
  const bool same = width == image.width && height == image.height && channels == 4 &&
                    std::memcmp(pixels, image.rgba.data(), image.rgba.size()) == 0;
  stbi_image_free(pixels);
  return same;
}

TEST(PngWriter, BytesDecodeToTheExactPixels) {
  for (const Image& image : {noise_image(37, 23, 1), noise_image(1, 1, 2), render_like_image(320, 180)}) {
    const std::string png = encode_png(image.width, image.height, image.rgba.data());
    EXPECT_TRUE(decodes_to(png, image)) << image.width << "x" << image.height;
    // Signature, then IHDR with bit depth 8 and colour type 6 (RGBA).
    ASSERT_GT(png.size(), 33u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    EXPECT_EQ(png.substr(12, 4), "IHDR");
    EXPECT_EQ(png[24], 8);
    EXPECT_EQ(png[25], 6);
  }
}

// Designed to fail: the same check rejects one alpha byte off by one, swapped dimensions,
// and bytes that are not a PNG.
TEST(PngWriter, PixelCheckRejectsAnyDifference) {
  const Image image = noise_image(37, 23, 1);
  const std::string png = encode_png(image.width, image.height, image.rgba.data());
  Image changed = image;
  changed.rgba[4 * 100 + 3] ^= 1;
  EXPECT_FALSE(decodes_to(png, changed));
  EXPECT_FALSE(decodes_to(png, Image{23, 37, image.rgba}));
  EXPECT_FALSE(decodes_to(png.substr(0, png.size() / 2), image));
}

TEST(PngWriter, EqualPixelsGiveEqualBytes) {
  TempDir dir;
  const Image image = render_like_image(320, 180);
  const std::string first = encode_png(image.width, image.height, image.rgba.data());
  write_png(dir / "a.png", image.width, image.height, image.rgba.data());
  write_png(dir / "b.png", image.width, image.height, Image(image).rgba.data());
  EXPECT_EQ(read_text(dir / "a.png"), first);
  EXPECT_EQ(read_text(dir / "b.png"), first);
  const Image other = noise_image(320, 180, 3);
  EXPECT_NE(encode_png(other.width, other.height, other.rgba.data()), first);
  EXPECT_EQ(encode_png(image.width, image.height, image.rgba.data()), first);
  std::printf("320x180 rendered-like frame: %zu bytes\n", first.size());
}

std::vector<std::string> names_in(const std::filesystem::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(PngWriter, SnapshotIsAtomic) {
  TempDir dir;
  const Image image = noise_image(8, 6, 4);
  // The final name is taken by a folder: the rename fails, the folder stays, no temporary file.
  std::filesystem::create_directory(dir / "taken.png");
  write_png(dir / "taken.png" / "inside.png", image.width, image.height, image.rgba.data());
  EXPECT_THROW(write_png(dir / "taken.png", image.width, image.height, image.rgba.data()), IoError);
  EXPECT_EQ(names_in(dir.path()), std::vector<std::string>{"taken.png"});
  EXPECT_TRUE(decodes_to(read_text(dir / "taken.png" / "inside.png"), image));
  // A folder that does not exist.
  try {
    write_png(dir / "missing" / "a.png", image.width, image.height, image.rgba.data());
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing/a.png: No such file or directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(encode_png(0, 6, image.rgba.data()), std::invalid_argument);
  EXPECT_THROW(encode_png(8, 16385, image.rgba.data()), std::invalid_argument);
  EXPECT_THROW(encode_png(8, 6, nullptr), std::invalid_argument);
}

TEST(PngSequenceWriter, NamesFramesByPatternAndFirstIndex) {
  TempDir dir;
  std::vector<Image> frames;
  for (std::uint32_t k = 0; k < 3; ++k) frames.push_back(noise_image(16, 10, 10 + k));
  PngSequenceWriter writer(dir.path(), 16, 10, "frame_%06d.png", 7);
  for (const Image& frame : frames) writer.write(frame.rgba.data());
  writer.finish();
  EXPECT_EQ(writer.frames_written(), 3);
  EXPECT_EQ(names_in(dir.path()),
            (std::vector<std::string>{"frame_000007.png", "frame_000008.png", "frame_000009.png"}));
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(decodes_to(read_text(writer.frame_path(7 + k)), frames[k])) << k;
  EXPECT_THROW(writer.write(frames[0].rgba.data()), std::logic_error);

  const PngSequenceWriter plain(dir.path(), 16, 10, "img%d.png", 9);
  EXPECT_EQ(plain.frame_path(9).filename(), "img9.png");
  EXPECT_EQ(plain.frame_path(10).filename(), "img10.png");
  const PngSequenceWriter spaced(dir.path(), 16, 10, "%4d.png");
  EXPECT_EQ(spaced.frame_path(12).filename(), "  12.png");
  const PngSequenceWriter percent(dir.path(), 16, 10, "100%%_%03d.png");
  EXPECT_EQ(percent.frame_path(1).filename(), "100%_001.png");
  EXPECT_EQ(percent.frame_path(12345).filename(), "100%_12345.png");  // wider than the width: not cut
}

// The message of the std::invalid_argument thrown by constructing a sequence writer.
std::string rejection(const char* pattern, long long first_index = 0, int width = 16, int height = 10) {
  TempDir dir;
  try {
    const PngSequenceWriter writer(dir.path(), width, height, pattern, first_index);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PngSequenceWriter, RejectsBadPatternsIndicesAndSizes) {
  EXPECT_EQ(rejection("frame.png"), "PNG sequence: name pattern \"frame.png\" has no %d for the frame index");
  EXPECT_EQ(rejection("%d_%d.png"), "PNG sequence: name pattern \"%d_%d.png\" has more than one %d");
  const std::string not_d = "has a '%' that is not %d, %Nd, %0Nd or %%";
  EXPECT_EQ(rejection("%s.png"), "PNG sequence: name pattern \"%s.png\" " + not_d);
  EXPECT_EQ(rejection("%06x.png"), "PNG sequence: name pattern \"%06x.png\" " + not_d);
  EXPECT_EQ(rejection("%-6d.png"), "PNG sequence: name pattern \"%-6d.png\" " + not_d);
  EXPECT_EQ(rejection("frame%"), "PNG sequence: name pattern \"frame%\" " + not_d);
  EXPECT_EQ(rejection("%021d.png"), "PNG sequence: name pattern \"%021d.png\" has an index width above 20");
  EXPECT_EQ(rejection("a/%d.png"), "PNG sequence: name pattern \"a/%d.png\" must be a file name without '/'");
  EXPECT_EQ(rejection("%d.png", -1), "PNG sequence: first index -1 is negative");
  EXPECT_EQ(rejection("%d.png", 0, 0, 10), "PNG sequence: frame size 0x10 is outside 1..16384 pixels per side");
  EXPECT_EQ(rejection("%020d.png"), "accepted");
  TempDir dir;
  try {
    const PngSequenceWriter writer(dir / "missing", 16, 10);
    FAIL() << "no IoError";
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "PNG sequence: folder " + (dir / "missing").string() + " does not exist or is not a directory");
  }
}

TEST(PngSequenceWriter, AFailedFrameLeavesEarlierFramesAndTheTakenNameIntact) {
  TempDir dir;
  const Image first = noise_image(16, 10, 20), second = noise_image(16, 10, 21);
  std::filesystem::create_directory(dir / "f1.png");  // the second frame's name is taken by a folder
  write_file_atomically(dir / "f1.png" / "keep.txt", "kept");
  PngSequenceWriter writer(dir.path(), 16, 10, "f%d.png");
  writer.write(first.rgba.data());
  EXPECT_THROW(writer.write(second.rgba.data()), IoError);
  EXPECT_EQ(writer.frames_written(), 1);
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"f0.png", "f1.png"}));
  EXPECT_TRUE(decodes_to(read_text(dir / "f0.png"), first));
  EXPECT_EQ(read_text(dir / "f1.png" / "keep.txt"), "kept");
}

}  // namespace
}  // namespace ff

#pragma once
// Labels from a TrueType font: stb_truetype rasterises the glyphs once into an atlas texture
// (2x horizontal oversampling for sub-pixel positions), and text becomes textured quads in a
// LabelBatch. Covers printable ASCII and a few symbols (° ± × − → ↑ Δ θ). A missing or
// unreadable font leaves available() false, warning() saying why, and add_text() drawing
// nothing: the frame is still rendered, without labels.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "render/label_batch.hpp"

namespace ff::render {

enum class HAlign { left, centre, right };

class TextRenderer {
 public:
  // pixel_height: the font's ascent-to-descent height in pixels, > 0.
  TextRenderer(const GlApi& gl, const std::filesystem::path& font, float pixel_height);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  bool available() const { return !glyphs_.empty(); }
  const std::string& warning() const { return warning_; }
  GLuint atlas() const { return texture_; }
  glm::vec2 white_uv() const { return white_uv_; }
  float line_height_px() const { return line_height_px_; }

  // Advance width of a UTF-8 string in pixels (0 without a font); unknown characters count as '?'.
  float width_px(std::string_view utf8) const;
  // Adds the string with the top of its line box at y_top and x aligned as asked.
  void add_text(LabelBatch& batch, float x, float y_top, std::string_view utf8, const Colour& colour,
                HAlign align = HAlign::left) const;

 private:
  struct Glyph {
    char32_t code;
    float x0, y0, x1, y1;  // quad relative to the pen on the baseline (pixels, y down)
    float u0, v0, u1, v1;
    float advance;
  };
  const Glyph* find(char32_t code) const;

  const GlApi& gl_;
  GLuint texture_ = 0;
  glm::vec2 white_uv_{0.5f, 0.5f};
  float ascent_px_ = 0.0f, line_height_px_ = 0.0f;
  std::vector<Glyph> glyphs_;  // sorted by code
  std::string warning_;
};

// Decodes UTF-8 into code points; malformed bytes become U+FFFD.
std::u32string decode_utf8(std::string_view utf8);

}  // namespace ff::render

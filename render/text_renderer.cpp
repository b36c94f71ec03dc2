#include "render/text_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#define STB_RECT_PACK_IMPLEMENTATION
#define STBRP_STATIC
#include <stb/stb_rect_pack.h>
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb/stb_truetype.h>

namespace ff::render {
namespace {

// The symbols beyond printable ASCII that labels use: ° ± × Δ θ − → ↑.
constexpr int extra_codes[] = {0x00B0, 0x00B1, 0x00D7, 0x0394, 0x03B8, 0x2212, 0x2192, 0x2191};
constexpr int first_ascii = 32, ascii_count = 95;
// Rows of white texels below the packed glyphs, for solid rectangles.
constexpr int white_rows = 4;

std::vector<unsigned char> read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

GLuint make_texture(const GlApi& gl, int width, int height, const unsigned char* pixels) {
  GLuint texture = 0;
  gl.GenTextures(1, &texture);
  gl.BindTexture(GL_TEXTURE_2D, texture);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, pixels);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return texture;
}

}  // namespace

std::u32string decode_utf8(std::string_view s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char lead = byte(i);
    const int length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xE ? 3 : (lead >> 3) == 0x1E ? 4 : 0;
    bool ok = length > 0 && i + static_cast<std::size_t>(length) <= s.size();
    char32_t code = length == 1 ? lead : length == 2 ? lead & 0x1F : length == 3 ? lead & 0x0F : lead & 0x07;
    for (int k = 1; ok && k < length; ++k) {
      ok = (byte(i + k) & 0xC0) == 0x80;
      code = (code << 6) | (byte(i + k) & 0x3F);
    }
    out.push_back(ok ? code : U'\uFFFD');
    i += ok ? static_cast<std::size_t>(length) : 1;
  }
  return out;
}

TextRenderer::TextRenderer(const GlApi& gl, const std::filesystem::path& font, float pixel_height) : gl_(gl) {
  const std::vector<unsigned char> data = read_file(font);
  stbtt_fontinfo info;
  if (data.empty() || !stbtt_InitFont(&info, data.data(), stbtt_GetFontOffsetForIndex(data.data(), 0))) {
    warning_ = "font " + font.string() + (data.empty() ? " cannot be read" : " is not a TrueType font") +
               "; frames are drawn without labels";
    const unsigned char white = 255;
    texture_ = make_texture(gl, 1, 1, &white);
    return;
  }
  const float scale = stbtt_ScaleForPixelHeight(&info, pixel_height);
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  ascent_px_ = std::ceil(static_cast<float>(ascent) * scale);
  line_height_px_ = std::ceil(static_cast<float>(ascent - descent + gap) * scale);

  std::vector<int> extra(std::begin(extra_codes), std::end(extra_codes));
  std::vector<stbtt_packedchar> ascii(ascii_count), symbols(extra.size());
  stbtt_pack_range ranges[2] = {};
  ranges[0].font_size = pixel_height;
  ranges[0].first_unicode_codepoint_in_range = first_ascii;
  ranges[0].num_chars = ascii_count;
  ranges[0].chardata_for_range = ascii.data();
  ranges[1].font_size = pixel_height;
  ranges[1].array_of_unicode_codepoints = extra.data();
  ranges[1].num_chars = static_cast<int>(extra.size());
  ranges[1].chardata_for_range = symbols.data();

  // Grow the atlas until every glyph fits.
  const int width = 512;
  for (int pack_height = 128;; pack_height *= 2) {
    std::vector<unsigned char> pixels(static_cast<std::size_t>(width) * (pack_height + white_rows), 0);
    stbtt_pack_context pack;
    stbtt_PackBegin(&pack, pixels.data(), width, pack_height, width, 1, nullptr);
    stbtt_PackSetOversampling(&pack, 2, 1);
    const bool packed = stbtt_PackFontRanges(&pack, data.data(), 0, ranges, 2) != 0;
    stbtt_PackEnd(&pack);
    if (!packed && pack_height < 4096) continue;
    std::fill(pixels.begin() + static_cast<std::ptrdiff_t>(width) * pack_height, pixels.end(), 255);
    const int atlas_height = pack_height + white_rows;
    texture_ = make_texture(gl, width, atlas_height, pixels.data());
    white_uv_ = {0.5f, (static_cast<float>(pack_height) + 0.5f * white_rows) / static_cast<float>(atlas_height)};
    const auto add = [&](const stbtt_packedchar* chars, int index, char32_t code) {
      stbtt_aligned_quad q;
      float pen_x = 0.0f, pen_y = 0.0f;
      stbtt_GetPackedQuad(chars, width, atlas_height, index, &pen_x, &pen_y, &q, 0);
      glyphs_.push_back({code, q.x0, q.y0, q.x1, q.y1, q.s0, q.t0, q.s1, q.t1, pen_x});
    };
    for (int i = 0; i < ascii_count; ++i) add(ascii.data(), i, static_cast<char32_t>(first_ascii + i));
    for (std::size_t i = 0; i < extra.size(); ++i)
      add(symbols.data(), static_cast<int>(i), static_cast<char32_t>(extra[i]));
    std::sort(glyphs_.begin(), glyphs_.end(), [](const Glyph& a, const Glyph& b) { return a.code < b.code; });
    if (!packed) warning_ = "font " + font.string() + ": some symbols did not fit the glyph atlas";
    return;
  }
}

TextRenderer::~TextRenderer() { gl_.DeleteTextures(1, &texture_); }

const TextRenderer::Glyph* TextRenderer::find(char32_t code) const {
  const auto it =
      std::lower_bound(glyphs_.begin(), glyphs_.end(), code, [](const Glyph& g, char32_t c) { return g.code < c; });
  if (it != glyphs_.end() && it->code == code) return &*it;
  return code == U'?' ? nullptr : find(U'?');
}

float TextRenderer::width_px(std::string_view utf8) const {
  float width = 0.0f;
  for (char32_t c : decode_utf8(utf8))
    if (const Glyph* g = find(c)) width += g->advance;
  return width;
}

void TextRenderer::add_text(LabelBatch& batch, float x, float y_top, std::string_view utf8, const Colour& colour,
                            HAlign align) const {
  if (!available()) return;
  const float width = width_px(utf8);
  float pen = align == HAlign::left ? x : align == HAlign::centre ? x - 0.5f * width : x - width;
  pen = std::round(pen);
  const float baseline = std::round(y_top + ascent_px_);
  for (char32_t c : decode_utf8(utf8)) {
    const Glyph* g = find(c);
    if (g == nullptr) continue;
    if (g->x1 > g->x0)
      batch.add_quad({pen + g->x0, baseline + g->y0}, {pen + g->x1, baseline + g->y1}, {g->u0, g->v0}, {g->u1, g->v1},
                     colour);
    pen += g->advance;
  }
}

}  // namespace ff::render

#include "render/earth_texture.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ff::render {
namespace {

// Graticule spacing and line half-width (degrees).
constexpr double grid_deg = 30.0;
constexpr double line_half_width_deg = 0.35;

// 1 on a graticule line, fading to 0 over one line half-width beside it.
double line_weight(double angle_deg, double spacing_deg) {
  const double offset = std::abs(angle_deg - spacing_deg * std::round(angle_deg / spacing_deg));
  return std::clamp(1.0 - (offset - line_half_width_deg) / line_half_width_deg, 0.0, 1.0);
}

}  // namespace

RgbaImage procedural_earth_image(int width, int height) {
  RgbaImage image{width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4)};
  for (int row = 0; row < height; ++row) {
    const double lat = 90.0 - 180.0 * (row + 0.5) / height;
    for (int col = 0; col < width; ++col) {
      const double lon = -180.0 + 360.0 * (col + 0.5) / width;
      double grid = std::max(line_weight(lat, grid_deg), line_weight(lon, grid_deg));
      const double main = std::max(line_weight(lat, 180.0), line_weight(lon, 360.0));  // equator, prime meridian
      grid = std::max(0.55 * grid, main);
      // Ocean blue (deeper towards the poles) blended towards a pale blue on the lines.
      const double depth = 0.85 + 0.15 * std::cos(lat * 3.14159265358979 / 180.0);
      const double ocean[3] = {28.0 * depth, 82.0 * depth, 140.0 * depth};
      const double line[3] = {170.0, 205.0, 235.0};
      std::uint8_t* px = image.rgba.data() + (static_cast<std::size_t>(row) * width + col) * 4;
      for (int c = 0; c < 3; ++c)
        px[c] = static_cast<std::uint8_t>(std::lround(ocean[c] + grid * (line[c] - ocean[c])));
      px[3] = 255;
    }
  }
  return image;
}

EarthTexture::EarthTexture(const GlApi& gl, const std::filesystem::path& path, EarthMap map) : gl_(gl) {
  RgbaImage image;
  if (map == EarthMap::night && path.empty()) {
    procedural_ = true;
    image = RgbaImage{1, 1, {0, 0, 0, 255}};
  } else {
    try {
      image = read_image(path);
    } catch (const std::runtime_error& e) {
      procedural_ = true;
      if (map == EarthMap::day) {
        warning_ = std::string(e.what()) + "; using the procedural globe";
        image = procedural_earth_image(1024, 512);
      } else {
        warning_ = std::string(e.what()) + "; no night lights";
        image = RgbaImage{1, 1, {0, 0, 0, 255}};
      }
    }
  }
  gl.GenTextures(1, &texture_);
  gl.BindTexture(GL_TEXTURE_2D, texture_);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Row 0 (the north edge) goes to texture coordinate t = 0; the sphere's coordinates match.
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  gl.GenerateMipmap(GL_TEXTURE_2D);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  check_gl_error(gl, "uploading the Earth texture");
}

EarthTexture::~EarthTexture() { gl_.DeleteTextures(1, &texture_); }

}  // namespace ff::render

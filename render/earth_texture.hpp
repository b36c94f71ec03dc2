#pragma once
// The Earth's day map as a mipmapped GL texture: an equirectangular image, longitude -180 deg at
// the left edge to +180 deg at the right, latitude +90 deg at the top. When the file is missing
// or unreadable, a procedural globe is used instead: ocean blue with a graticule every 30 deg
// (equator and prime meridian brighter), so orientation and the day/night terminator still read.
#include <filesystem>
#include <string>

#include "render/gl_api.hpp"
#include "render/image_file.hpp"

namespace ff::render {

// The procedural globe, width x height (width = 2 height is equirectangular).
RgbaImage procedural_earth_image(int width, int height);

// What a map is for, and so what stands in for a missing file: the procedural globe for the day
// map, darkness (a black texel) for the night lights.
enum class EarthMap { day, night };

class EarthTexture {
 public:
  // A night map with an empty path is darkness without a warning.
  EarthTexture(const GlApi& gl, const std::filesystem::path& path, EarthMap map = EarthMap::day);
  ~EarthTexture();
  EarthTexture(const EarthTexture&) = delete;
  EarthTexture& operator=(const EarthTexture&) = delete;

  GLuint id() const { return texture_; }
  bool procedural() const { return procedural_; }          // a fallback is in use (procedural globe or darkness)
  const std::string& warning() const { return warning_; }  // why the fallback is used

 private:
  const GlApi& gl_;
  GLuint texture_ = 0;
  bool procedural_ = false;
  std::string warning_;
};

}  // namespace ff::render

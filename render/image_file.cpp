#include "render/image_file.hpp"

#include <cstring>
#include <stdexcept>

// The one stb_image implementation of the project; static, so that another library may have its own.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>

namespace ff::render {

RgbaImage read_image(const std::filesystem::path& path) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (pixels == nullptr) throw std::runtime_error("cannot read image " + path.string() + ": " + stbi_failure_reason());
  RgbaImage image{width, height, {}};
  image.rgba.assign(pixels, pixels + static_cast<std::size_t>(width) * height * 4);
  stbi_image_free(pixels);
  return image;
}

}  // namespace ff::render

#pragma once
// The sky behind the 3D view: the stars of the Yale Bright Star Catalogue (5th revised edition,
// as Debian's xplanet package ships it in stars/BSC: declination in degrees, right ascension in
// hours and visual magnitude, J2000), drawn at their directions in the simulation's inertial
// (GCRF-aligned, J2000 equatorial) axes, the Sun's and the Earth's, at infinity: the camera's
// position does not move them, only its direction. Each star is a soft disc whose size and
// brightness grow with its flux (10^(-0.4 m)), drawn before the Earth so it is behind everything.
#include <filesystem>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <vector>

#include "render/gpu_mesh.hpp"
#include "render/shader_program.hpp"
#include "sim/vec3.hpp"

namespace ff::render {

struct Star {
  Vec3 direction;  // unit, inertial
  double magnitude = 0.0;
};

// Reads the catalogue: '#' lines and blank lines are skipped; every other line starts with
// declination (-90..90 deg), right ascension (0..24 h) and magnitude. Throws std::runtime_error
// "FILE:LINE:COL: what is wrong" for an unreadable file or a malformed line.
std::vector<Star> read_star_catalogue(const std::filesystem::path& path);

// The disc of a star of magnitude m at a frame scale of 1 (720 lines): radius in pixels and peak
// brightness (0..1). Sirius (-1.46) is the largest and brightest; magnitude 6.5 is barely there.
struct StarLook {
  float radius_px;
  float brightness;
};
StarLook star_look(double magnitude);

// The faintest stars drawn: the 2887 of magnitude 5.5 or brighter. The fainter half of the
// catalogue would be dots of 12 % brightness that cost a llvmpipe frame about 2 ms more.
inline constexpr double kLimitingMagnitude = 5.5;

class StarField {
 public:
  // Keeps the stars up to kLimitingMagnitude.
  StarField(const GlApi& gl, const std::vector<Star>& stars);
  bool empty() const { return count_ == 0; }
  // scale: the frame's size relative to 720 lines (discs and brightness keep their look).
  void draw(const ShaderProgram& program, const glm::mat4& view_projection, glm::vec2 viewport_px, float scale) const;

 private:
  GpuMesh mesh_;
  int count_ = 0;
};

}  // namespace ff::render

#pragma once
// The unit sphere in Earth-fixed coordinates as a latitude/longitude grid: each vertex carries
// its position (which is also its normal) and its day-map texture coordinate, with the seam at
// longitude +-180 deg duplicated so the coordinate does not wrap inside a triangle.
//
// 256 x 128 quads: from 700 km altitude the horizon is ~2900 km away, where the largest gap
// between the chord of a cell and the sphere (0.5 km) is 0.2 px at 720 lines and a 40 deg view.
#include <cstdint>
#include <vector>

#include "render/gpu_mesh.hpp"

namespace ff::render {

struct SphereGrid {
  std::vector<float> vertices;         // x, y, z, u, v per vertex
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
};

// longitudes >= 3, latitudes >= 2 cells.
SphereGrid make_sphere_grid(int longitudes, int latitudes);

class EarthMesh {
 public:
  explicit EarthMesh(const GlApi& gl, int longitudes = 256, int latitudes = 128);
  void draw() const { mesh_.draw_indexed(GL_TRIANGLES); }

 private:
  GpuMesh mesh_;
};

}  // namespace ff::render

#include "render/earth_mesh.hpp"

#include <cmath>
#include <numbers>

namespace ff::render {

SphereGrid make_sphere_grid(int longitudes, int latitudes) {
  SphereGrid grid;
  const double pi = std::numbers::pi;
  for (int j = 0; j <= latitudes; ++j) {
    const double v = static_cast<double>(j) / latitudes;  // 0 at the north pole
    const double lat = pi * (0.5 - v);
    for (int i = 0; i <= longitudes; ++i) {
      const double u = static_cast<double>(i) / longitudes;  // 0 at longitude -180 deg
      const double lon = 2.0 * pi * (u - 0.5);
      grid.vertices.insert(
          grid.vertices.end(),
          {static_cast<float>(std::cos(lat) * std::cos(lon)), static_cast<float>(std::cos(lat) * std::sin(lon)),
           static_cast<float>(std::sin(lat)), static_cast<float>(u), static_cast<float>(v)});
    }
  }
  const auto index = [&](int i, int j) { return static_cast<std::uint32_t>(j * (longitudes + 1) + i); };
  for (int j = 0; j < latitudes; ++j)
    for (int i = 0; i < longitudes; ++i) {
      // (i, j) north-west, going east is +i, going south is +j; outward-facing order.
      const auto nw = index(i, j), ne = index(i + 1, j), sw = index(i, j + 1), se = index(i + 1, j + 1);
      grid.indices.insert(grid.indices.end(), {nw, sw, se, nw, se, ne});
    }
  return grid;
}

EarthMesh::EarthMesh(const GlApi& gl, int longitudes, int latitudes) : mesh_(gl, {3, 2}) {
  const SphereGrid grid = make_sphere_grid(longitudes, latitudes);
  mesh_.upload(grid.vertices, GL_STATIC_DRAW);
  mesh_.upload_indices(grid.indices);
}

}  // namespace ff::render

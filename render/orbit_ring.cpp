#include "render/orbit_ring.hpp"

#include <algorithm>
#include <cmath>

namespace ff::render {

std::vector<Vec3> osculating_ring(const Vec3& r, const Vec3& v) {
  const Vec3 h = r.cross(v);
  const double rn = r.norm();
  if (!(h.norm() > 0.0) || !(rn > 0.0)) return {};
  const Vec3 e_vec = v.cross(h) - r / rn;  // mu = 1
  const double e = e_vec.norm();
  const double inverse_a = 2.0 / rn - v.squaredNorm();
  if (!(e < 1.0) || !(inverse_a > 0.0)) return {};
  const double a = 1.0 / inverse_a;
  const int points = static_cast<int>(std::clamp(std::ceil(190.0 * std::sqrt((1.0 + e) / (1.0 - e))), 190.0, 4096.0));
  // Perifocal axes: p towards perigee (any direction in the plane for a circle), q 90 degrees on.
  const Vec3 w = h.normalized();
  const Vec3 p = e > 1e-12 ? Vec3(e_vec / e) : Vec3(r / rn);
  const Vec3 q = w.cross(p);
  const double b = a * std::sqrt(1.0 - e * e);
  // The satellite's eccentric anomaly, from its perifocal coordinates.
  const double x = r.dot(p), y = r.dot(q);
  const double E0 = std::atan2(y / b, x / a + e);
  std::vector<Vec3> ring;
  ring.reserve(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    const double E = E0 + 2.0 * 3.14159265358979323846 * i / points;
    ring.push_back(a * (std::cos(E) - e) * p + b * std::sin(E) * q);
  }
  return ring;
}

float ring_opacity(double f, float base, float peak, double tail) {
  const double into_tail = std::clamp((f - (1.0 - tail)) / tail, 0.0, 1.0);
  return base + (peak - base) * static_cast<float>(into_tail * into_tail);
}

}  // namespace ff::render

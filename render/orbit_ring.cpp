#include "render/orbit_ring.hpp"

#include <algorithm>
#include <cmath>

#include "sim/units.hpp"

namespace ff::render {

std::optional<OsculatingEllipse> osculating_ellipse(const Vec3& r, const Vec3& v) {
  const Vec3 h = r.cross(v);
  const double rn = r.norm();
  if (!(h.norm() > 0.0) || !(rn > 0.0)) return std::nullopt;
  const Vec3 e_vec = v.cross(h) - r / rn;  // mu = 1
  const double e = e_vec.norm();
  const double inverse_a = 2.0 / rn - v.squaredNorm();
  if (!(e < 1.0) || !(inverse_a > 0.0)) return std::nullopt;
  OsculatingEllipse el;
  el.a = 1.0 / inverse_a;
  el.e = e;
  el.b = el.a * std::sqrt(1.0 - e * e);
  // Perifocal axes: p towards perigee (any direction in the plane for a circle), q 90 degrees on.
  const Vec3 w = h.normalized();
  el.p = e > 1e-12 ? Vec3(e_vec / e) : Vec3(r / rn);
  el.q = w.cross(el.p);
  el.start_rad = std::atan2(r.dot(el.q) / el.b, r.dot(el.p) / el.a + e);
  el.points = static_cast<int>(std::clamp(std::ceil(190.0 * std::sqrt((1.0 + e) / (1.0 - e))), 190.0, 4096.0));
  return el;
}

Vec3 OsculatingEllipse::at(double E) const { return a * (std::cos(E) - e) * p + b * std::sin(E) * q; }

std::vector<Vec3> osculating_ring(const Vec3& r, const Vec3& v) {
  const std::optional<OsculatingEllipse> el = osculating_ellipse(r, v);
  if (!el) return {};
  std::vector<Vec3> ring;
  ring.reserve(static_cast<std::size_t>(el->points));
  for (int i = 0; i < el->points; ++i) ring.push_back(el->at(el->start_rad + 2.0 * units::pi * i / el->points));
  return ring;
}

float ring_opacity(double f, float base, float peak, double tail) {
  const double into_tail = std::clamp((f - (1.0 - tail)) / tail, 0.0, 1.0);
  return base + (peak - base) * static_cast<float>(into_tail * into_tail);
}

}  // namespace ff::render

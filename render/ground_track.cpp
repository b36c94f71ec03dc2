#include "render/ground_track.hpp"

#include <cmath>

namespace ff::render {

Vec3 ground_track_point(const Vec3& r, double earth_angle_then_rad, double earth_angle_now_rad, double radius) {
  const double turn = earth_angle_now_rad - earth_angle_then_rad;
  const double c = std::cos(turn), s = std::sin(turn);
  const Vec3 u = r.normalized();
  return radius * Vec3(c * u.x() - s * u.y(), s * u.x() + c * u.y(), u.z());
}

}  // namespace ff::render

#include "sim/gravity/j2_gravity.hpp"

#include <cmath>

namespace ff {

double J2Gravity::potential(const Vec3& r) const {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  return mu_ / rn * (j2_ * radius_ * radius_ / (2.0 * r2)) * (1.0 - 3.0 * r.z() * r.z() / r2);
}

void J2Gravity::add_acceleration(double /*t_tu*/, std::span<const Vec3> r, std::span<Vec3> a_tu2) const {
  // grad R = k / r^5 * [ (5 z^2 / r^2 - 1) (x, y, z) - 2 z (0, 0, z) ] with k = 3/2 mu J2 R^2.
  const double k = 1.5 * mu_ * j2_ * radius_ * radius_;
  for (std::size_t s = 0; s < r.size(); ++s) {
    const Vec3& p = r[s];
    const double r2 = p.squaredNorm();
    const double inv_r2 = 1.0 / r2;
    const double inv_r5 = inv_r2 * inv_r2 / std::sqrt(r2);
    const double z2_over_r2 = p.z() * p.z() * inv_r2;
    const double common = k * inv_r5 * (5.0 * z2_over_r2 - 1.0);
    a_tu2[s].x() += common * p.x();
    a_tu2[s].y() += common * p.y();
    a_tu2[s].z() += common * p.z() - 2.0 * k * inv_r5 * p.z();
  }
}

}  // namespace ff

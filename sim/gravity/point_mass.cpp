#include "sim/gravity/point_mass.hpp"

#include <cmath>

namespace ff {

void PointMass::add_acceleration(double /*t_tu*/, std::span<const Vec3> r, std::span<Vec3> a_tu2) const {
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double r2 = r[k].squaredNorm();
    const double inv_r3 = 1.0 / (r2 * std::sqrt(r2));
    a_tu2[k] -= (mu_ * inv_r3) * r[k];
  }
}

}  // namespace ff

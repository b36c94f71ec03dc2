#pragma once
#include "sim/force_model.hpp"
#include "sim/units.hpp"

namespace ff {

// The paper's J2-only perturbation: the gradient of
//   R = (mu / r) (J2 R_E^2 / (2 r^2)) (1 - 3 z^2 / r^2),
// closed form, exact to rounding. Axially symmetric, so Earth rotation does not enter.
// Does not include the central term (add PointMass for that).
class J2Gravity final : public ForceModel {
 public:
  explicit J2Gravity(double j2 = units::j2_paper, double mu = 1.0, double radius = 1.0)
      : j2_(j2), mu_(mu), radius_(radius) {}
  std::string_view name() const override { return "j2"; }
  std::string description() const override { return "zonal J2 perturbation, closed form (exact)"; }
  void add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const override;
  // The perturbing potential R itself (for energy checks).
  double potential(const Vec3& r) const;

 private:
  double j2_, mu_, radius_;
};

}  // namespace ff

#pragma once
#include "sim/force_model.hpp"

namespace ff {

// The central term -mu r / r^3 of the Earth (mu = GM_E = 1 in paper units): exact.
class PointMass final : public ForceModel {
 public:
  explicit PointMass(double mu = 1.0) : mu_(mu) {}
  std::string_view name() const override { return "point_mass"; }
  std::string description() const override { return "Earth point mass -mu r/|r|^3 (exact)"; }
  void add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const override;

 private:
  double mu_;
};

}  // namespace ff

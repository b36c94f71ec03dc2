#pragma once
// One force model: an acceleration that depends on time and on the positions of all
// satellites (never on velocities: every model of formflight is a function of r and t,
// which is what second-order integrators for r'' = f(t, r) require).
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/vec3.hpp"

namespace ff {

class ForceModel {
 public:
  virtual ~ForceModel() = default;
  // Short identifier and a one-line statement of what the model computes and how accurate it is.
  virtual std::string_view name() const = 0;
  virtual std::string description() const = 0;
  // Adds to a_tu2[k] the acceleration of satellite k at time t_tu since the epoch.
  // r.size() == a_tu2.size(); positions inertial, R_E; accelerations GM_E / R_E^2.
  // Must not allocate on the heap.
  virtual void add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const = 0;
  // The shortest time (tu) over which this model's acceleration may change by its own size, for
  // the states (r, v): a hint that lets fixed-step integrators notice what they cannot resolve
  // (thrusters whose direction turns as two satellites pass close). Fields that vary on the
  // orbital time scale return infinity.
  virtual double variation_time_tu(double /*t_tu*/, std::span<const Vec3> /*r*/, std::span<const Vec3> /*v*/) const {
    return std::numeric_limits<double>::infinity();
  }
  // The largest acceleration (GM_E / R_E^2) that one satellite's position causes on another at
  // the positions r (thrusters); 0 for fields, which act on each satellite alone.
  virtual double coupling_acceleration(std::span<const Vec3> /*r*/) const { return 0.0; }
};

// The sum of several models, evaluated in order (the order is fixed, so sums are bitwise reproducible).
class ForceSum final : public ForceModel {
 public:
  void add(std::unique_ptr<ForceModel> model) { models_.push_back(std::move(model)); }
  std::span<const std::unique_ptr<ForceModel>> models() const { return models_; }
  std::string_view name() const override { return "sum"; }
  std::string description() const override;
  void add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const override;
  double variation_time_tu(double t_tu, std::span<const Vec3> r, std::span<const Vec3> v) const override;
  double coupling_acceleration(std::span<const Vec3> r) const override;

 private:
  std::vector<std::unique_ptr<ForceModel>> models_;
};

// Coupling against gravity: model.coupling_acceleration(r) over the central attraction 1 / |r_k|^2
// of the satellite farthest out (where gravity is weakest). The paper's thrust of 1e-6 g gives
// about 1.2e-6 at a = 7000 km.
double coupling_ratio(const ForceModel& model, std::span<const Vec3> r);

}  // namespace ff

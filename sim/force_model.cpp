#include "sim/force_model.hpp"

#include <algorithm>

namespace ff {

std::string ForceSum::description() const {
  std::string text;
  for (const auto& model : models_) {
    if (!text.empty()) text += " + ";
    text += model->name();
  }
  return text.empty() ? "no forces" : text;
}

void ForceSum::add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const {
  for (const auto& model : models_) model->add_acceleration(t_tu, r, a_tu2);
}

double ForceSum::variation_time_tu(double t_tu, std::span<const Vec3> r, std::span<const Vec3> v) const {
  double shortest = std::numeric_limits<double>::infinity();
  for (const auto& model : models_) shortest = std::min(shortest, model->variation_time_tu(t_tu, r, v));
  return shortest;
}

double ForceSum::coupling_acceleration(std::span<const Vec3> r) const {
  double largest = 0.0;
  for (const auto& model : models_) largest = std::max(largest, model->coupling_acceleration(r));
  return largest;
}

double coupling_ratio(const ForceModel& model, std::span<const Vec3> r) {
  double farthest_squared = 0.0;
  for (const Vec3& p : r) farthest_squared = std::max(farthest_squared, p.squaredNorm());
  return model.coupling_acceleration(r) * farthest_squared;
}

}  // namespace ff

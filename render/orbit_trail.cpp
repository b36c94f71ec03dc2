#include "render/orbit_trail.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ff::render {

double arc_between_rad(const Vec3& a, const Vec3& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

OrbitTrail::OrbitTrail(double length_tu, double max_arc_rad, std::size_t max_vertices)
    : length_tu_(length_tu), max_arc_rad_(max_arc_rad), max_vertices_(std::max<std::size_t>(max_vertices, 2)) {
  if (!(length_tu >= 0.0) || !std::isfinite(length_tu)) throw std::invalid_argument("trail length must be >= 0 tu");
  if (!(max_arc_rad > 0.0)) throw std::invalid_argument("trail arc between vertices must be > 0");
}

void OrbitTrail::push(double t_tu, const Vec3& r, const Vec3& v, double earth_angle_rad) {
  if (!vertices_.empty() && t_tu < vertices_.back().t_tu) vertices_.clear();
  // The newest vertex moves with the satellite while it stays within the bound of the one before
  // it; once the new state would not, the newest stays where it was and the state is a new vertex.
  if (vertices_.size() >= 2 && arc_between_rad(vertices_[vertices_.size() - 2].r, r) <= max_arc_rad_)
    vertices_.back() = {t_tu, r, v, earth_angle_rad};
  else vertices_.push_back({t_tu, r, v, earth_angle_rad});
  while (vertices_.size() > 1 && (t_tu - vertices_.front().t_tu > length_tu_ || vertices_.size() > max_vertices_))
    vertices_.pop_front();
}

double OrbitTrail::freshness(double t_tu) const {
  if (vertices_.empty() || length_tu_ <= 0.0) return 1.0;
  return std::clamp(1.0 - (vertices_.back().t_tu - t_tu) / length_tu_, 0.0, 1.0);
}

Vec3 OrbitTrail::point_between(std::size_t i, double s) const {
  const Vertex& a = vertices_[i];
  const Vertex& b = vertices_[i + 1];
  const double h = b.t_tu - a.t_tu;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * a.r + (s3 - 2 * s2 + s) * h * a.v + (-2 * s3 + 3 * s2) * b.r + (s3 - s2) * h * b.v;
}

double OrbitTrail::time_between(std::size_t i, double s) const {
  return vertices_[i].t_tu + s * (vertices_[i + 1].t_tu - vertices_[i].t_tu);
}

double OrbitTrail::earth_angle_between(std::size_t i, double s) const {
  return vertices_[i].earth_angle_rad + s * (vertices_[i + 1].earth_angle_rad - vertices_[i].earth_angle_rad);
}

}  // namespace ff::render

#include "render/orbit_camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "sim/units.hpp"

namespace ff::render {
namespace {

// The view fits the target sphere with this factor of room around it.
constexpr double framing_margin = 1.6;
// Smallest formation radius the camera frames (R_E): 0.5 km, so a single satellite, or a
// formation that has collapsed, is still seen from a finite distance.
constexpr double min_extent_re = 0.5 / units::earth_radius_km;

double clamped_elevation_rad(const RenderSettings& s) {
  return std::clamp(s.camera_elevation_deg, -89.0, 89.0) * units::deg;
}

// Distance at which a sphere of radius r fills the smaller half-angle of the view, with margin.
double fit_distance(double radius, const RenderSettings& s, double aspect) {
  const double half_v = 0.5 * s.camera_fov_y_deg * units::deg;
  const double half_h = std::atan(std::tan(half_v) * aspect);
  return framing_margin * radius / std::sin(std::min(half_v, half_h)) / s.camera_zoom;
}

}  // namespace

OrbitCamera::OrbitCamera(const Vec3& eye, const Vec3& target, const Vec3& up, double near, double far,
                         const RenderSettings& settings, double aspect)
    : eye_(eye), near_(near), far_(far) {
  const Vec3 forward = (target - eye).normalized();
  const glm::dmat4 view = glm::lookAt(glm::dvec3(0.0), glm::dvec3(forward.x(), forward.y(), forward.z()),
                                      glm::dvec3(up.x(), up.y(), up.z()));
  const glm::dmat4 projection = glm::perspective(settings.camera_fov_y_deg * units::deg, aspect, near, far);
  view_projection_ = projection * view;
}

OrbitCamera OrbitCamera::around_formation(const Vec3& centre, const HillFrame& local, double extent_re,
                                          double max_radius_re, const RenderSettings& settings, double aspect) {
  const double az = settings.camera_azimuth_deg * units::deg;
  const double el = clamped_elevation_rad(settings);
  const Vec3 direction = std::cos(el) * (std::cos(az) * -local.y_along_track + std::sin(az) * local.z_cross_track) +
                         std::sin(el) * local.x_radial;
  const double distance = fit_distance(std::max(extent_re, min_extent_re), settings, aspect);
  const Vec3 eye = centre + distance * direction;
  // The orbit trails pass closer to the camera than the formation does; a near plane at a small
  // fraction of the distance keeps them, and the depth range (far / near ~ 1e4) stays within
  // what a 24-bit depth buffer resolves.
  const double near = 0.02 * distance;
  const double far = eye.norm() + std::max(1.0, max_radius_re) + distance;
  return OrbitCamera(eye, centre, local.x_radial, near, far, settings, aspect);
}

OrbitCamera OrbitCamera::around_earth(double max_radius_re, const RenderSettings& settings, double aspect) {
  const double az = settings.camera_azimuth_deg * units::deg;
  const double el = clamped_elevation_rad(settings);
  const double radius = std::max(1.0, max_radius_re);
  const double distance = fit_distance(radius, settings, aspect);
  const Vec3 eye = distance * Vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const double near = std::max(0.5 * (distance - radius), 0.005 * distance);
  const double far = distance + radius + 0.1;
  return OrbitCamera(eye, Vec3::Zero(), Vec3::UnitZ(), near, far, settings, aspect);
}

glm::vec3 OrbitCamera::relative(const Vec3& p_inertial) const {
  const Vec3 d = p_inertial - eye_;
  return glm::vec3(static_cast<float>(d.x()), static_cast<float>(d.y()), static_cast<float>(d.z()));
}

std::optional<Vec3> OrbitCamera::project(const Vec3& p_inertial, const PixelRect& view) const {
  const Vec3 d = p_inertial - eye_;
  const glm::dvec4 clip = view_projection_ * glm::dvec4(d.x(), d.y(), d.z(), 1.0);
  if (clip.w <= 0.0) return std::nullopt;
  const double ndc_x = clip.x / clip.w, ndc_y = clip.y / clip.w, ndc_z = clip.z / clip.w;
  return Vec3(view.x + 0.5 * (ndc_x + 1.0) * view.width, view.y + 0.5 * (1.0 - ndc_y) * view.height, ndc_z);
}

}  // namespace ff::render

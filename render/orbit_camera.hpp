#pragma once
// The 3D view's camera. Its eye position is kept in double precision (inertial, R_E); every
// vertex is drawn relative to the eye (p - eye, in double, then converted to float), so the
// float matrices only ever see distances of the size of the scene around the camera and nothing
// jitters at 7000 km (float has 0.5 m resolution there, and far less in products with matrices).
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <optional>

#include "render/pixel_rect.hpp"
#include "render/render_settings.hpp"
#include "sim/diagnostics/relative_motion.hpp"
#include "sim/vec3.hpp"

namespace ff::render {

class OrbitCamera {
 public:
  // Camera around a formation: looks at `centre` (inertial, R_E) from the direction given by the
  // settings' azimuth and elevation in `local` (satellite 1's Hill frame: radial is "up"), from a
  // distance that fits a sphere of radius `extent_re` around the centre into the view (with a
  // margin, divided by the zoom). `max_radius_re` is the largest |r| of anything drawn besides
  // the Earth (sets the far plane). aspect = view width / height.
  static OrbitCamera around_formation(const Vec3& centre, const HillFrame& local, double extent_re,
                                      double max_radius_re, const RenderSettings& settings, double aspect);
  // Camera around the Earth: looks at the Earth's centre from the settings' azimuth and elevation
  // (inertial), far enough to fit the Earth and everything within max_radius_re.
  static OrbitCamera around_earth(double max_radius_re, const RenderSettings& settings, double aspect);

  const Vec3& eye() const { return eye_; }
  // p - eye in float, for vertex data.
  glm::vec3 relative(const Vec3& p_inertial) const;
  // Projection * view for eye-relative positions.
  glm::mat4 view_projection() const { return glm::mat4(view_projection_); }
  double near_re() const { return near_; }
  double far_re() const { return far_; }
  // Where an inertial point lands in the view rectangle `view`: x, y in top-down frame pixels
  // (pixel i spans [i, i + 1), so its centre is i + 0.5), z the normalised depth in [-1, 1].
  // Empty when the point is behind the camera.
  std::optional<Vec3> project(const Vec3& p_inertial, const PixelRect& view) const;

 private:
  OrbitCamera(const Vec3& eye, const Vec3& target, const Vec3& up, double near, double far,
              const RenderSettings& settings, double aspect);
  Vec3 eye_;
  double near_, far_;
  glm::dmat4 view_projection_;
};

}  // namespace ff::render

// Night lights only on the night hemisphere: the frame with and without them (xplanet-images'
// night.jpg) is the same at every sampled surface point that the Sun stands more than 9 degrees
// above, and differs at some point that it stands more than 9 degrees below (the variant that
// must see a difference: the lights are drawn at all). Each point is projected to its pixel with
// the renderer's own projection; points near the limb are left out.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "render/gl_context.hpp"
#include "support/render_support.hpp"

namespace ff::render::test {
namespace {

constexpr int width = 640, height = 360;

TEST(NightLights, OnlyOnTheNightHemisphere) {
  auto context = make_gl_context(GlBackend::osmesa, width, height);
  const Snapshot snapshot = formation_snapshot(20.0);
  const auto frame = [&](bool lights) {
    RenderSettings s;
    s.width_px = width;
    s.height_px = height;
    s.camera_target = CameraTarget::earth;
    s.camera_azimuth_deg = 200.0;  // the terminator across the disc
    s.camera_elevation_deg = 10.0;
    s.night_lights = lights;
    FrameRenderer renderer(*context, s, default_render_assets());
    if (!renderer.warnings().empty()) ADD_FAILURE() << renderer.warnings().front();
    renderer.push(snapshot);
    RgbaImage image = render(renderer);
    return std::make_pair(image, renderer.camera_eye());
  };
  const auto [with, eye] = frame(true);
  const auto without = frame(false).first;

  RenderSettings s;
  s.width_px = width;
  s.height_px = height;
  s.camera_target = CameraTarget::earth;
  s.camera_azimuth_deg = 200.0;
  s.camera_elevation_deg = 10.0;
  FrameRenderer projector(*context, s, default_render_assets());
  projector.push(snapshot);

  const Vec3 sun = snapshot.sun_direction.normalized();
  int day_points = 0, day_differ = 0, night_points = 0, night_differ = 0;
  for (int lat = -80; lat <= 80; lat += 2)
    for (int lon = 0; lon < 360; lon += 2) {
      const double la = lat * units::deg, lo = lon * units::deg;
      const Vec3 p(std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la));
      const Vec3 to_eye = (eye - p).normalized();
      if (p.dot(to_eye) < 0.3) continue;  // behind the Earth or near the limb
      const auto pixel = projector.project(p);
      if (!pixel) continue;
      const int x = static_cast<int>(pixel->x()), y = static_cast<int>(pixel->y());
      if (x < 1 || y < 1 || x >= width - 1 || y >= height - 1) continue;
      const std::size_t at = (static_cast<std::size_t>(y) * width + x) * 4;
      const bool differs = std::memcmp(with.rgba.data() + at, without.rgba.data() + at, 3) != 0;
      const double elevation = p.dot(sun);
      if (elevation > std::sin(9.0 * units::deg)) {
        ++day_points;
        day_differ += differs;
      } else if (elevation < -std::sin(9.0 * units::deg)) {
        ++night_points;
        night_differ += differs;
      }
    }
  ASSERT_GT(day_points, 200);
  ASSERT_GT(night_points, 200);
  EXPECT_EQ(day_differ, 0) << "of " << day_points << " day points";
  EXPECT_GT(night_differ, night_points / 50) << "of " << night_points << " night points";
}

}  // namespace
}  // namespace ff::render::test

// Ground tracks. The geometry against a known value: a circular orbit's track one period later
// lies west of the earlier one by the angle the Earth turns in a period (at 400 km, T = 92.56 min
// and the shift is 23.20 degrees: omega_E = 7.292115e-5 rad/s, IERS), and the point keeps the
// satellite's geocentric latitude. In the renderer, the frame with ground tracks differs from the
// one without only within 4 px of the track as ground_track_point places it, and it differs at
// most of the track's points that face the camera; the variant that must fail: the Earth turned
// the wrong way, whose track the drawn pixels do not follow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "render/ground_track.hpp"
#include "render/orbit_trail.hpp"
#include "sim/kepler.hpp"
#include "support/render_support.hpp"

namespace ff::render::test {
namespace {

TEST(GroundTrack, ShiftsWestByTheEarthsTurnInAPeriod) {
  const double a = units::km_to_re(6378.137 + 400.0);
  const double period_tu = 2.0 * units::pi * std::pow(a, 1.5);
  const KeplerElements el{a, 0.0, 51.6 * units::deg, 0.7, 0.0, 0.3};
  const Vec3 r = elements_to_state(el).r;  // the same inertial point one period apart
  const double eta0 = 1.234, eta1 = eta0 + units::earth_rotation_rad_tu * period_tu;
  const Vec3 earlier = ground_track_point(r, eta0, eta1, 1.0), now = ground_track_point(r, eta1, eta1, 1.0);
  const double east_rad =
      std::remainder(std::atan2(earlier.y(), earlier.x()) - std::atan2(now.y(), now.x()), 2.0 * units::pi);
  EXPECT_NEAR(period_tu * units::time_unit_s / 60.0, 92.56, 0.01);
  EXPECT_NEAR(east_rad / units::deg, 23.20, 0.01);  // the earlier track is east: the new one is west of it
  EXPECT_NEAR(east_rad, units::earth_rotation_rad_tu * period_tu, 1e-12);
  EXPECT_NEAR(now.z(), r.normalized().z(), 1e-15);  // the geocentric latitude
  EXPECT_NEAR(earlier.z(), r.normalized().z(), 1e-15);
  EXPECT_NEAR(ground_track_point(r, eta0, eta1, 1.002).norm(), 1.002, 1e-15);
}

struct TrackFrame {
  RgbaImage with, without;
  std::vector<Snapshot> history;
  std::vector<Eigen::Vector2d> track_px;       // the track as ground_track_point places it
  std::vector<Eigen::Vector2d> facing_px;      // its points that face the camera
  std::vector<Eigen::Vector2d> wrong_turn_px;  // the Earth turned the other way
};

TrackFrame track_frame() {
  constexpr int width = 640, height = 360;
  static auto context = make_gl_context(GlBackend::osmesa, width, height);
  TrackFrame out;
  out.history = formation_history(20.0, 7.0, 700);  // about 1.4 degrees of arc apart
  RenderSettings s;
  s.width_px = width;
  s.height_px = height;
  s.camera_target = CameraTarget::earth;
  // Looking down on the older half of the track, where the Earth's turn has carried it furthest.
  const Snapshot& middle = out.history[out.history.size() / 3];
  const Vec3 seen = ground_track_point(middle.r[0], middle.earth_angle_rad, out.history.back().earth_angle_rad, 1.0);
  s.camera_azimuth_deg = std::atan2(seen.y(), seen.x()) / units::deg;
  s.camera_elevation_deg = std::asin(seen.z()) / units::deg;
  s.stars = false;
  s.labels = s.links = false;
  s.orbit_rings = OrbitRings::off;
  s.trail_length_tu = 0.0;  // the ground tracks span the trails: keep only them apart
  Vec3 eye;
  for (const bool tracks : {true, false}) {
    RenderSettings t = s;
    t.trail_length_tu = 7.3;
    t.ground_tracks = tracks;
    FrameRenderer renderer(*context, t, default_render_assets());
    for (const Snapshot& snapshot : out.history) renderer.push(snapshot);
    (tracks ? out.with : out.without) = render(renderer);
    eye = renderer.camera_eye();
  }
  // Trails are drawn in both frames: the difference is the ground tracks alone.
  FrameRenderer projector(*context, s, default_render_assets());
  projector.push(out.history.back());
  const double now = out.history.back().earth_angle_rad;
  for (std::size_t j = 0; j < out.history.size(); ++j)
    for (const Vec3& r : out.history[j].r) {
      const Snapshot& snapshot = out.history[j];
      const Vec3 p = ground_track_point(r, snapshot.earth_angle_rad, now, 1.0);
      const Vec3 wrong = ground_track_point(r, now, snapshot.earth_angle_rad, 1.0);
      if (const auto px = projector.project(p)) {
        out.track_px.emplace_back(px->x(), px->y());
        // The newer 70 %: the oldest part fades out (the trail's freshness).
        if (p.dot((eye - p).normalized()) > 0.3 && j >= 3 * out.history.size() / 10)
          out.facing_px.emplace_back(px->x(), px->y());
      }
      if (const auto px = projector.project(wrong)) out.wrong_turn_px.emplace_back(px->x(), px->y());
    }
  return out;
}

// The pixels where the frames differ that are further than 4 px from every point of `track`.
int pixels_off_the_track(const TrackFrame& f, const std::vector<Eigen::Vector2d>& track, int& differing) {
  int off = 0;
  differing = 0;
  for (int y = 0; y < f.with.height; ++y)
    for (int x = 0; x < f.with.width; ++x) {
      const std::size_t at = (static_cast<std::size_t>(y) * f.with.width + x) * 4;
      if (std::memcmp(f.with.rgba.data() + at, f.without.rgba.data() + at, 3) == 0) continue;
      ++differing;
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      const bool near = std::any_of(track.begin(), track.end(),
                                    [&](const Eigen::Vector2d& q) { return (q - p).squaredNorm() <= 16.0; });
      off += !near;
    }
  return off;
}

TEST(GroundTrack, DrawnWhereTheEarthCarriedThePointsUnderTheSatellites) {
  const TrackFrame f = track_frame();
  int differing = 0;
  EXPECT_EQ(pixels_off_the_track(f, f.track_px, differing), 0) << "of " << differing << " differing pixels";
  EXPECT_GT(differing, 300);
  ASSERT_GT(f.facing_px.size(), 300u);
  int drawn = 0;
  for (const Eigen::Vector2d& q : f.facing_px) {
    const int x = static_cast<int>(q.x()), y = static_cast<int>(q.y());
    bool differs = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const std::size_t at = (static_cast<std::size_t>(y + dy) * f.with.width + (x + dx)) * 4;
        differs |= std::memcmp(f.with.rgba.data() + at, f.without.rgba.data() + at, 3) != 0;
      }
    drawn += differs;
  }
  EXPECT_GT(drawn, static_cast<int>(0.9 * f.facing_px.size())) << "of " << f.facing_px.size();
  // The variant that must fail: the drawn track is not the one of an Earth turning westward.
  const int off_the_wrong_track = pixels_off_the_track(f, f.wrong_turn_px, differing);
  EXPECT_GT(off_the_wrong_track, differing / 4) << "of " << differing;
}

}  // namespace
}  // namespace ff::render::test

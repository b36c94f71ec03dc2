// Where things land in the frame: markers at the projected pixel of their positions (3D view and
// Hill panel), the Earth's orientation and lighting, the camera framing, and the pure helpers
// behind them (scale-bar lengths, trails, the sphere mesh, UTF-8).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "render/earth_mesh.hpp"
#include "render/earth_texture.hpp"
#include "render/gl_context.hpp"
#include "render/hill_panel.hpp"
#include "render/palette.hpp"
#include "render/scale_bar.hpp"
#include "render/text_renderer.hpp"
#include "render/trail_buffer.hpp"
#include "sim/formation_state.hpp"
#include "sim/kepler.hpp"
#include "support/render_support.hpp"

namespace ff::render::test {
namespace {

constexpr int width = 480, height = 270;

// Centroid (pixel centres at +0.5) of the pixels within `tolerance` levels of `colour` inside
// `window`; empty when there are none.
std::optional<Eigen::Vector2d> colour_centroid(const RgbaImage& image, Rgb8 colour, const PixelRect& window,
                                               int tolerance = 2) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int count = 0;
  for (int y = std::max(0, window.y); y < std::min(image.height, window.y + window.height); ++y)
    for (int x = std::max(0, window.x); x < std::min(image.width, window.x + window.width); ++x) {
      const std::uint8_t* p = image.rgba.data() + (static_cast<std::size_t>(y) * image.width + x) * 4;
      if (std::abs(p[0] - colour.r) <= tolerance && std::abs(p[1] - colour.g) <= tolerance &&
          std::abs(p[2] - colour.b) <= tolerance) {
        sum += Eigen::Vector2d(x + 0.5, y + 0.5);
        ++count;
      }
    }
  if (count == 0) return std::nullopt;
  return sum / count;
}

// The marker check: a found centroid within tolerance_px of the expected pixel.
bool marker_at(const std::optional<Eigen::Vector2d>& centroid, const Eigen::Vector2d& expected, double tolerance_px) {
  return centroid && (*centroid - expected).norm() <= tolerance_px;
}

PixelRect window_around(const Eigen::Vector2d& p, int half) {
  return {static_cast<int>(p.x()) - half, static_cast<int>(p.y()) - half, 2 * half + 1, 2 * half + 1};
}

class RenderGeometry : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = make_gl_context(GlBackend::osmesa, width, height).release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static RenderSettings split_settings() {
    RenderSettings s;
    s.width_px = width;
    s.height_px = height;
    s.hill_layout = HillLayout::split;
    return s;
  }
  static GlContext* context_;
};
GlContext* RenderGeometry::context_ = nullptr;

// One snapshot only, so there are no trails in the marker colours near the markers.
TEST_F(RenderGeometry, MarkersSitAtTheProjectedPixelOfTheirPositions) {
  for (HillCentre centre : {HillCentre::satellite1, HillCentre::barycentre}) {
    RenderSettings s = split_settings();
    s.hill_centre = centre;
    FrameRenderer renderer(*context_, s, default_render_assets());
    const Snapshot snapshot = formation_snapshot(20.0);
    renderer.push(snapshot);
    const RgbaImage image = render(renderer);
    for (std::size_t k = 0; k < snapshot.r.size(); ++k) {
      const Rgb8 colour = satellite_colour(k);
      const auto projected = renderer.project(snapshot.r[k]);
      ASSERT_TRUE(projected.has_value());
      const Eigen::Vector2d expected(projected->x(), projected->y());
      EXPECT_TRUE(renderer.view_rect().contains(expected.x(), expected.y()));
      // The window (+-12 px) holds the whole marker (radius 3.5 px) and no other satellite.
      const auto found = colour_centroid(image, colour, window_around(expected, 12));
      ASSERT_TRUE(found.has_value()) << "satellite " << k + 1 << " not found in the 3D view";
      const double error = (*found - expected).norm();
      std::printf("3D view, satellite %zu: centroid %.2f px from the projection\n", k + 1, error);
      // 1 px: the disc is drawn symmetric about the projected centre; pixel quantisation of the
      // disc's inside moves its centroid by well under a pixel.
      EXPECT_TRUE(marker_at(found, expected, 1.0));

      const Eigen::Vector2d in_panel = renderer.project_hill(renderer.hill_positions_km()[k]);
      EXPECT_TRUE(renderer.hill_panel_rect().contains(in_panel.x(), in_panel.y()));
      const auto found_in_panel = colour_centroid(image, colour, window_around(in_panel, 8));
      ASSERT_TRUE(found_in_panel.has_value()) << "satellite " << k + 1 << " not found in the Hill panel";
      std::printf("Hill panel, satellite %zu: centroid %.2f px from the projection\n", k + 1,
                  (*found_in_panel - in_panel).norm());
      EXPECT_TRUE(marker_at(found_in_panel, in_panel, 1.0));
      // Designed to fail: the same check rejects a position 3 px off.
      EXPECT_FALSE(marker_at(found, expected + Eigen::Vector2d(3.0, 0.0), 1.0));
    }
  }
}

// Satellite 2 in an orbit tilted by 0.0002 rad (a cross-track swing of 1.4 km), satellite 3 in
// satellite 1's plane 30 km ahead: the cross-track plot shows what the radial one cannot.
Snapshot cross_track_snapshot() {
  const double a = units::km_to_re(7000.0), i = 50.0 * units::deg;
  Snapshot s = snapshot_of({{a, 0.0, i, 0.5, 0.0, 1.0},
                            {a, 0.001, i + 0.0002, 0.5, 0.0, 0.999},
                            {a, 0.0, i, 0.5, 0.0, 1.0 + units::km_to_re(30.0) / a}});
  s.sun_direction = Vec3(1.0, 0.0, 0.0);
  return s;
}

TEST_F(RenderGeometry, CrossTrackPlotShowsEachSatelliteOnItsOwnScale) {
  FrameRenderer renderer(*context_, split_settings(), default_render_assets());
  const Snapshot snapshot = cross_track_snapshot();
  renderer.push(snapshot);
  const RgbaImage image = render(renderer);
  const std::vector<Vec3>& hill = renderer.hill_positions_km();
  ASSERT_GT(std::abs(hill[1].z()), 0.5);   // km: the tilt shows across the track
  ASSERT_LT(std::abs(hill[2].z()), 1e-6);  // and the in-plane satellite has none
  const double radial_km_per_px =
      std::abs(10.0 / (renderer.project_hill(Vec3(10.0, 0, 0)) - renderer.project_hill(Vec3::Zero())).y());
  for (std::size_t k = 0; k < snapshot.r.size(); ++k) {
    const std::optional<Eigen::Vector2d> at = renderer.project_cross_track(hill[k]);
    ASSERT_TRUE(at.has_value());
    // Straight below the satellite's place in the radial plot: the along-track axis is shared.
    EXPECT_NEAR(at->x(), renderer.project_hill(hill[k]).x(), 1e-9);
    const auto found = colour_centroid(image, satellite_colour(k), window_around(*at, 6));
    ASSERT_TRUE(found.has_value()) << "satellite " << k + 1 << " not found in the cross-track plot";
    std::printf("cross-track plot, satellite %zu: centroid %.2f px from the projection (%.2f, %.2f)\n", k + 1,
                (*found - *at).norm(), found->x() - at->x(), found->y() - at->y());
    EXPECT_TRUE(marker_at(found, *at, 1.0));
    if (k == 1) {
      // Its own scale: the 1.4 km swing fills the plot, where the radial plot's scale (shared with
      // along-track, which spans tens of km) would leave it a few pixels from the axis. The
      // variant that must fail: the marker is not where that scale would put it.
      const Eigen::Vector2d axis = *renderer.project_cross_track(Vec3::Zero());
      EXPECT_LT(renderer.cross_track_km_per_px(), 0.5 * radial_km_per_px);
      const Eigen::Vector2d on_radial_scale(at->x(), axis.y() - hill[k].z() / radial_km_per_px);
      EXPECT_GT((*at - on_radial_scale).norm(), 3.0);
      EXPECT_FALSE(marker_at(found, on_radial_scale, 1.0));
    }
  }
}

TEST_F(RenderGeometry, CrossTrackPlotOnlyWhenAskedAndWhenThereIsRoom) {
  RenderSettings off = split_settings();
  off.cross_track = false;
  RenderSettings inset = split_settings();
  inset.hill_layout = HillLayout::inset;  // 46 % of 270 lines: under kCrossTrackMinPanelPx
  for (const RenderSettings& s : {off, inset}) {
    FrameRenderer renderer(*context_, s, default_render_assets());
    renderer.push(cross_track_snapshot());
    EXPECT_LT(renderer.hill_panel_rect().height, s.cross_track ? kCrossTrackMinPanelPx : 10000);
    EXPECT_FALSE(renderer.project_cross_track(Vec3::Zero()).has_value());
  }
}

TEST_F(RenderGeometry, HillPositionsMatchTheSimulationsDiagnostics) {
  const Snapshot snapshot = formation_snapshot(20.0);
  // satellite 1 centre: the snapshot's own pairs (km).
  const auto relative = hill_positions_km(snapshot, HillCentre::satellite1);
  EXPECT_EQ(relative[0], Vec3::Zero());
  for (std::size_t k = 1; k < snapshot.r.size(); ++k)
    EXPECT_LT((relative[k] - units::earth_radius_km * snapshot.pairs[k - 1].hill).norm(), 1e-9);
  // barycentre: against sim's hill_position (an independent implementation); 1e-9 km is
  // roundoff of differences of 7000 km vectors.
  FormationState state{snapshot.t_tu, snapshot.r, snapshot.v};
  const auto about_barycentre = hill_positions_km(snapshot, HillCentre::barycentre);
  for (std::size_t k = 0; k < snapshot.r.size(); ++k)
    EXPECT_LT((about_barycentre[k] - units::earth_radius_km * hill_position(state, 0, barycentre(state), k)).norm(),
              1e-9);
  // The panel shows along-track to the right and radial up.
  RenderSettings s = split_settings();
  FrameRenderer renderer(*context_, s, default_render_assets());
  renderer.push(snapshot);
  const Eigen::Vector2d origin = renderer.project_hill(Vec3::Zero());
  EXPECT_GT(renderer.project_hill(Vec3(0.0, 10.0, 0.0)).x(), origin.x());
  EXPECT_LT(renderer.project_hill(Vec3(10.0, 0.0, 0.0)).y(), origin.y());
  // Equal scales: 10 km is the same number of pixels on both axes.
  EXPECT_NEAR(renderer.project_hill(Vec3(0.0, 10.0, 0.0)).x() - origin.x(),
              origin.y() - renderer.project_hill(Vec3(10.0, 0.0, 0.0)).y(), 1e-9);
}

// The Earth-fixed x axis (longitude 0) faces an observer on the inertial axis at angle
// earth_angle, and the Sun lights the side it faces. Checked on the procedural globe, whose
// prime meridian and equator are bright lines.
TEST_F(RenderGeometry, EarthIsTurnedByTheEarthAngleAndLitFromTheSun) {
  RenderSettings s;
  s.width_px = width;
  s.height_px = height;
  s.camera_target = CameraTarget::earth;
  s.camera_azimuth_deg = 40.0;
  s.camera_elevation_deg = 0.0;
  s.camera_zoom = 1.5;
  RenderAssets assets = default_render_assets();
  assets.earth_texture = "/nonexistent/earth.jpg";
  FrameRenderer renderer(*context_, s, assets);
  // Luma at the Earth's centre and on the prime meridian 20 deg north of it (as seen).
  const auto sample = [&](double earth_angle_deg, const Vec3& sun) {
    Snapshot snapshot = formation_snapshot(20.0);
    snapshot.earth_angle_rad = earth_angle_deg * units::deg;
    snapshot.sun_direction = sun;
    renderer.push(snapshot);
    const RgbaImage image = render(renderer);
    const auto luma = [&](const Vec3& p) {
      const auto px = renderer.project(p);
      const std::uint8_t* c =
          image.rgba.data() + (static_cast<std::size_t>(px->y()) * image.width + static_cast<std::size_t>(px->x())) * 4;
      return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
    };
    const double az = 40.0 * units::deg, lat = 20.0 * units::deg;
    return std::pair{luma(Vec3(std::cos(az), std::sin(az), 0.0)),
                     luma(Vec3(std::cos(lat) * std::cos(az), std::cos(lat) * std::sin(az), std::sin(lat)))};
  };
  const Vec3 towards_camera(std::cos(40.0 * units::deg), std::sin(40.0 * units::deg), 0.0);
  const auto [lit_centre, lit_meridian] = sample(40.0, towards_camera);
  const auto [off_centre, off_meridian] = sample(55.0, towards_camera);  // longitude -15 deg faces the camera
  const auto [night_centre, night_meridian] = sample(40.0, -towards_camera);
  std::printf("meridian in view: %.0f, turned away: %.0f, night side: %.0f (luma)\n", lit_meridian, off_meridian,
              night_meridian);
  EXPECT_GT(lit_meridian, off_meridian + 40.0);  // the bright meridian line is only at longitude 0
  EXPECT_GT(lit_centre, 120.0);                  // equator x meridian, lit
  EXPECT_GT(off_centre, 80.0);                   // still the (bright) equator
  EXPECT_LT(night_centre, 25.0);                 // the night side is dark
  EXPECT_GT(lit_centre, 4.0 * night_centre);
}

TEST_F(RenderGeometry, FormationCameraKeepsEverySatelliteInView) {
  for (double zoom : {0.5, 1.0, 2.0}) {
    RenderSettings s = split_settings();
    s.camera_zoom = zoom;
    FrameRenderer renderer(*context_, s, default_render_assets());
    const Snapshot snapshot = formation_snapshot(20.0);
    renderer.push(snapshot);
    const PixelRect view = renderer.view_rect();
    for (const Vec3& r : snapshot.r) {
      const auto p = renderer.project(r);
      ASSERT_TRUE(p.has_value());
      EXPECT_TRUE(view.contains(p->x(), p->y())) << "zoom " << zoom;
    }
    // The camera is outside the formation, above the Earth.
    EXPECT_GT(renderer.camera_eye().norm(), snapshot.r[0].norm());
  }
}

TEST(RenderHelpers, NiceLengthsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_length_at_most(37.0), 20.0);
  EXPECT_DOUBLE_EQ(nice_length_at_most(0.8), 0.5);
  EXPECT_DOUBLE_EQ(nice_length_at_most(5.0), 5.0);
  EXPECT_DOUBLE_EQ(nice_length_at_most(1000.0), 1000.0);
  EXPECT_DOUBLE_EQ(nice_length_at_most(1999.0), 1000.0);
  EXPECT_DOUBLE_EQ(nice_length_at_most(0.0123), 0.01);
  EXPECT_THROW(nice_length_at_most(0.0), std::invalid_argument);
  EXPECT_EQ(format_km(20.0), "20 km");
  EXPECT_EQ(format_km(0.5), "0.5 km");
  EXPECT_EQ(format_km(1000.0), "1000 km");
  EXPECT_EQ(format_km(0.002), "0.002 km");
}

TEST(RenderHelpers, TrailKeepsItsTimeWindowAndRestartsWhenTimeGoesBack) {
  TrailBuffer trail(10.0, 11);  // samples at least 1 tu apart
  for (int i = 0; i <= 400; ++i) trail.push(0.1 * i, Vec3(i, 0, 0));
  const auto& samples = trail.samples();
  EXPECT_DOUBLE_EQ(samples.back().t_tu, 40.0);  // the newest is always the latest push
  EXPECT_LE(samples.back().t_tu - samples.front().t_tu, 10.0);
  EXPECT_LE(samples.size(), 12u);
  EXPECT_DOUBLE_EQ(trail.freshness(samples.back()), 1.0);
  EXPECT_NEAR(trail.freshness(samples.front()), 0.0, 0.1);
  trail.push(5.0, Vec3::Zero());
  EXPECT_EQ(trail.samples().size(), 1u);
}

TEST(RenderHelpers, SphereGridCoversTheSphereFacingOutwards) {
  const SphereGrid grid = make_sphere_grid(16, 8);
  EXPECT_EQ(grid.vertices.size(), 17u * 9u * 5u);
  EXPECT_EQ(grid.indices.size(), 16u * 8u * 6u);
  for (std::size_t t = 0; t < grid.indices.size(); t += 3) {
    const auto p = [&](std::size_t i) {
      const float* v = grid.vertices.data() + grid.indices[t + i] * 5;
      return Eigen::Vector3d(v[0], v[1], v[2]);
    };
    const Eigen::Vector3d normal = (p(1) - p(0)).cross(p(2) - p(0));
    if (normal.norm() < 1e-9) continue;              // degenerate triangles at the poles
    EXPECT_GT(normal.dot(p(0) + p(1) + p(2)), 0.0);  // counter-clockwise seen from outside
  }
}

TEST(RenderHelpers, ProceduralGlobeHasItsGraticule) {
  const RgbaImage globe = procedural_earth_image(360, 180);
  const auto blue_at = [&](double lon, double lat) {
    const int col = static_cast<int>((lon + 180.0) / 360.0 * 360.0),
              row = static_cast<int>((90.0 - lat) / 180.0 * 180.0);
    return globe.rgba[(static_cast<std::size_t>(row) * 360 + col) * 4 + 2];
  };
  EXPECT_GT(blue_at(0.0, 45.0), blue_at(15.0, 45.0) + 50);  // prime meridian
  EXPECT_GT(blue_at(15.0, 0.0), blue_at(15.0, 15.0) + 50);  // equator
}

TEST(RenderHelpers, Utf8DecodesSymbolsAndReplacesBadBytes) {
  EXPECT_EQ(decode_utf8("a\u2192\u00b0"), std::u32string(U"a\u2192\u00b0"));
  EXPECT_EQ(decode_utf8("\xff"
                        "b"),
            std::u32string(U"\uFFFDb"));
}

}  // namespace
}  // namespace ff::render::test

// The sky: the catalogue read as xplanet ships it (every star, Sirius the brightest, positions in
// J2000 axes), malformed lines reported at their line and column, and bright stars drawn at the
// pixel their direction projects to: the centroid of what the stars add to the frame near Sirius
// and near Polaris is within 1 px of the renderer's projection of the direction. The variant that
// must fail: the same centroid against the direction of a star 1 degree away.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include "render/gl_context.hpp"
#include "render/star_field.hpp"
#include "support/render_support.hpp"
#include "support/temp_files.hpp"

namespace ff::render::test {
namespace {

constexpr int width = 640, height = 360;

Vec3 direction_of(double dec_deg, double ra_h) {
  const double dec = dec_deg * units::deg, ra = ra_h * units::pi / 12.0;
  return {std::cos(dec) * std::cos(ra), std::cos(dec) * std::sin(ra), std::sin(dec)};
}

// BSC 2491 (Sirius) and 424 (Polaris) as the catalogue gives them.
const Vec3 kSirius = direction_of(-16.7161, 6.7525);
const Vec3 kPolaris = direction_of(89.2642, 2.5303);

TEST(StarCatalogue, ReadsEveryStarOfTheCatalogue) {
  const std::vector<Star> stars = read_star_catalogue(default_render_assets().star_catalogue);
  EXPECT_EQ(stars.size(), 9096u);
  const auto brightest = std::min_element(stars.begin(), stars.end(),
                                          [](const Star& a, const Star& b) { return a.magnitude < b.magnitude; });
  EXPECT_DOUBLE_EQ(brightest->magnitude, -1.46);
  EXPECT_LT((brightest->direction - kSirius).norm(), 1e-12);
  EXPECT_GT(star_look(-1.46).radius_px, star_look(2.0).radius_px);
  EXPECT_GT(star_look(2.0).brightness, star_look(6.0).brightness);
}

TEST(StarCatalogue, AMalformedLineIsReportedWhereItIs) {
  ff::test::TempDir dir;
  const auto path = dir / "BSC";
  ff::test::write_text(path, "# header\n\n-16.7161  6.7525 -1.46\n 12.0  25.5  1.0\n");
  try {
    read_star_catalogue(path);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":4:8: expected the right ascension in hours"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_star_catalogue(dir / "missing"), std::runtime_error);
}

// The Earth camera turned so that `star` is 14 degrees from the view's centre, away from the Earth.
struct SkyFrame {
  RgbaImage with, without;
  std::optional<Vec3> pixel;      // where the renderer projects the direction
  std::optional<Vec3> off_pixel;  // and a direction 1 degree away
};

SkyFrame sky_towards(GlContext& context, const Vec3& star, const Vec3& aside) {
  const Vec3 u = (aside - aside.dot(star) * star).normalized();
  const Vec3 off = (std::cos(1.0 * units::deg) * star + std::sin(1.0 * units::deg) * u).normalized();
  const Vec3 camera = -(std::cos(14.0 * units::deg) * star + std::sin(14.0 * units::deg) * u);
  RenderSettings s;
  s.width_px = width;
  s.height_px = height;
  s.camera_target = CameraTarget::earth;
  s.camera_azimuth_deg = std::atan2(camera.y(), camera.x()) / units::deg;
  s.camera_elevation_deg = std::asin(camera.z()) / units::deg;
  s.camera_zoom = 0.4;
  s.night_lights = false;
  SkyFrame f;
  for (const bool stars : {true, false}) {
    s.stars = stars;
    FrameRenderer renderer(context, s, default_render_assets());
    Snapshot snapshot = formation_snapshot(20.0);
    renderer.push(snapshot);
    (stars ? f.with : f.without) = render(renderer);
    f.pixel = renderer.project(renderer.camera_eye() + 1e6 * star);
    f.off_pixel = renderer.project(renderer.camera_eye() + 1e6 * off);
  }
  return f;
}

// The centroid of the brightness the stars add within 8 px of `around`.
std::optional<Eigen::Vector2d> added_light_centroid(const SkyFrame& f, const Eigen::Vector2d& around) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double weight = 0.0;
  for (int y = static_cast<int>(around.y()) - 8; y <= static_cast<int>(around.y()) + 8; ++y)
    for (int x = static_cast<int>(around.x()) - 8; x <= static_cast<int>(around.x()) + 8; ++x) {
      if (x < 0 || y < 0 || x >= width || y >= height) continue;
      const std::size_t at = (static_cast<std::size_t>(y) * width + x) * 4;
      double added = 0.0;
      for (int c = 0; c < 3; ++c) added += std::max(0, f.with.rgba[at + c] - f.without.rgba[at + c]);
      sum += added * Eigen::Vector2d(x + 0.5, y + 0.5);
      weight += added;
    }
  if (weight <= 0.0) return std::nullopt;
  return sum / weight;
}

TEST(StarField, BrightStarsSitAtTheirDirectionsPixel) {
  auto context = make_gl_context(GlBackend::osmesa, width, height);
  for (const auto& [name, star, aside] :
       {std::tuple{"Sirius", kSirius, Vec3(0, 0, 1)}, std::tuple{"Polaris", kPolaris, Vec3(1, 0, 0)}}) {
    const SkyFrame f = sky_towards(*context, star, aside);
    ASSERT_TRUE(f.pixel) << name;
    const Eigen::Vector2d expected(f.pixel->x(), f.pixel->y());
    ASSERT_TRUE(expected.x() > 10 && expected.y() > 10 && expected.x() < width - 10 && expected.y() < height - 10)
        << name << " at " << expected.transpose();
    const auto centroid = added_light_centroid(f, expected);
    ASSERT_TRUE(centroid) << name << ": no light added near " << expected.transpose();
    EXPECT_LT((*centroid - expected).norm(), 1.0) << name << ": centroid " << centroid->transpose();
    // The check is live: against a direction 1 degree away it fails.
    ASSERT_TRUE(f.off_pixel) << name;
    EXPECT_GT((*centroid - Eigen::Vector2d(f.off_pixel->x(), f.off_pixel->y())).norm(), 1.0) << name;
  }
}

}  // namespace
}  // namespace ff::render::test

// The orbit rings of the 3D view: each ring point is on the two-body ellipse of the state (the sum
// of its distances to the two foci is 2a), the ring starts at the satellite, and neighbouring
// points stay under 2 degrees of arc apart up to e = 0.9 (the variant that must fail: every other
// point dropped). In the renderer, "on" draws them and "off" does not, and "automatic" follows the
// simulated time a frame spans: like "off" for a twentieth of an orbit or less, like "on" above.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/orbit_ring.hpp"
#include "render/orbit_trail.hpp"
#include "sim/kepler.hpp"
#include "support/render_support.hpp"

namespace ff::render::test {
namespace {

double max_neighbour_arc_deg(const std::vector<Vec3>& ring) {
  double worst = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i)
    worst = std::max(worst, arc_between_rad(ring[i], ring[(i + 1) % ring.size()]) / units::deg);
  return worst;
}

TEST(OrbitRing, PointsLieOnTheOsculatingEllipseFromTheSatelliteOn) {
  for (const double e : {0.0, 0.01, 0.3, 0.9}) {
    const KeplerElements el{units::km_to_re(7000.0), e, 50.0 * units::deg, 0.4, 1.1, 2.0};
    const CartesianState c = elements_to_state(el);
    const std::vector<Vec3> ring = osculating_ring(c.r, c.v);
    ASSERT_GE(ring.size(), 190u) << e;
    EXPECT_LT((ring.front() - c.r).norm(), 1e-12) << e;
    const Vec3 h = c.r.cross(c.v).normalized();
    const Vec3 e_vec = c.v.cross(c.r.cross(c.v)) - c.r.normalized();
    const Vec3 other_focus = -2.0 * el.a * e_vec;
    double worst = 0.0, off_plane = 0.0;
    for (const Vec3& p : ring) {
      worst = std::max(worst, std::abs(p.norm() + (p - other_focus).norm() - 2.0 * el.a));
      off_plane = std::max(off_plane, std::abs(p.dot(h)));
    }
    EXPECT_LT(worst, 1e-12) << e;  // R_E: the rounding of a few operations on numbers near 1
    EXPECT_LT(off_plane, 1e-12) << e;
    EXPECT_LT(max_neighbour_arc_deg(ring), kTrailMaxArcDeg) << e;
  }
}

TEST(OrbitRing, HalfThePointsLeaveGapsOverTwoDegrees) {
  const CartesianState c = elements_to_state({units::km_to_re(7000.0), 0.3, 0.5, 0.0, 0.0, 0.0});
  const std::vector<Vec3> ring = osculating_ring(c.r, c.v);
  std::vector<Vec3> half;
  for (std::size_t i = 0; i < ring.size(); i += 2) half.push_back(ring[i]);
  EXPECT_GT(max_neighbour_arc_deg(half), kTrailMaxArcDeg);
}

TEST(OrbitRing, NoRingOffAnEllipse) {
  EXPECT_TRUE(osculating_ring(Vec3(1.1, 0, 0), Vec3(0, 1.5, 0)).empty());  // hyperbolic: v^2 > 2 / r
  EXPECT_TRUE(osculating_ring(Vec3(1.1, 0, 0), Vec3(0.3, 0, 0)).empty());  // radial: r x v = 0
}

TEST(OrbitRing, OpacityRisesOverTheTailOnly) {
  EXPECT_FLOAT_EQ(ring_opacity(0.0, 0.2f, 0.8f), 0.2f);
  EXPECT_FLOAT_EQ(ring_opacity(0.69, 0.2f, 0.8f), 0.2f);
  EXPECT_GT(ring_opacity(0.9, 0.2f, 0.8f), ring_opacity(0.8, 0.2f, 0.8f));
  EXPECT_FLOAT_EQ(ring_opacity(1.0, 0.2f, 0.8f), 0.8f);
}

class OrbitRingsInTheFrame : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = make_gl_context(GlBackend::osmesa, 480, 270).release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  // The Earth camera after the snapshots of the last span_tu before t = 20 tu.
  static RgbaImage frame(OrbitRings rings, double span_tu) {
    RenderSettings s;
    s.width_px = 480;
    s.height_px = 270;
    s.camera_target = CameraTarget::earth;
    s.orbit_rings = rings;
    FrameRenderer renderer(*context_, s, default_render_assets());
    for (const Snapshot& snapshot : formation_history(20.0, span_tu, 40)) renderer.push(snapshot);
    return render(renderer);
  }
  static GlContext* context_;
};
GlContext* OrbitRingsInTheFrame::context_ = nullptr;

TEST_F(OrbitRingsInTheFrame, AutomaticFollowsTheTimeAFrameSpans) {
  // A 7000 km orbit is 7.27 tu: 0.2 tu is under a twentieth of it, 2 tu over.
  const RgbaImage on = frame(OrbitRings::on, 2.0), off = frame(OrbitRings::off, 2.0);
  EXPECT_GT(worst_tile_rms(on, off), 6.0);  // the rings are there to see
  EXPECT_EQ(frame(OrbitRings::automatic, 2.0).rgba, on.rgba);
  EXPECT_EQ(frame(OrbitRings::automatic, 0.2).rgba, frame(OrbitRings::off, 0.2).rgba);
}

}  // namespace
}  // namespace ff::render::test

// The 3D trails are paths, never chords: fed at the cadence and times the render, replay and live
// producers use (trail_snapshots_per_frame, trail_snapshot_time), a trail's neighbouring vertices stay under 2 degrees
// of orbital arc apart at time scales from 1x to 1e7x (30 frames a second), on a near-circular
// orbit and on an eccentric one, for the default trail and a long one; the vertex count stays
// bounded; and the Hermite curve drawn between two vertices stays on the orbit. The variant that
// must fail: the old cadence of 64 states a revolution leaves vertices 5.6 degrees apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/frames/render_pipeline.hpp"
#include "render/orbit_trail.hpp"
#include "sim/units.hpp"
#include "support/integrator_test_support.hpp"

namespace ff {
namespace {

constexpr double kFps = 30.0;

struct Orbit {
  const char* name;
  KeplerElements elements;
};

const Orbit kOrbits[] = {
    {"near-circular 7000 km", {units::km_to_re(7000.0), 0.01, 30.0 * units::deg, 0.3, 0.2, 0.0}},
    {"eccentric 9000 km, e = 0.3", {units::km_to_re(9000.0), 0.3, 60.0 * units::deg, 0.1, 1.0, 0.0}},
};

struct TrailShape {
  double max_arc_deg = 0.0;
  std::size_t vertices = 0;
};

// The trail at the third frame of `time_scale`, fed as the producers feed it: each frame's state,
// then per_frame - 1 states towards the next frame at trail_snapshot_time (spread over the whole
// frame, or over the last trail_tu before the next one where frames are further apart).
TrailShape trail_after(const KeplerElements& el, double time_scale, double trail_tu, long long per_frame) {
  const double frame_tu = time_scale / kFps / units::time_unit_s;
  render::OrbitTrail trail(trail_tu);
  const auto push = [&](double t) {
    const CartesianState s = test::kepler_after(el, t);
    trail.push(t, s.r, s.v);
  };
  for (int q = 0; q < 2; ++q) {
    const double t0 = q * frame_tu;
    push(t0);
    for (long long i = 1; i < per_frame; ++i) push(trail_snapshot_time(t0, frame_tu, i, per_frame, trail_tu));
  }
  push(2.0 * frame_tu);
  TrailShape shape;
  const auto& v = trail.vertices();
  shape.vertices = v.size();
  for (std::size_t i = 1; i < v.size(); ++i)
    shape.max_arc_deg = std::max(shape.max_arc_deg, render::arc_between_rad(v[i - 1].r, v[i].r) / units::deg);
  return shape;
}

long long producer_cadence(const KeplerElements& el, double time_scale, double trail_tu) {
  const FormationState initial = test::state_from_elements({el});
  return trail_snapshots_per_frame(initial, time_scale / kFps / units::time_unit_s, trail_tu);
}

TEST(TrailGeometry, NeighbouringVerticesStayUnderTwoDegreesAtEveryTimeScale) {
  for (const Orbit& orbit : kOrbits) {
    for (const double scale : {1.0, 1e3, 1e5, 1e7}) {
      for (const double trail_tu : {7.3, 60.0}) {
        const TrailShape shape =
            trail_after(orbit.elements, scale, trail_tu, producer_cadence(orbit.elements, scale, trail_tu));
        EXPECT_LT(shape.max_arc_deg, render::kTrailMaxArcDeg) << orbit.name << ", " << scale << "x, " << trail_tu;
        // Bounded: 360 degrees an orbit at no less than about 0.9 degree a vertex.
        const double orbits = trail_tu / test::period_tu(orbit.elements.a);
        EXPECT_LE(shape.vertices, static_cast<std::size_t>(std::ceil(orbits * 420.0)) + 4)
            << orbit.name << ", " << scale << "x, " << trail_tu;
        EXPECT_GE(shape.vertices, 2u);
      }
    }
  }
}

TEST(TrailGeometry, TheOldCadenceLeavesChords) {
  // 64 states a revolution, as the producers used to take: the check above must see it.
  const KeplerElements& el = kOrbits[0].elements;
  const double scale = 1e5, trail_tu = 7.3;
  const double covered_tu = std::min(scale / kFps / units::time_unit_s, trail_tu);
  const auto per_frame = static_cast<long long>(std::ceil(covered_tu / (test::period_tu(el.a) / 64.0)));
  EXPECT_GT(trail_after(el, scale, trail_tu, per_frame).max_arc_deg, render::kTrailMaxArcDeg);
}

TEST(TrailGeometry, SnapshotsCoverTheWholeFrameOrTheTrailBeforeTheNext) {
  // Frames 2 tu apart with a 7.3 tu trail: evenly between them, as before the trail window.
  for (long long i = 1; i < 8; ++i) EXPECT_EQ(trail_snapshot_time(10.0, 2.0, i, 8, 7.3), 10.0 + i * (2.0 / 8));
  // 400 tu apart: the 8 states end one step before the next frame and reach 7.3 tu back.
  EXPECT_DOUBLE_EQ(trail_snapshot_time(10.0, 400.0, 7, 8, 7.3), 410.0 - 7.3 / 8);
  EXPECT_DOUBLE_EQ(trail_snapshot_time(10.0, 400.0, 1, 8, 7.3), 410.0 - 7 * 7.3 / 8);
  EXPECT_GT(trail_snapshot_time(10.0, 400.0, 1, 8, 7.3), 10.0);
}

TEST(TrailGeometry, TheCurveBetweenVerticesStaysOnTheOrbit) {
  // Cubic Hermite through positions and velocities 2 degrees apart: within 10 m of the Kepler
  // position at every quarter of the segment (the error is about r (arc)^4 / 384, under 1 m).
  const KeplerElements& el = kOrbits[1].elements;
  const double step_tu = test::period_tu(el.a) * 2.0 / 360.0 / 3.0;  // near perigee: faster than 2 deg / 1
  render::OrbitTrail trail(100.0, 1e-9);                             // every state a vertex
  for (int k = 0; k <= 4; ++k) {
    const CartesianState s = test::kepler_after(el, k * step_tu);
    trail.push(k * step_tu, s.r, s.v);
  }
  ASSERT_EQ(trail.vertices().size(), 5u);
  double worst_km = 0.0;
  for (std::size_t i = 0; i + 1 < trail.vertices().size(); ++i)
    for (const double s : {0.25, 0.5, 0.75}) {
      const Vec3 expected = test::kepler_after(el, trail.time_between(i, s)).r;
      worst_km = std::max(worst_km, units::re_to_km((trail.point_between(i, s) - expected).norm()));
    }
  EXPECT_LT(worst_km, 0.01);
}

TEST(TrailGeometry, ATimeGoingBackStartsAfresh) {
  render::OrbitTrail trail(10.0);
  const KeplerElements& el = kOrbits[0].elements;
  for (int k = 0; k < 100; ++k) {
    const CartesianState s = test::kepler_after(el, 0.05 * k);
    trail.push(0.05 * k, s.r, s.v);
  }
  EXPECT_GT(trail.vertices().size(), 2u);
  const CartesianState s = test::kepler_after(el, 1.0);
  trail.push(1.0, s.r, s.v);
  EXPECT_EQ(trail.vertices().size(), 1u);
}

}  // namespace
}  // namespace ff

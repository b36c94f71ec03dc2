#pragma once
// A satellite's recent path in the inertial frame, for the 3D view: a curve at every time scale,
// never a chord. Vertices are kept at most max_arc_rad of orbital arc apart (the angle the two
// positions make at the Earth's centre), whatever the time between them, so long as the states
// pushed are themselves that close (trail_snapshots_per_frame in app/frames makes them so); and
// each segment is drawn as the cubic Hermite curve through its two positions and velocities
// (point_between), which at 2 degrees of arc is within about a metre of the orbit. The count is
// bounded: vertices closer than the bound are merged into the newest, and at most max_vertices
// are kept (then the oldest go, shortening a very long trail).
#include <cstddef>
#include <deque>

#include "sim/vec3.hpp"

namespace ff::render {

inline constexpr double kTrailMaxArcDeg = 2.0;

class OrbitTrail {
 public:
  struct Vertex {
    double t_tu;
    Vec3 r;                        // R_E
    Vec3 v;                        // R_E / tu
    double earth_angle_rad = 0.0;  // the Earth's rotation angle at t_tu (for ground tracks)
  };

  // length_tu >= 0 (0 keeps only the newest state); 0 < max_arc_rad; max_vertices >= 2.
  explicit OrbitTrail(double length_tu, double max_arc_rad = 0.95 * kTrailMaxArcDeg * 3.14159265358979323846 / 180.0,
                      std::size_t max_vertices = 16384);

  // Adds the state at t_tu, with the Earth's rotation angle then. A time earlier than the newest
  // (a replay jumped back) starts afresh.
  void push(double t_tu, const Vec3& r, const Vec3& v, double earth_angle_rad = 0.0);
  void clear() { vertices_.clear(); }

  // Oldest first; the newest is always the latest push.
  const std::deque<Vertex>& vertices() const { return vertices_; }
  double length_tu() const { return length_tu_; }
  // 1 at the newest vertex's time, falling linearly to 0 at length_tu before it.
  double freshness(double t_tu) const;
  // The point at fraction s (0..1) of the segment from vertex i to vertex i + 1, and its time.
  Vec3 point_between(std::size_t i, double s) const;
  double time_between(std::size_t i, double s) const;
  // The Earth's angle there: linear in time, as the rotation is uniform (sim/ephemeris/earth_rotation.hpp).
  double earth_angle_between(std::size_t i, double s) const;

 private:
  double length_tu_;
  double max_arc_rad_;
  std::size_t max_vertices_;
  std::deque<Vertex> vertices_;
};

// The angle (rad) between two positions seen from the Earth's centre.
double arc_between_rad(const Vec3& a, const Vec3& b);

}  // namespace ff::render

#pragma once
// A satellite's osculating orbit as a closed ring, for the 3D view when a frame spans more than a
// small part of an orbit (there a trail alone is a blur of loops or a short arc): the two-body
// ellipse of its current state (mu = 1, R_E and tu), from the satellite forward once round, with
// an opacity that rises over the last part before the satellite, where it has just been.
#include <optional>
#include <vector>

#include "sim/vec3.hpp"

namespace ff::render {

// Positions round the osculating ellipse of (r, v) at equal steps of eccentric anomaly, the first
// at the satellite, as many as keep neighbours under 2 degrees of arc apart at perigee (the true
// anomaly turns sqrt((1 + e) / (1 - e)) times faster than the eccentric there): 190 for a circle,
// at most 4096. Empty when the state is not on an ellipse (e >= 1, or r x v = 0).
std::vector<Vec3> osculating_ring(const Vec3& r, const Vec3& v);

// The ellipse itself, for drawing it finer than osculating_ring where a segment is long on
// screen: point i of the ring is at(start_rad + 2 pi i / points), any eccentric anomaly between.
struct OsculatingEllipse {
  Vec3 p, q;  // perifocal axes: towards perigee, and 90 degrees on in the orbit's plane
  double a = 0.0, b = 0.0, e = 0.0;
  double start_rad = 0.0;  // the satellite's eccentric anomaly
  int points = 0;
  Vec3 at(double eccentric_anomaly_rad) const;
};
std::optional<OsculatingEllipse> osculating_ellipse(const Vec3& r, const Vec3& v);

// The ring's opacity at fraction f (0..1) of the way round from the satellite: `base` over most
// of it, rising to `peak` over the last `tail` of the orbit (just behind the satellite).
float ring_opacity(double f, float base, float peak, double tail = 0.3);

}  // namespace ff::render

#pragma once
// Ground tracks: the points under a satellite on the rotating Earth, where the 3D view shows them
// at the frame's time. The point under the satellite at time t (where the line from the Earth's
// centre to it meets the surface) is fixed to the Earth, so by the frame's time it has turned with
// the Earth through eta_now - eta(t) about inertial z (sim/ephemeris/earth_rotation.hpp: no
// precession, nutation or polar motion). The track of the last orbit of a low satellite therefore
// lies west of the one before by the angle the Earth turns in an orbit (about 23 degrees at 400 km).
#include "sim/vec3.hpp"

namespace ff::render {

// The point under the satellite at r (inertial, R_E), as it is at the frame's time: r's direction
// turned about z by earth_angle_now_rad - earth_angle_then_rad, at `radius` R_E from the centre.
Vec3 ground_track_point(const Vec3& r, double earth_angle_then_rad, double earth_angle_now_rad, double radius);

}  // namespace ff::render

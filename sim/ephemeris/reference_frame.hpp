#pragma once
// The frames that trajectory files name, and the rotations between them and the simulation's
// inertial frame.
//
// The simulation's inertial frame is GCRF-aligned: geocentric, with the axes of the GCRS. The Sun
// and the Moon come from ERFA in GCRS/BCRS axes (sim/ephemeris/ephemeris.hpp) and the Earth rotation angle
// that turns the gravity field (eraEra00) is measured in the GCRS, so those are the axes in which
// all forces are consistent; precession and nutation are not modelled, so nothing makes the axes
// "of date". An OEM of the simulation therefore says REF_FRAME = GCRF.
//
// EME2000 (mean equator and equinox of J2000.0) differs from the GCRS by the frame bias, a fixed
// rotation of about 23 mas (0.8 m at 7000 km): dcm_eme2000_gcrf from ERFA's eraBp00, whose bias
// angles are those of the IERS Conventions 2003 (dpsi = -41.775 mas, deps = -6.8192 mas,
// dra0 = -14.6 mas).
//
// The Earth-fixed frame is the model's own: the rotation by the angle eta(t) of
// sim/ephemeris/earth_rotation.hpp about the inertial z axis (no precession, nutation or polar motion).
// It is what the rotating gravity field of the simulation sees; against a true ITRF it differs
// by the ignored precession-nutation of the pole (of order 0.1 deg for epochs near 2015, some
// 10 km at orbital radius), and files say so in a comment.
#include "sim/ephemeris/earth_rotation.hpp"
#include "sim/vec3.hpp"

namespace ff {

// r_EME2000 = dcm_eme2000_gcrf() * r_GCRF.
const Mat3& dcm_eme2000_gcrf();

struct StateVector {
  Vec3 r;  // position, any length unit
  Vec3 v;  // velocity, the same length unit per time unit of `rate`
};

// The inertial state in the model's Earth-fixed frame at rotation angle eta_rad:
// r_F = Rz(eta)^T r,  v_F = Rz(eta)^T v - omega x r_F with omega = (0, 0, rate_per_time_unit)
// (rate 0 when the model's Earth does not rotate). rate in radians per time unit of v.
StateVector inertial_to_earth_fixed(const StateVector& inertial, double eta_rad, double rate_per_time_unit);
// The inverse of inertial_to_earth_fixed.
StateVector earth_fixed_to_inertial(const StateVector& fixed, double eta_rad, double rate_per_time_unit);

}  // namespace ff

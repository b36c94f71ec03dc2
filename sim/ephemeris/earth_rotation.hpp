#pragma once
// The angle eta of the Earth-fixed frame about the inertial z axis, for rotating gravity fields:
//   eta(t_tu) = eta0 + n_E t_tu,   n_E = units::earth_rotation_rad_tu,
// the paper's uniform rotation (longitude in the fixed frame psi = phi - n_E t - eta0).
// eta0 is the IAU 2000 Earth rotation angle (ERFA eraEra00) at the epoch, with UT1 approximated
// as TT - 69.184 s (TT - TAI = 32.184 s, TAI - UTC = 37 s, UT1 = UTC). The true TT - UT1 differs
// by a few seconds at most over 2000..2030 (about 1e-4 rad of Earth rotation): eta0 only sets the
// phase of the tesseral terms, which is arbitrary for this study, so no UT1 table is used.
// Precession, nutation and polar motion are ignored: the fixed frame turns about the inertial z axis.
// The rate is the paper's n_E = 7.292115e-5 rad/s; the IAU rate of the Earth rotation angle is
// 1.5e-12 rad/s faster, a drift of 5e-5 rad per year, immaterial here.
#include "sim/model_config.hpp"
#include "sim/units.hpp"

namespace ff {

// TT - UT1 assumed for the epoch, seconds (see above).
inline constexpr double tt_minus_ut1_s = 69.184;

// The Earth rotation angle (radians, in [0, 2 pi)) at the epoch, UT1 = TT - tt_minus_ut1_s.
double earth_rotation_angle_rad(const Epoch& epoch);

class EarthRotation {
 public:
  // rotating = false freezes the field at the epoch angle (eta = eta0 at all times).
  EarthRotation(const Epoch& epoch, bool rotating) : EarthRotation(earth_rotation_angle_rad(epoch), rotating) {}
  // With an explicit epoch angle eta0_rad (any real value).
  EarthRotation(double eta0_rad, bool rotating) : eta0_rad_(eta0_rad), rotating_(rotating) {}

  // eta at t_tu time units after the epoch, radians (not reduced to [0, 2 pi): the caller's
  // cos/sin handle any range; after 1e5 tu eta is ~6e3 rad, whose rounding is ~1e-12 rad).
  double angle_rad(double t_tu) const {
    return rotating_ ? eta0_rad_ + units::earth_rotation_rad_tu * t_tu : eta0_rad_;
  }
  double eta0_rad() const { return eta0_rad_; }
  bool rotating() const { return rotating_; }

 private:
  double eta0_rad_;
  bool rotating_;
};

}  // namespace ff

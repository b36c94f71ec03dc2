// The Earth-fixed frame angle: ERFA's Earth rotation angle at the epoch (UT1 = TT - 69.184 s),
// advancing at the paper's n_E, or frozen.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/ephemeris/earth_rotation.hpp"
#include "sim/units.hpp"

namespace {

// IERS Conventions (2010) eq. 5.15: ERA = 2 pi (0.7790572732640 + 1.00273781191135448 Tu),
// Tu = JD(UT1) - 2451545.0 (days), evaluated in long double (64-bit mantissa) as an independent
// check. Tu is passed rather than the Julian date, whose ulp (2.6e-13 d) would be 1.6e-12 rad.
double era_reference(long double tu) {
  long double turns = 0.7790572732640L + 1.00273781191135448L * tu;
  turns -= std::floor(turns);
  return static_cast<double>(2.0L * 3.14159265358979323846264338327950288L * turns);
}

// The check shared with the deliberately failing test. The UT1 date handed to ERFA is a double
// near 5478.5 d (ulp 9.1e-13 d = 5.7e-12 rad of rotation), so the two agree to ~1e-11 rad; that
// is far below any wiring error (1 s of UT1 is 7.3e-5 rad).
bool same_angle(double a_rad, double b_rad) {
  return std::abs(std::remainder(a_rad - b_rad, ff::units::two_pi)) <= 1e-11;
}

TEST(EarthRotation, EpochAngleAtJ2000) {
  // At JD(UT1) 2451545.0 the angle is 2 pi 0.7790572732640; TT is then 69.184 s later.
  const ff::Epoch epoch{2451545.0, ff::tt_minus_ut1_s / ff::units::seconds_per_day};
  EXPECT_TRUE(same_angle(ff::earth_rotation_angle_rad(epoch), ff::units::two_pi * 0.7790572732640));
}

TEST(EarthRotation, EpochAngleAtTheDefaultEpoch) {
  const ff::Epoch epoch{};  // 2015-01-01T00:00:00 TT
  const long double tu = (static_cast<long double>(epoch.jd1_tt) - 2451545.0L) +
                         static_cast<long double>(epoch.jd2_tt) -
                         static_cast<long double>(ff::tt_minus_ut1_s) / 86400.0L;
  const double eta0 = ff::earth_rotation_angle_rad(epoch);
  std::printf("eta0 at 2015-01-01T00:00:00 TT: %.15f rad\n", eta0);
  EXPECT_TRUE(same_angle(eta0, era_reference(tu)));
  EXPECT_GE(eta0, 0.0);
  EXPECT_LT(eta0, ff::units::two_pi);
}

TEST(EarthRotation, AngleCheckRejectsUt1EqualToTt) {
  // Deliberately failing input: forgetting the TT - UT1 offset moves the angle by 5e-3 rad.
  const ff::Epoch epoch{};
  EXPECT_FALSE(same_angle(
      ff::earth_rotation_angle_rad(epoch),
      era_reference((static_cast<long double>(epoch.jd1_tt) - 2451545.0L) + static_cast<long double>(epoch.jd2_tt))));
}

TEST(EarthRotation, RotatesAtTheEarthRateOrStaysFrozen) {
  const ff::EarthRotation rotating(0.25, true);
  const ff::EarthRotation frozen(0.25, false);
  for (double t : {0.0, 1.0, 107.0, 1e5}) {
    // eta0 + n_E t is one multiplication and one addition: exact to half an ulp of eta.
    EXPECT_EQ(rotating.angle_rad(t), 0.25 + ff::units::earth_rotation_rad_tu * t);
    EXPECT_EQ(frozen.angle_rad(t), 0.25);
  }
  // One sidereal day (86164.1 s) is one turn.
  EXPECT_NEAR(rotating.angle_rad(86164.0905 / ff::units::time_unit_s) - 0.25, ff::units::two_pi, 1e-6);
}

}  // namespace

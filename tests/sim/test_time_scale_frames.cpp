// sim/time_scale and sim/reference_frame against independent references: the leap seconds of
// IERS Bulletin C (TAI - UTC = 35 s from 2012-07-01, 36 s from 2015-07-01, 37 s from 2017-01-01),
// the definitions TT = TAI + 32.184 s and GPS = TAI - 19 s, the IERS Conventions 2003 frame-bias
// angles, and the kinematics of a rotating frame.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/ephemeris/epoch.hpp"
#include "sim/ephemeris/reference_frame.hpp"
#include "sim/ephemeris/time_scale.hpp"

namespace ff {
namespace {

double seconds_between(const Epoch& a, const Epoch& b) { return days_between(a, b) * 86400.0; }

// Epochs agree to 1 us (the resolution of the two-part Julian dates is ~10 ps; 1 us leaves room
// for ERFA's day-fraction arithmetic while being far below a leap second).
constexpr double kToleranceS = 1e-6;

TEST(TimeScale, UtcFollowsTheLeapSecondsOfBulletinC) {
  const Epoch tt = parse_epoch("2015-01-01T00:00:00");
  // 2015-01-01: TAI - UTC = 35 s, so UTC = TT - 67.184 s.
  EXPECT_NEAR(seconds_between(tt_from_calendar(TimeScale::utc, 2014, 12, 31, 23, 58, 52.816), tt), 0.0, kToleranceS);
  EXPECT_EQ(format_epoch_in(TimeScale::utc, tt, 3), "2014-12-31T23:58:52.816");
  // 2017-06-01: 37 s.
  const Epoch later = parse_epoch("2017-06-01T00:01:09.184");
  EXPECT_EQ(format_epoch_in(TimeScale::utc, later, 3), "2017-06-01T00:00:00.000");
  // The leap second at the end of 2016 exists in UTC and lasts one second.
  const Epoch leap = tt_from_calendar(TimeScale::utc, 2016, 12, 31, 23, 59, 60.0);
  const Epoch after = tt_from_calendar(TimeScale::utc, 2017, 1, 1, 0, 0, 0.0);
  EXPECT_NEAR(seconds_between(leap, after), 1.0, kToleranceS);
  EXPECT_EQ(format_epoch_in(TimeScale::utc, leap, 1), "2016-12-31T23:59:60.0");
  EXPECT_THROW(tt_from_calendar(TimeScale::utc, 2016, 12, 30, 23, 59, 60.0), std::invalid_argument);
  EXPECT_THROW(tt_from_calendar(TimeScale::tt, 2016, 12, 31, 23, 59, 60.0), std::invalid_argument);
}

TEST(TimeScale, UniformScalesAreFixedOffsetsFromTt) {
  const Epoch tt = parse_epoch("2020-03-04T05:06:07.5");
  EXPECT_NEAR(seconds_between(tt_from_calendar(TimeScale::tai, 2020, 3, 4, 5, 5, 35.316), tt), 0.0, kToleranceS);
  EXPECT_NEAR(seconds_between(tt_from_calendar(TimeScale::gps, 2020, 3, 4, 5, 5, 16.316), tt), 0.0, kToleranceS);
  EXPECT_NEAR(seconds_between(tt_from_calendar(TimeScale::tdb, 2020, 3, 4, 5, 6, 7.5), tt), 0.0, kToleranceS);
  EXPECT_EQ(format_epoch_in(TimeScale::gps, tt, 3), "2020-03-04T05:05:16.316");
}

TEST(TimeScale, DesignedToFailAWrongLeapSecondCountIsSeen) {
  // 36 s instead of 35 at 2015-01-01 (a perturbed reference): the check above must not pass it.
  const Epoch tt = parse_epoch("2015-01-01T00:00:00");
  EXPECT_GT(std::abs(seconds_between(tt_from_calendar(TimeScale::utc, 2014, 12, 31, 23, 58, 51.816), tt)), 0.5);
}

// The frame bias from its three angles (IERS Conventions 2003, ch. 5: xi0 = dpsi_bias sin(eps0)
// with dpsi_bias = -41.775 mas, eta0 = -6.8192 mas, da0 = -14.6 mas; eps0 = 84381.448 arcsec, the
// J2000 obliquity of Lieske et al. 1977 that the bias angles are defined with),
// built as R1(-eta0) R2(xi0) R3(da0) from elementary frame rotations.
Mat3 frame_bias(double da0_mas) {
  const double mas = M_PI / 180.0 / 3600.0 / 1000.0;
  const double eps0 = 84381.448 / 3600.0 * M_PI / 180.0;
  const double xi0 = -41.775 * std::sin(eps0) * mas;
  const double eta0 = -6.8192 * mas;
  const double da0 = da0_mas * mas;
  const auto r1 = [](double a) {
    Mat3 m;
    m << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a);
    return m;
  };
  const auto r2 = [](double a) {
    Mat3 m;
    m << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a);
    return m;
  };
  const auto r3 = [](double a) {
    Mat3 m;
    m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1;
    return m;
  };
  return r1(-eta0) * r2(xi0) * r3(da0);
}

TEST(ReferenceFrame, FrameBiasMatchesTheIersAngles) {
  // Elementwise agreement to 1e-15 (rounding of products of numbers near 1; the angles are 1e-7).
  EXPECT_LE((dcm_eme2000_gcrf() - frame_bias(-14.6)).cwiseAbs().maxCoeff(), 1e-15);
  // Designed to fail: without the right-ascension offset the matrices differ by 7e-8.
  EXPECT_GT((dcm_eme2000_gcrf() - frame_bias(0.0)).cwiseAbs().maxCoeff(), 1e-8);
  // 0.8 m at 7000 km: the size the docs state.
  EXPECT_NEAR((dcm_eme2000_gcrf() * Vec3(7000, 0, 0) - Vec3(7000, 0, 0)).norm() * 1000.0, 0.8, 0.2);
}

TEST(ReferenceFrame, EarthFixedKinematics) {
  const double rate = 7.292115e-5;  // rad/s
  // A point fixed on the rotating Earth moves inertially with omega x r.
  const StateVector fixed{Vec3(6378.137, 0, 100), Vec3::Zero()};
  const StateVector inertial = earth_fixed_to_inertial(fixed, 0.7, rate);
  EXPECT_NEAR(inertial.r.norm(), fixed.r.norm(), 1e-9);
  EXPECT_NEAR((inertial.v - Vec3(0, 0, rate).cross(inertial.r)).norm(), 0.0, 1e-12);
  // At angle eta the fixed x axis points to inertial (cos eta, sin eta, 0).
  EXPECT_NEAR((inertial.r.normalized() - Vec3(std::cos(0.7), std::sin(0.7), 0) * 6378.137 / fixed.r.norm() -
               Vec3(0, 0, 100 / fixed.r.norm()))
                  .norm(),
              0.0, 1e-12);
  // And back.
  const StateVector again = inertial_to_earth_fixed(inertial, 0.7, rate);
  EXPECT_LE((again.r - fixed.r).norm(), 1e-9);
  EXPECT_LE(again.v.norm(), 1e-12);
}

}  // namespace
}  // namespace ff

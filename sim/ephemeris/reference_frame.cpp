#include "sim/ephemeris/reference_frame.hpp"

#include <erfa.h>

#include <cmath>

#include "sim/det_math.hpp"

namespace ff {

const Mat3& dcm_eme2000_gcrf() {
  static const Mat3 dcm = [] {
    // eraBp00's rb is the frame bias matrix (GCRS to mean J2000); it does not depend on the date.
    double rb[3][3], rp[3][3], rbp[3][3];
    eraBp00(2451545.0, 0.0, rb, rp, rbp);
    Mat3 m;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m(i, j) = rb[i][j];
    return m;
  }();
  return dcm;
}

namespace {

// Rz(eta)^T: inertial components to components along axes turned by eta about z.
Vec3 to_turned(const Vec3& x, double c, double s) { return {c * x.x() + s * x.y(), -s * x.x() + c * x.y(), x.z()}; }
Vec3 from_turned(const Vec3& x, double c, double s) { return {c * x.x() - s * x.y(), s * x.x() + c * x.y(), x.z()}; }

}  // namespace

StateVector inertial_to_earth_fixed(const StateVector& inertial, double eta_rad, double rate_per_time_unit) {
  const double c = det::cos(eta_rad);
  const double s = det::sin(eta_rad);
  StateVector fixed;
  fixed.r = to_turned(inertial.r, c, s);
  const Vec3 v_turned = to_turned(inertial.v, c, s);
  // omega x r = rate (-y, x, 0)
  fixed.v = v_turned - Vec3(-rate_per_time_unit * fixed.r.y(), rate_per_time_unit * fixed.r.x(), 0.0);
  return fixed;
}

StateVector earth_fixed_to_inertial(const StateVector& fixed, double eta_rad, double rate_per_time_unit) {
  const double c = det::cos(eta_rad);
  const double s = det::sin(eta_rad);
  const Vec3 v_turned = fixed.v + Vec3(-rate_per_time_unit * fixed.r.y(), rate_per_time_unit * fixed.r.x(), 0.0);
  return StateVector{from_turned(fixed.r, c, s), from_turned(v_turned, c, s)};
}

}  // namespace ff

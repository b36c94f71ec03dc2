#include "sim/gravity/third_body.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/units.hpp"

namespace ff {

Vec3 tidal_acceleration(const Vec3& r, const Vec3& r_b, double gm_b) {
  const double rb2 = r_b.squaredNorm();
  // q = (|r|^2 - 2 r.r_b)/|r_b|^2, small (|q| <~ 2|r|/|r_b|); its two terms are formed
  // separately so that q keeps full relative precision unless they cancel, and then its
  // absolute error (~eps |r|/|r_b|) is harmless.
  const double q = (r.squaredNorm() - 2.0 * r.dot(r_b)) / rb2;
  const double s = std::sqrt(1.0 + q);
  const double one_plus_q_3_2 = (1.0 + q) * s;
  const double f = q * (3.0 + q * (3.0 + q)) / (1.0 + one_plus_q_3_2);  // (1 + q)^(3/2) - 1
  const double d3 = rb2 * std::sqrt(rb2) * one_plus_q_3_2;              // |r_b - r|^3
  return (-gm_b / d3) * (r + f * r_b);
}

ThirdBodyGravity::ThirdBodyGravity(ThirdBodySet bodies, const Epoch& epoch) {
  if (!bodies.sun && !bodies.moon) throw std::invalid_argument("ThirdBodyGravity: no body selected (sun, moon)");
  if (bodies.sun) sun_.emplace(Body::sun, epoch);
  if (bodies.moon) moon_.emplace(Body::moon, epoch);
}

std::string_view ThirdBodyGravity::name() const {
  if (sun_ && moon_) return "sun_moon";
  return sun_ ? "sun" : "moon";
}

std::string ThirdBodyGravity::description() const {
  std::string text = sun_ && moon_ ? "Sun and Moon" : (sun_ ? "Sun" : "Moon");
  text +=
      " point-mass tides (direct minus indirect term, cancellation-free f(q) form) at the "
      "eraEpv00/eraMoon98 series' positions via Chebyshev pieces; relative error ~3 dr/r of the "
      "ephemeris: <2e-7 Sun, <3e-4 Moon";
  return text;
}

void ThirdBodyGravity::add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const {
  if (sun_) {
    const Vec3 r_sun = sun_->position(t_tu);
    for (std::size_t k = 0; k < r.size(); ++k) a_tu2[k] += tidal_acceleration(r[k], r_sun, units::gm_sun);
  }
  if (moon_) {
    const Vec3 r_moon = moon_->position(t_tu);
    for (std::size_t k = 0; k < r.size(); ++k) a_tu2[k] += tidal_acceleration(r[k], r_moon, units::gm_moon);
  }
}

}  // namespace ff

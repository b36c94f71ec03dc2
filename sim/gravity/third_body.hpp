#pragma once
// Gravity of the Sun and the Moon on a satellite, relative to the (accelerated) Earth.
#include <optional>

#include "sim/ephemeris/ephemeris.hpp"
#include "sim/force_model.hpp"
#include "sim/model_config.hpp"

namespace ff {

// The tidal (direct minus indirect) acceleration of a body of gravitational parameter gm_b
// (GM_E units) at geocentric position r_b on a point at geocentric position r (R_E):
//   a = gm_b ((r_b - r)/|r_b - r|^3 - r_b/|r_b|^3),
// the gradient of the tidal potential gm_b (1/|r_b - r| - r.r_b/|r_b|^3).
// The two terms nearly cancel (by |r|/|r_b| ~ 5e-5 for the Sun), so the difference is
// formed without subtracting them, in the manner of Battin's f(q) for Encke's method
// (An Introduction to the Mathematics and Methods of Astrodynamics, 1999, ch. 8):
// with d = r_b - r and q = r.(r - 2 r_b)/|r_b|^2, |d|^2 = |r_b|^2 (1 + q) and
//   a = -(gm_b/|d|^3) (r + F(q) r_b),  F(q) = (1 + q)^(3/2) - 1 = q (3 + 3q + q^2)/(1 + (1 + q)^(3/2)),
// which is accurate to a few ulps of |a|: measured <= 1.3e-15 relative against 113-bit
// arithmetic (tests/sim/test_third_body.cpp), where the naive form loses log10(|r_b|/|r|)
// digits (7e-12 relative for the Sun, 2e-14 for the Moon). Exactly zero at r = 0.
// Requires r != r_b. Cost ~30 ns.
Vec3 tidal_acceleration(const Vec3& r, const Vec3& r_b, double gm_b);

struct ThirdBodySet {
  bool sun = false;
  bool moon = false;
};

// Sun and/or Moon as third bodies (point masses, GM from units.hpp), at geocentric positions
// from ChebyshevEphemeris (the series of eraEpv00 / eraMoon98, ephemeris.hpp) at the epoch + t_tu.
// Accuracy: the arithmetic is exact to a few ulps; the error is that of the ephemeris, which
// enters the tidal acceleration as ~3 |dr_b|/|r_b| relative: at most ~2e-7 for the Sun
// (11.2 km at 1 AU) and ~3e-4 for the Moon (31.7 km at 363000 km), worst cases over
// 1900-2100 and 1950-2100. Neglected: the bodies' own oblateness, relativistic terms, and
// the planets (the largest, Venus near inferior conjunction, is ~5e-5 of the lunar tide).
// Not safe for concurrent calls on one object (the ephemeris cache is mutable).
class ThirdBodyGravity final : public ForceModel {
 public:
  // Throws std::invalid_argument if no body is selected, or if the epoch (TT) is outside
  // 1900-2100 (ChebyshevEphemeris).
  ThirdBodyGravity(ThirdBodySet bodies, const Epoch& epoch);

  std::string_view name() const override;
  std::string description() const override;
  void add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const override;

  // The ephemerides used (empty for a body not selected), for diagnostics and rendering.
  const std::optional<ChebyshevEphemeris>& sun() const { return sun_; }
  const std::optional<ChebyshevEphemeris>& moon() const { return moon_; }

 private:
  std::optional<ChebyshevEphemeris> sun_;
  std::optional<ChebyshevEphemeris> moon_;
};

}  // namespace ff

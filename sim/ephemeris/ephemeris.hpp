#pragma once
// Geocentric positions of the Sun and the Moon in the inertial frame of the simulation:
// GCRS axes (the J2000.0 mean equator and equinox to within 23 mas), origin at the Earth's
// centre, lengths in R_E (units.hpp).
//
// Sources (solar_system_series.hpp, evaluated with det_math.hpp so that the bits depend only
// on the date, not on the CPU's libm variant; ERFA is the test oracle):
// - Moon: Meeus's full lunar series (Astronomical Algorithms, 2nd ed., ch. 47), the algorithm
//   of ERFA's eraMoon98, rotated to the GCRS. ERFA documents, against ELP/MPP02 over
//   1950-2100, RMS errors of 2.9 arcsec and 6.1 km, worst case 18.3 arcsec and 31.7 km.
// - Sun: minus the heliocentric position of the Earth from the 1083 largest terms of eraEpv00's
//   series (a simplified VSOP2000). ERFA documents, against JPL DE405 over 1900-2100,
//   heliocentric position errors of 3.7 km RMS and 11.2 km worst case for the full series; the
//   terms left out add at most 8.3 km (measured against eraEpv00). The BCRS axes of the series
//   serve as GCRS axes: the two differ by relativistic terms of order 1e-8 (a fraction of a
//   kilometre at 1 AU). The series takes TDB; we pass TT, which differs by under 1.7 ms
//   (5 cm of Sun-Earth motion).
// The position is geometric (no light time, no aberration): it is where the body is at that
// instant, which is what a Newtonian third-body acceleration needs.
#include <array>
#include <cstdint>
#include <limits>
#include <string>

#include "sim/model_config.hpp"
#include "sim/vec3.hpp"

namespace ff {

enum class Body { sun, moon };

// The dates for which ERFA documents the Sun (eraEpv00) and Moon (eraMoon98) series evaluated here: the years
// 1900 to 2100 TT, from 1900-01-01T00:00:00 up to 2101-01-01T00:00:00 (excluded). The epoch of
// every run and, with the Sun or the Moon on, its end must lie in it (the scenario checks and
// ChebyshevEphemeris both ask these functions, so the range is stated here only).
inline constexpr int kEphemerisFirstYear = 1900;
inline constexpr int kEphemerisLastYear = 2100;
bool within_ephemeris_range(const Epoch& date_tt);
// "1900-01-01 to 2100-12-31 TT", for messages.
std::string ephemeris_range_text();

// Direct evaluation of the series at the TT date `date_tt` (valid 1900-2100 with the accuracies
// above; outside it they degrade).
Vec3 geocentric_position(Body body, const Epoch& date_tt);

// A piecewise Chebyshev interpolant of geocentric_position as a function of t_tu since
// an epoch, for force evaluations (the Sun's eraEpv00 costs several 36x36 field evaluations).
//
// Time is cut into pieces [k h, (k+1) h) counted from the epoch; piece k is the Chebyshev
// series of degree n - 1 through the series' positions at the n Chebyshev nodes of its interval:
//   Sun:  h = 2 days, n = 10;   Moon: h = 1 day, n = 12.
// Interpolation error against direct evaluations, measured at 3018 random and piece-boundary
// times over 3 years (tests/sim/test_ephemeris.cpp, which asserts 2e-5 km and 1e-6 km):
// max 7.0e-6 km for the Sun and 2.6e-7 km for the Moon. That is the rounding noise of the
// series themselves (their large angle arguments; ERFA's functions show the same, ~4e-6 km and
// ~2e-7 km in third differences at 1 s spacing); the truncation error of these pieces is far
// smaller (with two coefficients fewer the error is still at the noise level). It is ~1e-6 of
// the series' documented accuracy, so the interpolant is as good as the series.
// Cost per call: ~30 ns when the piece is cached (against ~46 us and ~8 us for direct calls).
//
// Cache: piece k lives in slot k mod 8 of a fixed array, so the last 8 consecutive pieces
// are always at hand (an integrator that goes back a step never rebuilds). A piece is built
// when first needed from its index alone (its nodes are fixed by k, h and the epoch), so a
// value depends only on t and never on the order of evaluation: runs are bitwise
// deterministic. Nothing is allocated on the heap, not even when a piece is built
// (10 or 12 series evaluations: ~1.5 ms for the Sun, ~0.1 ms for the Moon).
// Not safe for concurrent use of one object (the cache is mutable); give each simulation
// thread its own.
class ChebyshevEphemeris {
 public:
  static constexpr int max_coefficients = 12;
  static constexpr int slot_count = 8;

  // Throws std::invalid_argument unless within_ephemeris_range(epoch).
  ChebyshevEphemeris(Body body, const Epoch& epoch);

  // Geocentric position (R_E, GCRS axes) at t_tu time units after the epoch. Any finite
  // t_tu works; the accuracy is that of the series at the date epoch + t_tu. For non-finite t_tu,
  // or |t_tu| beyond 2^31 pieces, returns NaN components.
  Vec3 position(double t_tu) const;

  Body body() const { return body_; }
  const Epoch& epoch() const { return epoch_; }
  double piece_tu() const { return piece_tu_; }
  int coefficient_count() const { return coefficient_count_; }
  // Number of pieces built so far (a diagnostic of the cache).
  std::int64_t pieces_built() const { return pieces_built_; }

 private:
  static constexpr std::int64_t empty = std::numeric_limits<std::int64_t>::min();
  struct Piece {
    std::int64_t index = empty;
    // coefficients[axis][m] of T_m(x); coefficient 0 is stored halved.
    std::array<std::array<double, max_coefficients>, 3> coefficients{};
  };

  void build(Piece& piece, std::int64_t index) const;

  Body body_;
  Epoch epoch_;
  double piece_tu_;
  int coefficient_count_;
  // cos_table_[m][j] = cos(pi m (j + 1/2) / n): the fitting matrix.
  std::array<std::array<double, max_coefficients>, max_coefficients> cos_table_{};
  mutable std::array<Piece, slot_count> pieces_{};
  mutable std::int64_t pieces_built_ = 0;
};

}  // namespace ff

// Sun and Moon positions (sim/ephemeris/ephemeris.hpp, sim/ephemeris/solar_system_series.hpp): the series against
// Meeus's worked examples and against ERFA (eraEpv00, eraMoon98: the oracle) over 1900-2100,
// the Chebyshev cache against direct evaluations of the series, and the cache's determinism.
#include "sim/ephemeris/ephemeris.hpp"

#include <erfa.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <vector>

#include "sim/ephemeris/epoch.hpp"
#include "sim/units.hpp"

namespace {

using ff::Body;
using ff::ChebyshevEphemeris;
using ff::Epoch;
using ff::Vec3;

constexpr double arcsec_rad = ff::units::deg / 3600.0;
constexpr double km_per_re = ff::units::earth_radius_km;

struct Ecliptic {
  double longitude_rad;
  double latitude_rad;
  double distance_km;
};

// Geocentric ecliptic coordinates referred to the mean ecliptic and equinox of date, from a
// GCRS position: eraEcm06 is the IAU 2006 ICRS-to-ecliptic-of-date rotation (bias, precession
// and the mean obliquity), the frame in which Meeus gives his results.
Ecliptic ecliptic_of_date(const Vec3& r_gcrs_re, double jd_tt) {
  double rotation[3][3];
  eraEcm06(jd_tt, 0.0, rotation);
  double p_gcrs[3] = {r_gcrs_re.x(), r_gcrs_re.y(), r_gcrs_re.z()};
  double p_ecliptic[3];
  eraRxp(rotation, p_gcrs, p_ecliptic);
  double longitude = 0.0;
  double latitude = 0.0;
  eraC2s(p_ecliptic, &longitude, &latitude);
  return {eraAnp(longitude), latitude, eraPm(p_ecliptic) * km_per_re};
}

// The Moon of Meeus example 47.a must match ERFA within ERFA's documented accuracy plus the
// rounding of Meeus's printed values.
struct MoonReference {
  double longitude_deg, latitude_deg, distance_km;
};
// Meeus, Astronomical Algorithms (2nd ed., 1998), example 47.a, 1992 April 12.0 TD =
// JDE 2448724.5: lambda = 133.162655 deg, beta = -3.229126 deg (mean equinox and ecliptic of
// date, geometric), Delta = 368409.7 km.
constexpr double meeus_47a_jde = 2448724.5;
constexpr MoonReference meeus_47a{133.162655, -3.229126, 368409.7};

// ERFA moon98.c, note 3: against ELP/MPP02 over 1950-2100, worst-case errors 18.3 arcsec in
// geocentric direction and 31.7 km in position. Meeus prints the angles to 1e-6 deg
// (rounding <= 5e-7 deg in each, so <= 0.0025 arcsec in direction) and Delta to 0.1 km.
constexpr double moon_direction_tolerance_rad = (18.3 + 0.0025) * arcsec_rad;
constexpr double moon_distance_tolerance_km = 31.7 + 0.05;

bool moon_matches(const Ecliptic& moon, const MoonReference& reference) {
  const double separation = eraSeps(moon.longitude_rad, moon.latitude_rad, reference.longitude_deg * ff::units::deg,
                                    reference.latitude_deg * ff::units::deg);
  return separation <= moon_direction_tolerance_rad &&
         std::abs(moon.distance_km - reference.distance_km) <= moon_distance_tolerance_km;
}

// A tighter check of the same example: eraMoon98 is Meeus's algorithm in full except for the
// light-time term in the Moon's mean longitude (moon98.c, note 2): it uses Simon et al.'s
// 218.31665436 deg where Meeus's eq. 47.1 has 218.3164477 deg, so ERFA's longitude exceeds
// Meeus's by exactly 0.00020666 deg = 0.743976 arcsec and everything else is the same
// arithmetic. Tolerances: Meeus's rounding: beta to 1e-6 deg (5e-7 deg = 0.0018 arcsec);
// lambda is the sum of L' and Sigma l, each printed to 1e-6 deg (1e-6 deg); Delta to 0.1 km.
constexpr double light_time_term_rad = 0.00020666 * ff::units::deg;
constexpr double meeus_latitude_rounding_rad = 5e-7 * ff::units::deg;
constexpr double meeus_longitude_rounding_rad = 1e-6 * ff::units::deg;

bool moon_matches_meeus_algorithm(const Ecliptic& moon, const MoonReference& reference) {
  const double longitude_difference =
      eraAnpm(moon.longitude_rad - reference.longitude_deg * ff::units::deg - light_time_term_rad);
  return std::abs(longitude_difference) <= meeus_longitude_rounding_rad &&
         std::abs(moon.latitude_rad - reference.latitude_deg * ff::units::deg) <= meeus_latitude_rounding_rad &&
         std::abs(moon.distance_km - reference.distance_km) <= 0.05;
}

// The Sun of Meeus example 25.a, 1992 October 13.0 TD = JDE 2448908.5: true (geometric)
// longitude 199.90988 deg referred to the mean equinox of date, R = 0.99766 AU.
// Meeus's "true longitude" is geometric: aberration (-20.5 arcsec) and nutation are applied
// only afterwards, for the apparent longitude 199.90895. minus eraEpv00's heliocentric Earth
// is the geometric geocentric Sun as well, so we compare it, rotated to the ecliptic and
// equinox of date, with 199.90988 directly.
struct SunReference {
  double longitude_deg, distance_au;
};
constexpr double meeus_25a_jde = 2448908.5;
constexpr SunReference meeus_25a{199.90988, 0.99766};

// Example 25.a uses Meeus's low-accuracy method (the Earth on an unperturbed Kepler ellipse),
// which he states to be accurate to 0.01 deg; that dominates the tolerance. The series (eraEpv00's
// worst heliocentric error 11.2 km over 1900-2100 against DE405, epv00.c note 4, plus at most
// 25 km for the terms left out, SeriesMatchErfaFrom1900To2100) adds 36.2 km / 1 AU =
// 0.05 arcsec and 2.4e-7 AU; Meeus's rounding adds 5e-6 deg and 5e-6 AU.
// In R the unperturbed ellipse omits the Earth's monthly motion about the Earth-Moon
// barycentre (4671 km = 3.1e-5 AU) and planetary terms of 1.6e-5 AU and less; we allow
// 1e-4 AU for them.
// (For the record: Meeus's higher-accuracy example 25.b for the same instant, from his
// abridged VSOP87, gives 199.907372 deg and 0.99760775 AU; ERFA differs from it by
// -0.32 arcsec and +7.9e-7 AU.)
constexpr double sun_longitude_tolerance_rad = (0.01 + 5e-6) * ff::units::deg + 0.05 * arcsec_rad;
constexpr double sun_distance_tolerance_au = 1e-4 + 5e-6 + 2.4e-7;

bool sun_matches(const Ecliptic& sun, const SunReference& reference) {
  const double longitude_difference = eraAnpm(sun.longitude_rad - reference.longitude_deg * ff::units::deg);
  return std::abs(longitude_difference) <= sun_longitude_tolerance_rad &&
         std::abs(sun.distance_km / ff::units::au_km - reference.distance_au) <= sun_distance_tolerance_au;
}

// The Meeus examples are checked through both paths: the direct series, and the cache of
// an ephemeris whose epoch is the example's instant (t = 0).
std::vector<Ecliptic> both_paths(Body body, double jde) {
  const Epoch date{jde, 0.0};
  return {ecliptic_of_date(ff::geocentric_position(body, date), jde),
          ecliptic_of_date(ChebyshevEphemeris(body, date).position(0.0), jde)};
}

TEST(Ephemeris, MoonMatchesMeeusExample47a) {
  for (const Ecliptic& moon : both_paths(Body::moon, meeus_47a_jde)) {
    std::printf("Moon 47.a: dlambda %.4f\" dbeta %.4f\" dDelta %.4f km\n",
                eraAnpm(moon.longitude_rad - meeus_47a.longitude_deg * ff::units::deg) / arcsec_rad,
                (moon.latitude_rad - meeus_47a.latitude_deg * ff::units::deg) / arcsec_rad,
                moon.distance_km - meeus_47a.distance_km);
    EXPECT_TRUE(moon_matches(moon, meeus_47a));
    EXPECT_TRUE(moon_matches_meeus_algorithm(moon, meeus_47a));
  }
}

TEST(Ephemeris, MoonCheckRejectsPerturbedReference) {
  const Ecliptic moon = both_paths(Body::moon, meeus_47a_jde)[0];
  MoonReference longitude_off = meeus_47a;
  longitude_off.longitude_deg += 20.0 / 3600.0;  // 20 arcsec > 18.3
  MoonReference distance_off = meeus_47a;
  distance_off.distance_km += 32.0;
  EXPECT_FALSE(moon_matches(moon, longitude_off));
  EXPECT_FALSE(moon_matches(moon, distance_off));
  MoonReference slightly_off = meeus_47a;
  slightly_off.longitude_deg += 0.01 / 3600.0;  // 0.01 arcsec > Meeus's rounding (0.0036)
  EXPECT_FALSE(moon_matches_meeus_algorithm(moon, slightly_off));
}

TEST(Ephemeris, SunMatchesMeeusExample25a) {
  for (const Ecliptic& sun : both_paths(Body::sun, meeus_25a_jde)) {
    std::printf("Sun 25.a: dlongitude %.4f\" dR %.3e AU\n",
                eraAnpm(sun.longitude_rad - meeus_25a.longitude_deg * ff::units::deg) / arcsec_rad,
                sun.distance_km / ff::units::au_km - meeus_25a.distance_au);
    EXPECT_TRUE(sun_matches(sun, meeus_25a));
  }
}

TEST(Ephemeris, SunCheckRejectsPerturbedReference) {
  const Ecliptic sun = both_paths(Body::sun, meeus_25a_jde)[0];
  SunReference longitude_off = meeus_25a;
  longitude_off.longitude_deg += 0.02;
  SunReference distance_off = meeus_25a;
  distance_off.distance_au += 2e-4;
  EXPECT_FALSE(sun_matches(sun, longitude_off));
  EXPECT_FALSE(sun_matches(sun, distance_off));
}

// Random times in [0, span_tu), from a fixed-seed generator and a portable mapping, plus
// times at, just before and in the middle of piece boundaries.
std::vector<double> sample_times(double span_tu, double piece_tu, int count) {
  std::mt19937_64 generator(20150101);
  std::vector<double> times;
  for (int k = 0; k < count; ++k) times.push_back(static_cast<double>(generator() >> 11) * 0x1p-53 * span_tu);
  for (int piece = 1; piece < 40; piece += 7) {
    const double boundary = piece * piece_tu;
    times.insert(times.end(), {boundary, std::nextafter(boundary, 0.0), boundary + 0.5 * piece_tu});
  }
  return times;
}

const Epoch epoch_2015 = ff::parse_epoch("2015-01-01");
const double three_years_tu = ff::units::days_to_tu(3.0 * 365.25);

// Largest distance (km) between the cache and the reference function over `times`.
template <class Reference>
double max_cache_error_km(const ChebyshevEphemeris& ephemeris, const std::vector<double>& times, Reference reference) {
  double worst_km = 0.0;
  for (double t_tu : times) {
    worst_km = std::max(worst_km, (ephemeris.position(t_tu) - reference(t_tu)).norm() * km_per_re);
  }
  return worst_km;
}

auto direct_series(Body body) {
  return [body](double t_tu) { return ff::geocentric_position(body, ff::epoch_plus_tu(epoch_2015, t_tu)); };
}

// Interpolation bounds. The measured errors (7.0e-6 km Sun, 2.6e-7 km Moon) are the rounding
// noise of the ERFA functions themselves (rounding of their large angle arguments: third
// differences of ERFA's output at 1 s spacing, where the smooth part is < 1e-11 km, show
// ~4e-6 km and ~2e-7 km): the interpolant is smooth, ERFA is not at that level. The bounds
// leave a factor ~3 over the measured values and are ~1e-6 (Sun) and ~3e-8 (Moon) of ERFA's
// documented worst-case errors, 11.2 km and 31.7 km.
constexpr double sun_cache_bound_km = 2e-5;
constexpr double moon_cache_bound_km = 1e-6;

TEST(Ephemeris, CacheMatchesDirectSeriesOverThreeYears) {
  for (Body body : {Body::sun, Body::moon}) {
    const ChebyshevEphemeris ephemeris(body, epoch_2015);
    // In time order, so that each piece is built once (the series cost ~50 us per date; the
    // order does not change a value, see CacheIsIndependentOfEvaluationOrder).
    std::vector<double> times = sample_times(three_years_tu, ephemeris.piece_tu(), 3000);
    std::sort(times.begin(), times.end());
    const double error_km = max_cache_error_km(ephemeris, times, direct_series(body));
    std::printf("%s: max cache error %.3e km over %zu times, 3 years\n", body == Body::sun ? "Sun" : "Moon", error_km,
                times.size());
    EXPECT_LE(error_km, body == Body::sun ? sun_cache_bound_km : moon_cache_bound_km);
  }
}

TEST(Ephemeris, CacheCheckRejectsPerturbedReference) {
  // A reference 1 ms late is ~30 m (Sun) and ~1 m (Moon) away: far outside the bounds.
  const double one_ms_tu = 1e-3 / ff::units::time_unit_s;
  for (Body body : {Body::sun, Body::moon}) {
    const ChebyshevEphemeris ephemeris(body, epoch_2015);
    const std::vector<double> times = sample_times(three_years_tu, ephemeris.piece_tu(), 50);
    const auto late = [body, one_ms_tu](double t_tu) { return direct_series(body)(t_tu + one_ms_tu); };
    EXPECT_GT(max_cache_error_km(ephemeris, times, late), body == Body::sun ? sun_cache_bound_km : moon_cache_bound_km);
  }
}

bool bitwise_equal(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      if (std::bit_cast<std::uint64_t>(a[k][axis]) != std::bit_cast<std::uint64_t>(b[k][axis])) return false;
    }
  }
  return true;
}

// Evaluates `ephemeris` at times[order[k]] for k = 0, 1, ... and returns the results indexed
// like `times`.
std::vector<Vec3> evaluate_in_order(const ChebyshevEphemeris& ephemeris, const std::vector<double>& times,
                                    const std::vector<std::size_t>& order) {
  std::vector<Vec3> results(times.size());
  for (std::size_t k : order) results[k] = ephemeris.position(times[k]);
  return results;
}

TEST(Ephemeris, CacheIsIndependentOfEvaluationOrder) {
  for (Body body : {Body::sun, Body::moon}) {
    std::vector<double> times = sample_times(three_years_tu, ff::units::days_to_tu(1.0), 1000);
    std::sort(times.begin(), times.end());
    std::vector<std::size_t> forward(times.size());
    std::iota(forward.begin(), forward.end(), 0);
    std::vector<std::size_t> shuffled = forward;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(7));

    const ChebyshevEphemeris in_order(body, epoch_2015);
    const ChebyshevEphemeris out_of_order(body, epoch_2015);
    const std::vector<Vec3> a = evaluate_in_order(in_order, times, forward);
    const std::vector<Vec3> b = evaluate_in_order(out_of_order, times, shuffled);
    // Shuffled times over ~550 (Sun) or ~1100 (Moon) pieces almost always miss the 8-slot
    // cache: hundreds of pieces (more than a quarter of the evaluations) were rebuilt after
    // eviction, and all still give the same bits.
    EXPECT_GT(out_of_order.pieces_built() - in_order.pieces_built(), static_cast<std::int64_t>(times.size() / 4));
    EXPECT_TRUE(bitwise_equal(a, b));
  }
}

TEST(Ephemeris, DeterminismCheckRejectsOneUlp) {
  const std::vector<Vec3> a = {Vec3(1.0, 2.0, 3.0), Vec3(-4.0, 5.0, 6.0)};
  std::vector<Vec3> b = a;
  b[1].y() = std::nextafter(b[1].y(), 10.0);
  EXPECT_FALSE(bitwise_equal(a, b));
}

TEST(Ephemeris, CacheKeepsTheLastEightPieces) {
  const ChebyshevEphemeris moon(Body::moon, epoch_2015);
  const double h = moon.piece_tu();
  for (int k = 0; k < 8; ++k) moon.position((k + 0.5) * h);
  for (int k = 7; k >= 0; --k) moon.position((k + 0.25) * h);  // an integrator stepping back
  EXPECT_EQ(moon.pieces_built(), 8);
  moon.position(8.5 * h);  // evicts piece 0 (slot 0)
  moon.position(0.5 * h);
  EXPECT_EQ(moon.pieces_built(), 10);
}

TEST(Ephemeris, NegativeTimesAndNonFiniteTimes) {
  // Before the epoch works like after it.
  const ChebyshevEphemeris sun(Body::sun, epoch_2015);
  const double t_tu = -ff::units::days_to_tu(100.3);
  EXPECT_LE((sun.position(t_tu) - direct_series(Body::sun)(t_tu)).norm() * km_per_re, sun_cache_bound_km);
  EXPECT_TRUE(std::isnan(sun.position(std::nan("")).x()));
  EXPECT_TRUE(std::isnan(sun.position(INFINITY).x()));
}

TEST(Ephemeris, RejectsEpochsOutsideErfaRange) {
  EXPECT_THROW(ChebyshevEphemeris(Body::sun, ff::parse_epoch("2101-01-01")), std::invalid_argument);
  EXPECT_THROW(ChebyshevEphemeris(Body::moon, ff::parse_epoch("1899-12-31")), std::invalid_argument);
  EXPECT_NO_THROW(ChebyshevEphemeris(Body::moon, ff::parse_epoch("2100-12-31")));
}

TEST(Ephemeris, PositionsAreGeocentricAndSane) {
  // Sun at 0.983..1.017 AU, Moon at 356000..407000 km (perigee/apogee extremes), per ERFA.
  const ChebyshevEphemeris sun(Body::sun, epoch_2015);
  const ChebyshevEphemeris moon(Body::moon, epoch_2015);
  for (double day = 0.0; day < 400.0; day += 3.7) {
    const double t_tu = ff::units::days_to_tu(day);
    const double sun_au = sun.position(t_tu).norm() * km_per_re / ff::units::au_km;
    const double moon_km = moon.position(t_tu).norm() * km_per_re;
    EXPECT_TRUE(sun_au > 0.983 && sun_au < 1.017) << day;
    EXPECT_TRUE(moon_km > 356000.0 && moon_km < 407000.0) << day;
  }
}

}  // namespace

namespace {

// ERFA, the oracle: the geocentric Sun (minus eraEpv00's heliocentric Earth) and eraMoon98's
// Moon, R_E, at the TT date jd.
Vec3 erfa_position(Body body, double jd) {
  double pv[2][3], pvb[2][3];
  if (body == Body::moon) eraMoon98(jd, 0.0, pv);
  else eraEpv00(jd, 0.0, pv, pvb);
  const double sign = body == Body::moon ? 1.0 : -1.0;
  return sign * Vec3(pv[0][0], pv[0][1], pv[0][2]) * (ff::units::au_km / km_per_re);
}

// Largest distance (km) between the series and ERFA at `count` random dates of 1900-2100,
// ERFA evaluated `lag_days` later (0 for the real check).
double max_series_error_km(Body body, int count, double lag_days) {
  std::mt19937_64 engine(2100);
  std::uniform_real_distribution<double> jd(2415020.5, 2488069.5);  // 1900-01-01 .. 2100-01-01
  double worst = 0.0;
  for (int k = 0; k < count; ++k) {
    const double date = jd(engine);
    const Vec3 ours = ff::geocentric_position(body, Epoch{date, 0.0});
    worst = std::max(worst, (ours - erfa_position(body, date + lag_days)).norm() * km_per_re);
  }
  return worst;
}

// Bounds: the Sun keeps eraEpv00's 1083 largest terms, those whose size over 1900-2100 is at
// least 3e-9 au (0.45 km); the 240 left out add up to 4.2e-7 au (62 km) if all their phases lined
// up, but their phases are independent: measured max 8.3 km at 4000 dates; the bound, 25 km, is
// three times that, of the order of eraEpv00's own worst case against DE405 (11.2 km). The Moon
// is eraMoon98's algorithm with other sin and cos (det_math.hpp, within 1 ulp of glibc's):
// only rounding differs, measured 2.3e-10 km; bound 1 m.
constexpr double sun_series_bound_km = 25.0;
constexpr double moon_series_bound_km = 1e-3;

TEST(Ephemeris, SeriesMatchErfaFrom1900To2100) {
  const double sun_km = max_series_error_km(Body::sun, 4000, 0.0);
  const double moon_km = max_series_error_km(Body::moon, 4000, 0.0);
  std::printf("series against ERFA, 1900-2100: Sun max %.3f km, Moon max %.3e km\n", sun_km, moon_km);
  EXPECT_LE(sun_km, sun_series_bound_km);
  EXPECT_LE(moon_km, moon_series_bound_km);
}

// Designed to fail: ERFA 30 s late (the Sun moves ~900 km relative to the Earth, the Moon ~30 km).
TEST(Ephemeris, SeriesCheckRejectsLateReference) {
  EXPECT_GT(max_series_error_km(Body::sun, 50, 30.0 / 86400.0), sun_series_bound_km);
  EXPECT_GT(max_series_error_km(Body::moon, 50, 30.0 / 86400.0), moon_series_bound_km);
}

}  // namespace

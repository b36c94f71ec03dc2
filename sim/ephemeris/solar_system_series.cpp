// solar_system_series.hpp: the Sun from eraEpv00's series, the Moon from Meeus ch. 47, with
// det_math.hpp's sin and cos.
#include "sim/ephemeris/solar_system_series.hpp"

#include <cmath>  // fmod: exact

#include "sim/det_math.hpp"

namespace ff {
namespace {

constexpr double kJ2000 = 2451545.0;  // JD of J2000.0 (TT)
constexpr double kDaysPerJulianYear = 365.25;
constexpr double kDaysPerJulianCentury = 36525.0;
constexpr double kAuM = 149597870.7e3;  // IAU 2012 Resolution B2
constexpr double kDegToRad = 1.745329251994329576923691e-2;
constexpr double kArcsecToRad = 4.848136811095359935899141e-6;

struct Term {
  double amplitude_au, phase_rad, frequency_rad_per_year;
};

#include "sim/ephemeris/earth_orbit_terms.inc"

struct Series {
  const Term* terms;
  int count;
};

template <int N>
constexpr Series series(const Term (&terms)[N]) {
  return {terms, N};
}

// [power of t][axis]
constexpr Series kEarthSeries[3][3] = {{series(kEarth0x), series(kEarth0y), series(kEarth0z)},
                                       {series(kEarth1x), series(kEarth1y), series(kEarth1z)},
                                       {series(kEarth2x), series(kEarth2y), series(kEarth2z)}};

struct LongitudeDistanceTerm {
  int d, m, m_prime, f;
  double longitude_deg, distance_m;
};
struct LatitudeTerm {
  int d, m, m_prime, f;
  double latitude_deg;
};

// Meeus Table 47.A: multiples of D, M, M', F; longitude coefficient (deg, sine), distance coefficient
// (m, cosine).
constexpr LongitudeDistanceTerm kLongitudeDistance[] = {
    {0, 0, 1, 0, 6.288774, -20905355.0}, {2, 0, -1, 0, 1.274027, -3699111.0}, {2, 0, 0, 0, 0.658314, -2955968.0},
    {0, 0, 2, 0, 0.213618, -569925.0},   {0, 1, 0, 0, -0.185116, 48888.0},    {0, 0, 0, 2, -0.114332, -3149.0},
    {2, 0, -2, 0, 0.058793, 246158.0},   {2, -1, -1, 0, 0.057066, -152138.0}, {2, 0, 1, 0, 0.053322, -170733.0},
    {2, -1, 0, 0, 0.045758, -204586.0},  {0, 1, -1, 0, -0.040923, -129620.0}, {1, 0, 0, 0, -0.034720, 108743.0},
    {0, 1, 1, 0, -0.030383, 104755.0},   {2, 0, 0, -2, 0.015327, 10321.0},    {0, 0, 1, 2, -0.012528, 0.0},
    {0, 0, 1, -2, 0.010980, 79661.0},    {4, 0, -1, 0, 0.010675, -34782.0},   {0, 0, 3, 0, 0.010034, -23210.0},
    {4, 0, -2, 0, 0.008548, -21636.0},   {2, 1, -1, 0, -0.007888, 24208.0},   {2, 1, 0, 0, -0.006766, 30824.0},
    {1, 0, -1, 0, -0.005163, -8379.0},   {1, 1, 0, 0, 0.004987, -16675.0},    {2, -1, 1, 0, 0.004036, -12831.0},
    {2, 0, 2, 0, 0.003994, -10445.0},    {4, 0, 0, 0, 0.003861, -11650.0},    {2, 0, -3, 0, 0.003665, 14403.0},
    {0, 1, -2, 0, -0.002689, -7003.0},   {2, 0, -1, 2, -0.002602, 0.0},       {2, -1, -2, 0, 0.002390, 10056.0},
    {1, 0, 1, 0, -0.002348, 6322.0},     {2, -2, 0, 0, 0.002236, -9884.0},    {0, 1, 2, 0, -0.002120, 5751.0},
    {0, 2, 0, 0, -0.002069, 0.0},        {2, -2, -1, 0, 0.002048, -4950.0},   {2, 0, 1, -2, -0.001773, 4130.0},
    {2, 0, 0, 2, -0.001595, 0.0},        {4, -1, -1, 0, 0.001215, -3958.0},   {0, 0, 2, 2, -0.001110, 0.0},
    {3, 0, -1, 0, -0.000892, 3258.0},    {2, 1, 1, 0, -0.000810, 2616.0},     {4, -1, -2, 0, 0.000759, -1897.0},
    {0, 2, -1, 0, -0.000713, -2117.0},   {2, 2, -1, 0, -0.000700, 2354.0},    {2, 1, -2, 0, 0.000691, 0.0},
    {2, -1, 0, -2, 0.000596, 0.0},       {4, 0, 1, 0, 0.000549, -1423.0},     {0, 0, 4, 0, 0.000537, -1117.0},
    {4, -1, 0, 0, 0.000520, -1571.0},    {1, 0, -2, 0, -0.000487, -1739.0},   {2, 1, 0, -2, -0.000399, 0.0},
    {0, 0, 2, -2, -0.000381, -4421.0},   {1, 1, 1, 0, 0.000351, 0.0},         {3, 0, -2, 0, -0.000340, 0.0},
    {4, 0, -3, 0, 0.000330, 0.0},        {2, -1, 2, 0, 0.000327, 0.0},        {0, 2, 1, 0, -0.000323, 1165.0},
    {1, 1, -1, 0, 0.000299, 0.0},        {2, 0, 3, 0, 0.000294, 0.0},         {2, 0, -1, -2, 0.000000, 8752.0},
};
// Meeus Table 47.B: multiples of D, M, M', F; latitude coefficient (deg, sine).
constexpr LatitudeTerm kLatitude[] = {
    {0, 0, 0, 1, 5.128122},    {0, 0, 1, 1, 0.280602},    {0, 0, 1, -1, 0.277693},   {2, 0, 0, -1, 0.173237},
    {2, 0, -1, 1, 0.055413},   {2, 0, -1, -1, 0.046271},  {2, 0, 0, 1, 0.032573},    {0, 0, 2, 1, 0.017198},
    {2, 0, 1, -1, 0.009266},   {0, 0, 2, -1, 0.008822},   {2, -1, 0, -1, 0.008216},  {2, 0, -2, -1, 0.004324},
    {2, 0, 1, 1, 0.004200},    {2, 1, 0, -1, -0.003359},  {2, -1, -1, 1, 0.002463},  {2, -1, 0, 1, 0.002211},
    {2, -1, -1, -1, 0.002065}, {0, 1, -1, -1, -0.001870}, {4, 0, -1, -1, 0.001828},  {0, 1, 0, 1, -0.001794},
    {0, 0, 0, 3, -0.001749},   {0, 1, -1, 1, -0.001565},  {1, 0, 0, 1, -0.001491},   {0, 1, 1, 1, -0.001475},
    {0, 1, 1, -1, -0.001410},  {0, 1, 0, -1, -0.001344},  {1, 0, 0, -1, -0.001335},  {0, 0, 3, 1, 0.001107},
    {4, 0, 0, -1, 0.001021},   {4, 0, -1, 1, 0.000833},   {0, 0, 1, -3, 0.000777},   {4, 0, -2, 1, 0.000671},
    {2, 0, 0, -3, 0.000607},   {2, 0, 2, -1, 0.000596},   {2, -1, 1, -1, 0.000491},  {2, 0, -2, 1, -0.000451},
    {0, 0, 3, -1, 0.000439},   {2, 0, 2, 1, 0.000422},    {2, 0, -3, -1, 0.000421},  {2, 1, -1, 1, -0.000366},
    {2, 1, 0, 1, -0.000351},   {4, 0, 0, 1, 0.000331},    {2, -1, 1, 1, 0.000315},   {2, -2, 0, -1, 0.000302},
    {0, 0, 1, 3, -0.000283},   {2, 1, 1, -1, -0.000229},  {1, 1, 0, -1, 0.000223},   {1, 1, 0, 1, 0.000223},
    {0, 1, -2, -1, -0.000220}, {2, 1, -1, -1, -0.000220}, {1, 0, 1, 1, -0.000185},   {2, -1, -2, -1, 0.000181},
    {0, 1, 2, 1, -0.000177},   {4, 0, -2, -1, 0.000176},  {4, -1, -1, -1, 0.000166}, {1, 0, 1, -1, -0.000164},
    {4, 0, 1, -1, 0.000132},   {1, 0, -1, -1, -0.000119}, {4, -1, 0, -1, 0.000115},  {2, -2, 0, 1, 0.000107},
};

// A polynomial c0 + c1 t + ... + c4 t^4 of degrees, reduced to [0, 360) and converted to radians.
double fundamental_argument_rad(const double (&c)[5], double t) {
  return kDegToRad * std::fmod(c[0] + (c[1] + (c[2] + (c[3] + c[4] * t) * t) * t) * t, 360.0);
}

// v = R v for the rotations of ERFA's eraRz and eraRx (the frame turned by +angle).
void rotate_z(double angle_rad, double v[3]) {
  double s = 0.0, c = 0.0;
  det::sincos(angle_rad, s, c);
  const double x = c * v[0] + s * v[1], y = c * v[1] - s * v[0];
  v[0] = x;
  v[1] = y;
}
void rotate_x(double angle_rad, double v[3]) {
  double s = 0.0, c = 0.0;
  det::sincos(angle_rad, s, c);
  const double y = c * v[1] + s * v[2], z = c * v[2] - s * v[1];
  v[1] = y;
  v[2] = z;
}

}  // namespace

void sun_geocentric_au(double jd1_tt, double jd2_tt, double p_au[3]) {
  const double t = ((jd1_tt - kJ2000) + jd2_tt) / kDaysPerJulianYear;
  double ecliptic[3];
  for (int axis = 0; axis < 3; ++axis) {
    double sum = 0.0;
    double t_power = 1.0;
    for (int power = 0; power < 3; ++power) {
      const Series& s = kEarthSeries[power][axis];
      double part = 0.0;
      for (int k = s.count - 1; k >= 0; --k) {  // smallest terms first
        const Term& term = s.terms[k];
        part += term.amplitude_au * det::cos(term.phase_rad + term.frequency_rad_per_year * t);
      }
      sum += part * t_power;
      t_power *= t;
    }
    ecliptic[axis] = sum;
  }
  // eraEpv00's rotation from its ecliptic axes to DE405's equatorial (BCRS) axes, which we take
  // as the GCRS axes (they differ by relativistic terms of ~1e-8, well below the series' error).
  constexpr double am12 = 0.000000211284, am13 = -0.000000091603, am21 = -0.000000230286, am22 = 0.917482137087,
                   am23 = -0.397776982902, am32 = 0.397776982902, am33 = 0.917482137087;
  const double x = ecliptic[0], y = ecliptic[1], z = ecliptic[2];
  p_au[0] = -(x + am12 * y + am13 * z);
  p_au[1] = -(am21 * x + am22 * y + am23 * z);
  p_au[2] = -(am32 * y + am33 * z);
}

void moon_geocentric_au(double jd1_tt, double jd2_tt, double p_au[3]) {
  const double t = ((jd1_tt - kJ2000) + jd2_tt) / kDaysPerJulianCentury;
  // Mean longitude, elongation, Sun's and Moon's mean anomalies, argument of latitude (Simon et
  // al. 1994 as in eraMoon98; Meeus 47.1 to 47.5 differ in the last digits).
  const double lp =
      fundamental_argument_rad({218.31665436, 481267.88123421, -0.0015786, 1.0 / 538841.0, -1.0 / 65194000.0}, t);
  const double d =
      fundamental_argument_rad({297.8501921, 445267.1114034, -0.0018819, 1.0 / 545868.0, 1.0 / 113065000.0}, t);
  const double m = fundamental_argument_rad({357.5291092, 35999.0502909, -0.0001536, 1.0 / 24490000.0, 0.0}, t);
  const double mp =
      fundamental_argument_rad({134.9633964, 477198.8675055, 0.0087414, 1.0 / 69699.0, -1.0 / 14712000.0}, t);
  const double f =
      fundamental_argument_rad({93.2720950, 483202.0175233, -0.0036539, 1.0 / 3526000.0, 1.0 / 863310000.0}, t);
  // Meeus's A1 (Venus), A2 (Jupiter), A3 and the eccentricity factor E (47.6).
  const double a1 = kDegToRad * (119.75 + 131.849 * t);
  const double a2 = kDegToRad * (53.09 + 479264.290 * t);
  const double a3 = kDegToRad * (313.45 + 481266.484 * t);
  const double e = 1.0 + (-0.002516 - 0.0000074 * t) * t;
  const double e_power[3] = {1.0, e, e * e};
  // Meeus's additive terms start the sums (deg).
  double longitude_deg = 0.003958 * det::sin(a1) + 0.001962 * det::sin(lp - f) + 0.000318 * det::sin(a2);
  double distance_m = 0.0;
  double latitude_deg = -0.002235 * det::sin(lp) + 0.000382 * det::sin(a3) + 0.000175 * det::sin(a1 - f) +
                        0.000175 * det::sin(a1 + f) + 0.000127 * det::sin(lp - mp) - 0.000115 * det::sin(lp + mp);
  constexpr int n_ld = sizeof kLongitudeDistance / sizeof kLongitudeDistance[0];
  for (int k = n_ld - 1; k >= 0; --k) {  // smallest terms first, as eraMoon98
    const LongitudeDistanceTerm& term = kLongitudeDistance[k];
    const double arg = term.d * d + term.m * m + term.m_prime * mp + term.f * f;
    double s = 0.0, c = 0.0;
    det::sincos(arg, s, c);
    const double en = e_power[term.m < 0 ? -term.m : term.m];
    longitude_deg += term.longitude_deg * (s * en);
    distance_m += term.distance_m * (c * en);
  }
  constexpr int n_b = sizeof kLatitude / sizeof kLatitude[0];
  for (int k = n_b - 1; k >= 0; --k) {
    const LatitudeTerm& term = kLatitude[k];
    const double arg = term.d * d + term.m * m + term.m_prime * mp + term.f * f;
    latitude_deg += term.latitude_deg * (det::sin(arg) * e_power[term.m < 0 ? -term.m : term.m]);
  }
  const double lambda = lp + kDegToRad * longitude_deg;
  const double beta = kDegToRad * latitude_deg;
  const double r_au = (distance_m + 385000560.0) / kAuM;
  double sl = 0.0, cl = 0.0, sb = 0.0, cb = 0.0;
  det::sincos(lambda, sl, cl);
  det::sincos(beta, sb, cb);
  p_au[0] = r_au * cb * cl;
  p_au[1] = r_au * cb * sl;
  p_au[2] = r_au * sb;
  // Ecliptic of date to GCRS: Rz(-gamma_bar) Rx(-phi_bar) Rz(psi_bar), the IAU 2006
  // Fukushima-Williams bias-precession angles (arcsec polynomials of t).
  const double gamma_bar =
      kArcsecToRad *
      (-0.052928 + (10.556378 + (0.4932044 + (-0.00031238 + (-0.000002788 + 0.0000000260 * t) * t) * t) * t) * t);
  const double phi_bar =
      kArcsecToRad *
      (84381.412819 + (-46.811016 + (0.0511268 + (0.00053289 + (-0.000000440 - 0.0000000176 * t) * t) * t) * t) * t);
  const double psi_bar =
      kArcsecToRad *
      (-0.041775 + (5038.481484 + (1.5584175 + (-0.00018522 + (-0.000026452 - 0.0000000148 * t) * t) * t) * t) * t);
  // p_gcrs = Rz(-gamma) Rx(-phi) Rz(psi) p, applied right to left.
  rotate_z(psi_bar, p_au);
  rotate_x(-phi_bar, p_au);
  rotate_z(-gamma_bar, p_au);
}

}  // namespace ff

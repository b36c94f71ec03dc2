#pragma once
// The paper's units (Mikkola & Prioroc): G = 1, R_E = 1, M_E = 1.
// Lengths are in Earth radii, times in time units (tu), accelerations in GM_E / R_E^2.
// Suffixes in names elsewhere: _km, _s, _tu, _rad, _deg, _mps2.
#include <numbers>

namespace ff::units {

inline constexpr double pi = std::numbers::pi;
inline constexpr double two_pi = 2.0 * std::numbers::pi;
inline constexpr double deg = pi / 180.0;  // radians per degree

inline constexpr double earth_radius_km = 6378.137;
inline constexpr double time_unit_s = 806.811064922699;
// GM_E = R_E^3 / T^2 = 398600.5 km^3/s^2 (Vallado's SGP4 "wgs84" set with j2_paper).
inline constexpr double gm_earth_km3_s2 =
    earth_radius_km * earth_radius_km * earth_radius_km / (time_unit_s * time_unit_s);
inline constexpr double seconds_per_day = 86400.0;
inline constexpr double day_tu = seconds_per_day / time_unit_s;  // 107.088...
inline constexpr double julian_year_tu = 365.25 * day_tu;
// Acceleration unit GM_E / R_E^2 = 9.7983 m/s^2: the paper's "epsilon = 1e-6 g" is 1e-6 here.
inline constexpr double accel_unit_mps2 = earth_radius_km * 1000.0 / (time_unit_s * time_unit_s);
inline constexpr double velocity_unit_kmps = earth_radius_km / time_unit_s;

// Zonal J2 of the paper's J2-only model (un-normalized, with R_E = 6378.137 km).
inline constexpr double j2_paper = 0.0010826299890519;

// Earth rotation rate n_E = 7.292115e-5 rad/s, here per time unit.
inline constexpr double earth_rotation_rad_s = 7.292115e-5;
inline constexpr double earth_rotation_rad_tu = earth_rotation_rad_s * time_unit_s;

// Third bodies.
inline constexpr double gm_sun_km3_s2 = 1.32712440018e11;
inline constexpr double gm_moon_km3_s2 = 4902.800066;
inline constexpr double gm_sun = gm_sun_km3_s2 / gm_earth_km3_s2;    // in GM_E
inline constexpr double gm_moon = gm_moon_km3_s2 / gm_earth_km3_s2;  // in GM_E
inline constexpr double au_km = 149597870.700;                       // IAU 2012

inline constexpr double km_to_re(double km) { return km / earth_radius_km; }
inline constexpr double re_to_km(double re) { return re * earth_radius_km; }
inline constexpr double days_to_tu(double days) { return days * day_tu; }
inline constexpr double tu_to_days(double tu) { return tu / day_tu; }

}  // namespace ff::units

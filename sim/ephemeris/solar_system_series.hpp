#pragma once
// Geocentric positions of the Sun and the Moon from published series, evaluated with
// det_math.hpp only, so that their bits depend on nothing but the date (ERFA's eraEpv00 and
// eraMoon98 evaluate the same kind of series with the system libm, whose results depend on
// the CPU). Axes: GCRS (J2000.0 mean equator and equinox to within 23 mas); lengths in au.
//
// - Sun: minus the Sun-to-Earth vector of eraEpv00's series (a simplified VSOP2000 fitted to
//   JPL DE405 over 1900-2100, SOFA/ERFA), keeping its 1083 largest terms
//   (sim/ephemeris/earth_orbit_terms.inc, tools/extract_epv00_terms.py), rotated to DE405's equatorial
//   axes by eraEpv00's matrix. Against eraEpv00 over 1900-2100 (tests/sim/test_ephemeris.cpp):
//   within 25 km (measured max 8.3 km at 4000 dates), of the order of eraEpv00's own error against
//   DE405 (11.2 km worst).
// - Moon: Meeus, Astronomical Algorithms, 2nd ed. (1998), ch. 47 (the series of Chapront's
//   ELP-2000/82 in Tables 47.A and 47.B, with the fundamental arguments of Simon et al. 1994
//   as ERFA's eraMoon98 takes them), ecliptic and equinox of date rotated to the GCRS by the IAU
//   2006 Fukushima-Williams bias-precession angles (Hilton et al. 2006, ERFA eraPfw06). The
//   algorithm of eraMoon98; against it over 1900-2100 (tests/sim/test_ephemeris.cpp): within 1 m
//   (measured: rounding differences only, ~1e-9 km), so its documented accuracy holds: RMS
//   2.9 arcsec and 6.1 km, worst 18.3 arcsec and 31.7 km against ELP/MPP02.
// Both take TT as a two-part Julian date (jd1 + jd2) and are valid 1900-2100 with those
// accuracies. Cost: ~46 us (Sun), ~8 us (Moon) per call (the Chebyshev pieces of
// ephemeris.hpp call them a few times per simulated day).
namespace ff {

// Geocentric position of the Sun, au, GCRS axes.
void sun_geocentric_au(double jd1_tt, double jd2_tt, double p_au[3]);

// Geocentric position of the Moon, au, GCRS axes.
void moon_geocentric_au(double jd1_tt, double jd2_tt, double p_au[3]);

}  // namespace ff

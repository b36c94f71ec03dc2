#pragma once
// Epochs of formflight: instants in Terrestrial Time (TT) held as a two-part Julian date
// (ff::Epoch, model_config.hpp), read from and written as ISO-8601 strings.
//
// TT is a uniform time scale without leap seconds, so strings are parsed with ERFA's
// eraDtf2d("TT", ...) and formatted with eraD2dtf("TT", ...); a UTC time needs
// TT = UTC + (TAI - UTC) + 32.184 s first (TAI - UTC = 37 s since 2017).
#include <string>
#include <string_view>

#include "sim/model_config.hpp"

namespace ff {

// Parses a TT instant written as "YYYY-MM-DD" (midnight) or "YYYY-MM-DDThh:mm:ss" with an
// optional fraction of a second of any number of digits ("2015-01-01T06:30:00.125").
// Years are four digits (0000..9999, Gregorian calendar as in eraCal2jd), hours 00..23,
// minutes 00..59, seconds [0, 60). A trailing "Z" or a UTC offset is rejected: they denote
// UTC or local time, not TT.
// The result has jd1_tt = the Julian date of the day's 0h (an integer + 0.5) and jd2_tt =
// the fraction of the day in [0, 1), resolved to ~1e-16 day (~10 ps).
// Throws std::invalid_argument naming the string and the offending field.
Epoch parse_epoch(std::string_view iso_tt);

// Formats an epoch as "YYYY-MM-DDThh:mm:ss" followed by `decimals` (0..9) digits of the
// second, rounded to that resolution (eraD2dtf, which carries into minutes, hours and the
// date as needed). Throws std::invalid_argument for decimals outside 0..9 or a date that
// ERFA cannot express (before -4799).
std::string format_epoch(const Epoch& epoch, int decimals = 3);

// The epoch t_tu time units (units.hpp) after `epoch` (negative t_tu: before).
// Whole days go to jd1_tt and the fraction to jd2_tt without rounding; the only rounding
// is that of t_tu / day_tu (relative 2e-16 of the offset) and one of ~1e-16 day in the
// fraction, so no resolution is lost to the size of the Julian date. The result is
// normalized (jd2_tt in [-0.5, 1.5)) whatever the split of the input.
Epoch epoch_plus_tu(const Epoch& epoch, double t_tu);

// to - from in days, computed part by part so that the large parts cancel exactly.
double days_between(const Epoch& from, const Epoch& to);

}  // namespace ff

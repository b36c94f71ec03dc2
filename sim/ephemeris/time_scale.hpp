#pragma once
// Calendar dates in the time scales that trajectory files use, converted to and from the
// simulation's TT epochs (sim/ephemeris/epoch.hpp).
//
// - TT: the simulation's own scale.
// - TAI: TT - 32.184 s exactly (IAU 1991 definition of TT).
// - GPS: TAI - 19 s exactly (GPS time was set equal to UTC at 1980-01-06, when TAI - UTC = 19 s).
// - UTC: TAI - (TAI - UTC), with ERFA's built-in leap-second table (eraDat through eraUtctai and
//   eraTaiutc); a UTC day that ends in a leap second has a 23:59:60 that is accepted and written.
//   ERFA refuses dates before 1960 and warns past its table's end, which is taken as accepted.
// - TDB: taken equal to TT. The two differ periodically by under 1.7 ms (Fairhead & Bretagnon
//   1990), 13 m of orbital motion at 7.5 km/s; a file in TDB imports with that error, which this
//   study of relative motion over years does not notice, and it is said so in docs/INTERCHANGE.md.
#include <optional>
#include <string>
#include <string_view>

#include "sim/model_config.hpp"

namespace ff {

enum class TimeScale { tt, tai, gps, utc, tdb };

// "TT", "TAI", "GPS", "UTC", "TDB" (upper case, as in CCSDS TIME_SYSTEM), else nullopt.
std::optional<TimeScale> time_scale_from_name(std::string_view name);
const char* time_scale_name(TimeScale scale);

// A calendar date in `scale` (Gregorian; second in [0, 60), or [0, 61) on a UTC leap-second day)
// as a TT epoch. Throws std::invalid_argument naming the field out of range.
Epoch tt_from_calendar(TimeScale scale, int year, int month, int day, int hour, int minute, double second);

// The TT epoch as "YYYY-MM-DDThh:mm:ss.fff" in `scale`, with `decimals` (0..9) digits of the
// second, rounded (eraD2dtf). Throws std::invalid_argument for decimals outside 0..9 or a date
// ERFA cannot express.
std::string format_epoch_in(TimeScale scale, const Epoch& epoch_tt, int decimals);

}  // namespace ff

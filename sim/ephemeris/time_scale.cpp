#include "sim/ephemeris/time_scale.hpp"

#include <erfa.h>

#include <cstdio>
#include <stdexcept>

#include "sim/units.hpp"

namespace ff {
namespace {

constexpr double kTtMinusTaiS = 32.184;
constexpr double kTaiMinusGpsS = 19.0;

// Seconds that `scale` runs behind TT, for the uniform scales (UTC is handled apart).
double uniform_offset_s(TimeScale scale) {
  switch (scale) {
    case TimeScale::tai: return kTtMinusTaiS;
    case TimeScale::gps: return kTtMinusTaiS + kTaiMinusGpsS;
    default: return 0.0;
  }
}

Epoch plus_seconds(double jd1, double jd2, double seconds) {
  return Epoch{jd1, jd2 + seconds / units::seconds_per_day};
}

[[noreturn]] void reject_status(int status, int month, int day, int hour, int minute, double second) {
  switch (status) {
    case -1: throw std::invalid_argument("the year is out of range");
    case -2: throw std::invalid_argument("month " + std::to_string(month) + " is out of range 01..12");
    case -3: throw std::invalid_argument("day " + std::to_string(day) + " does not exist in that month");
    case -4: throw std::invalid_argument("hour " + std::to_string(hour) + " is out of range 00..23");
    case -5: throw std::invalid_argument("minute " + std::to_string(minute) + " is out of range 00..59");
    case -6:
    case 2: {
      char text[64];
      std::snprintf(text, sizeof text, "second %.9g is out of range for that day", second);
      throw std::invalid_argument(text);
    }
    default: throw std::invalid_argument("date rejected by ERFA (status " + std::to_string(status) + ")");
  }
}

}  // namespace

std::optional<TimeScale> time_scale_from_name(std::string_view name) {
  if (name == "TT") return TimeScale::tt;
  if (name == "TAI") return TimeScale::tai;
  if (name == "GPS") return TimeScale::gps;
  if (name == "UTC") return TimeScale::utc;
  if (name == "TDB") return TimeScale::tdb;
  return std::nullopt;
}

const char* time_scale_name(TimeScale scale) {
  switch (scale) {
    case TimeScale::tt: return "TT";
    case TimeScale::tai: return "TAI";
    case TimeScale::gps: return "GPS";
    case TimeScale::utc: return "UTC";
    case TimeScale::tdb: return "TDB";
  }
  return "?";
}

Epoch tt_from_calendar(TimeScale scale, int year, int month, int day, int hour, int minute, double second) {
  if (year < 0 || year > 9999) throw std::invalid_argument("year " + std::to_string(year) + " is out of range");
  double jd1 = 0.0;
  double jd2 = 0.0;
  // ERFA's scale names: "UTC" applies the leap-second day length; any other is uniform.
  const int status =
      eraDtf2d(scale == TimeScale::utc ? "UTC" : "TT", year, month, day, hour, minute, second, &jd1, &jd2);
  if (status < 0 || status >= 2) {  // 1: a year past ERFA's leap-second table, accepted
    reject_status(status, month, day, hour, minute, second);
  }
  if (scale != TimeScale::utc) return plus_seconds(jd1, jd2, uniform_offset_s(scale));
  double tai1 = 0.0;
  double tai2 = 0.0;
  if (eraUtctai(jd1, jd2, &tai1, &tai2) < 0) throw std::invalid_argument("UTC date rejected by ERFA (before 1960?)");
  return plus_seconds(tai1, tai2, kTtMinusTaiS);
}

std::string format_epoch_in(TimeScale scale, const Epoch& epoch_tt, int decimals) {
  if (decimals < 0 || decimals > 9) {
    throw std::invalid_argument("format_epoch_in: decimals " + std::to_string(decimals) + " is out of range 0..9");
  }
  double jd1 = epoch_tt.jd1_tt;
  double jd2 = epoch_tt.jd2_tt - uniform_offset_s(scale) / units::seconds_per_day;
  const char* erfa_scale = "TT";
  if (scale == TimeScale::utc) {
    double tai1 = 0.0;
    double tai2 = 0.0;
    eraTttai(epoch_tt.jd1_tt, epoch_tt.jd2_tt, &tai1, &tai2);
    if (eraTaiutc(tai1, tai2, &jd1, &jd2) < 0) throw std::invalid_argument("format_epoch_in: no UTC for that date");
    erfa_scale = "UTC";
  }
  int year = 0;
  int month = 0;
  int day = 0;
  int hmsf[4] = {0, 0, 0, 0};
  if (eraD2dtf(erfa_scale, decimals, jd1, jd2, &year, &month, &day, hmsf) < 0) {
    throw std::invalid_argument("format_epoch_in: the date cannot be expressed as a calendar date");
  }
  char text[64];
  if (decimals == 0) {
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d", year, month, day, hmsf[0], hmsf[1], hmsf[2]);
  } else {
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%0*d", year, month, day, hmsf[0], hmsf[1], hmsf[2],
                  decimals, hmsf[3]);
  }
  return text;
}

}  // namespace ff

// Epoch parsing, formatting and arithmetic (sim/ephemeris/epoch.hpp).
#include "sim/ephemeris/epoch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/units.hpp"

namespace {

using ff::Epoch;

bool within(double value, double reference, double tolerance) { return std::abs(value - reference) <= tolerance; }

// True when parse_epoch rejects `text` with a message that names the string and contains
// `fragment`.
bool rejected_with(const std::string& text, const std::string& fragment) {
  try {
    ff::parse_epoch(text);
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    return message.find("'" + text + "'") != std::string::npos && message.find(fragment) != std::string::npos;
  }
  return false;
}

// True when formatting the parsed string with `decimals` digits gives the string back.
bool round_trips(const std::string& text, int decimals) {
  return ff::format_epoch(ff::parse_epoch(text), decimals) == text;
}

// Resolution of a day fraction in [0, 1.5): one ulp of 1.
constexpr double fraction_ulp_day = std::numeric_limits<double>::epsilon();

TEST(Epoch, ParsesDateOnlyAsMidnightTT) {
  const Epoch epoch = ff::parse_epoch("2015-01-01");
  // JD 2457023.5 is 2015 January 1.0 (0h); exact, as both parts are small binary fractions.
  EXPECT_EQ(epoch.jd1_tt, 2457023.5);
  EXPECT_EQ(epoch.jd2_tt, 0.0);
  // The same instant as the default Epoch of model_config.hpp (split differently): exact.
  EXPECT_EQ(ff::days_between(Epoch{}, epoch), 0.0);
}

TEST(Epoch, MatchesPublishedJulianDates) {
  // J2000.0 is JD 2451545.0 TT by definition: exact.
  const Epoch j2000 = ff::parse_epoch("2000-01-01T12:00:00");
  EXPECT_EQ(j2000.jd1_tt + j2000.jd2_tt, 2451545.0);
  // Meeus, Astronomical Algorithms (2nd ed.), example 7.a: 1957 October 4.81 = JD 2436116.31.
  // 0.81 day = 19:26:24. Tolerance 1e-9 day: the double sum of the parts rounds at 4.7e-10.
  const Epoch sputnik = ff::parse_epoch("1957-10-04T19:26:24");
  EXPECT_TRUE(within(sputnik.jd1_tt + sputnik.jd2_tt, 2436116.31, 1e-9));
  // The day fraction itself is resolved to one rounding (~1e-16 day).
  EXPECT_TRUE(within(sputnik.jd2_tt, 0.81, fraction_ulp_day));
}

TEST(Epoch, PublishedJulianDateCheckRejectsPerturbedReference) {
  const Epoch sputnik = ff::parse_epoch("1957-10-04T19:26:24");
  EXPECT_FALSE(within(sputnik.jd1_tt + sputnik.jd2_tt, 2436116.32, 1e-9));
}

TEST(Epoch, FractionalSecondsAreResolved) {
  const Epoch epoch = ff::parse_epoch("2015-03-04T05:06:07.125");
  EXPECT_EQ(epoch.jd1_tt, 2457085.5);
  // eraDtf2d forms the fraction as (60 (60 h + m) + s) / 86400: a single rounding.
  EXPECT_EQ(epoch.jd2_tt, (60.0 * (60.0 * 5 + 6) + 7.125) / 86400.0);
}

TEST(Epoch, RoundTripsThroughFormat) {
  EXPECT_TRUE(round_trips("2015-01-01T00:00:00", 0));
  EXPECT_TRUE(round_trips("2015-03-04T05:06:07.125", 3));
  EXPECT_TRUE(round_trips("2016-02-29T23:59:59.999999", 6));  // leap day, last microsecond
  EXPECT_TRUE(round_trips("1999-12-31T23:59:59.999999999", 9));
  EXPECT_TRUE(round_trips("2100-12-31T12:00:00.5", 1));
  EXPECT_EQ(ff::format_epoch(ff::parse_epoch("2015-01-01")), "2015-01-01T00:00:00.000");
  // Rounding to the requested digits carries through the calendar.
  EXPECT_EQ(ff::format_epoch(ff::parse_epoch("2015-12-31T23:59:59.9996"), 3), "2016-01-01T00:00:00.000");
  // Any split of the Julian date formats alike.
  EXPECT_EQ(ff::format_epoch(Epoch{}, 0), "2015-01-01T00:00:00");
}

TEST(Epoch, RoundTripCheckRejectsPerturbedString) {
  // Four digits cannot come back from a three-digit format.
  EXPECT_FALSE(round_trips("2015-03-04T05:06:07.1254", 3));
}

TEST(Epoch, FormatRejectsBadDecimals) {
  EXPECT_THROW(ff::format_epoch(Epoch{}, -1), std::invalid_argument);
  EXPECT_THROW(ff::format_epoch(Epoch{}, 10), std::invalid_argument);
}

TEST(Epoch, PlusTuCrossesCalendarBoundaries) {
  const Epoch start = ff::parse_epoch("2015-01-01");
  EXPECT_EQ(ff::format_epoch(ff::epoch_plus_tu(start, ff::units::days_to_tu(1.5))), "2015-01-02T12:00:00.000");
  const Epoch late = ff::parse_epoch("2015-12-31T23:59:59.5");
  EXPECT_EQ(ff::format_epoch(ff::epoch_plus_tu(late, 1.0 / ff::units::time_unit_s)), "2016-01-01T00:00:00.500");
  EXPECT_EQ(ff::format_epoch(ff::epoch_plus_tu(start, -ff::units::days_to_tu(1.0))), "2014-12-31T00:00:00.000");
  // 2.6 years of the paper's long runs.
  EXPECT_EQ(ff::format_epoch(ff::epoch_plus_tu(start, ff::units::days_to_tu(950.25))), "2017-08-08T06:00:00.000");
}

TEST(Epoch, PlusTuLosesNoResolution) {
  // For an epoch with jd2 = 0 the whole and fractional days are moved without rounding, so
  // the offset comes back bit for bit; with a fractional jd2, one rounding of the fraction
  // (<= 1 ulp of 1 day) and one in days_between's own sum (<= 1 ulp of the offset) remain.
  const Epoch midnight = ff::parse_epoch("2015-01-01");
  const Epoch afternoon = ff::parse_epoch("2015-06-30T17:45:12.345");
  for (double t_tu : {1e-9, 0.3, 107.0, -5000.123, 12345.678901, 1.0e5, -1.0e5 - 0.5}) {
    const double days = t_tu / ff::units::day_tu;
    EXPECT_EQ(ff::days_between(midnight, ff::epoch_plus_tu(midnight, t_tu)), days) << t_tu;
    const double tolerance = fraction_ulp_day + 2.0 * (std::nextafter(std::abs(days), 1e300) - std::abs(days));
    EXPECT_TRUE(within(ff::days_between(afternoon, ff::epoch_plus_tu(afternoon, t_tu)), days, tolerance)) << t_tu;
    // The split of the input does not matter: the default Epoch (2451545.0 + 5478.5) is the
    // same instant as `midnight`; the results agree to the fraction's rounding.
    EXPECT_TRUE(within(ff::days_between(ff::epoch_plus_tu(Epoch{}, t_tu), ff::epoch_plus_tu(midnight, t_tu)), 0.0,
                       fraction_ulp_day))
        << t_tu;
  }
}

TEST(Epoch, ResolutionCheckRejectsNaiveAddition) {
  // Adding the offset to the default Epoch's jd2 = 5478.5 rounds at ulp(5478) = 9e-13 day:
  // the same check as above must see that.
  const Epoch midnight = ff::parse_epoch("2015-01-01");
  const double days = 0.1 / ff::units::day_tu;
  const Epoch naive{Epoch{}.jd1_tt, Epoch{}.jd2_tt + days};
  EXPECT_FALSE(within(ff::days_between(midnight, naive), days, fraction_ulp_day));
}

TEST(Epoch, RejectsMalformedStrings) {
  const std::string form = "expected YYYY-MM-DD or YYYY-MM-DDThh:mm:ss[.fff] (TT)";
  for (const char* text : {"", "2015", "2015-1-1", "15-01-01", "2015/01/01", "2015-01-01 12:00:00", "2015-01-01T12:00",
                           "2015-01-01T12:00:00.", "2015-01-01T12:00:00.5x", " 2015-01-01", "2015-01-01t12:00:00",
                           "2015-01-01T12:00:00,5", "+2015-01-01"}) {
    EXPECT_TRUE(rejected_with(text, form)) << text;
  }
}

TEST(Epoch, RejectsUtcMarkers) {
  EXPECT_TRUE(rejected_with("2015-01-01T00:00:00Z", "trailing 'Z' marks UTC"));
  EXPECT_TRUE(rejected_with("2015-01-01Z", "trailing 'Z' marks UTC"));
  EXPECT_TRUE(rejected_with("2015-01-01T00:00:00+01:00", "UTC offset"));
  EXPECT_TRUE(rejected_with("2015-01-01T00:00:00-05:00", "UTC offset"));
}

TEST(Epoch, RejectsOutOfRangeFields) {
  EXPECT_TRUE(rejected_with("2015-13-01", "month 13 is out of range"));
  EXPECT_TRUE(rejected_with("2015-00-10", "month 00 is out of range"));
  EXPECT_TRUE(rejected_with("2015-02-29", "day 29 does not exist in 2015-02"));
  EXPECT_TRUE(rejected_with("2015-04-31T00:00:00", "day 31 does not exist in 2015-04"));
  EXPECT_TRUE(rejected_with("2015-01-00", "day 00 does not exist"));
  EXPECT_TRUE(rejected_with("2015-01-01T24:00:00", "hour 24 is out of range"));
  EXPECT_TRUE(rejected_with("2015-01-01T12:60:00", "minute 60 is out of range"));
  EXPECT_TRUE(rejected_with("2015-01-01T12:00:60", "second 60 is out of range"));
  EXPECT_TRUE(rejected_with("2016-12-31T23:59:60.5", "TT has no leap seconds"));
  EXPECT_NO_THROW(ff::parse_epoch("2016-02-29"));  // leap year
}

TEST(Epoch, RejectionCheckRejectsValidString) {
  // A valid string is not "rejected", and a rejection with another message does not count.
  EXPECT_FALSE(rejected_with("2015-01-01T12:00:00", "expected"));
  EXPECT_FALSE(rejected_with("2015-13-01", "day"));
}

}  // namespace

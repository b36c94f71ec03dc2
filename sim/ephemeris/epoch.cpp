#include "sim/ephemeris/epoch.hpp"

#include <erfa.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sim/units.hpp"

namespace ff {
namespace {

constexpr std::string_view expected_form = "expected YYYY-MM-DD or YYYY-MM-DDThh:mm:ss[.fff] (TT)";

[[noreturn]] void reject(std::string_view iso, std::string_view why) {
  std::string message = "invalid epoch '";
  message += iso;
  message += "': ";
  message += why;
  throw std::invalid_argument(message);
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// True when iso[pos, pos + count) are all decimal digits.
bool digits_at(std::string_view iso, std::size_t pos, std::size_t count) {
  if (pos + count > iso.size()) return false;
  for (std::size_t k = pos; k < pos + count; ++k) {
    if (!is_digit(iso[k])) return false;
  }
  return true;
}

int number_at(std::string_view iso, std::size_t pos, std::size_t count) {
  int value = 0;
  for (std::size_t k = pos; k < pos + count; ++k) value = 10 * value + (iso[k] - '0');
  return value;
}

// Error-free sum (Knuth's two-sum): a + b == sum + error exactly.
void two_sum(double a, double b, double& sum, double& error) {
  sum = a + b;
  const double b_virtual = sum - a;
  error = (a - (sum - b_virtual)) + (b - b_virtual);
}

}  // namespace

Epoch parse_epoch(std::string_view iso) {
  if (!iso.empty() && (iso.back() == 'Z' || iso.back() == 'z')) {
    reject(iso,
           "a trailing 'Z' marks UTC, but epochs are TT; convert to TT "
           "(TT = UTC + (TAI - UTC) + 32.184 s) and drop the 'Z'");
  }
  const bool date_ok = digits_at(iso, 0, 4) && iso.size() >= 10 && iso[4] == '-' && digits_at(iso, 5, 2) &&
                       iso[7] == '-' && digits_at(iso, 8, 2);
  if (!date_ok) reject(iso, expected_form);
  const int year = number_at(iso, 0, 4);
  const int month = number_at(iso, 5, 2);
  const int day = number_at(iso, 8, 2);
  int hour = 0;
  int minute = 0;
  double second = 0.0;
  if (iso.size() > 10) {
    const bool time_ok = iso[10] == 'T' && digits_at(iso, 11, 2) && iso.size() >= 19 && iso[13] == ':' &&
                         digits_at(iso, 14, 2) && iso[16] == ':' && digits_at(iso, 17, 2);
    if (!time_ok) reject(iso, expected_form);
    hour = number_at(iso, 11, 2);
    minute = number_at(iso, 14, 2);
    if (iso.size() > 19) {
      if (iso[19] == '+' || iso[19] == '-') {
        reject(iso, "a UTC offset marks local time, but epochs are TT; convert to TT and drop the offset");
      }
      const bool fraction_ok = iso[19] == '.' && iso.size() > 20 && digits_at(iso, 20, iso.size() - 20);
      if (!fraction_ok) reject(iso, expected_form);
    }
    // from_chars is locale-independent and correctly rounded.
    const char* first = iso.data() + 17;
    const char* last = iso.data() + iso.size();
    const auto [end, error] = std::from_chars(first, last, second, std::chars_format::fixed);
    if (error != std::errc{} || end != last) reject(iso, expected_form);
  }

  double jd_day = 0.0;
  double fraction = 0.0;
  const int status = eraDtf2d("TT", year, month, day, hour, minute, second, &jd_day, &fraction);
  switch (status) {
    case 0: break;
    case -1: reject(iso, "year " + std::to_string(year) + " is out of range");
    case -2: reject(iso, "month " + std::string(iso.substr(5, 2)) + " is out of range 01..12");
    case -3:
      reject(iso, "day " + std::string(iso.substr(8, 2)) + " does not exist in " + std::string(iso.substr(0, 7)));
    case -4: reject(iso, "hour " + std::string(iso.substr(11, 2)) + " is out of range 00..23");
    case -5: reject(iso, "minute " + std::string(iso.substr(14, 2)) + " is out of range 00..59");
    case 2: reject(iso, "second " + std::string(iso.substr(17)) + " is out of range [0, 60): TT has no leap seconds");
    default: reject(iso, "rejected by eraDtf2d (status " + std::to_string(status) + ")");
  }
  // eraDtf2d returns the day's 0h and the fraction of the day; move any whole days that an
  // ERFA version might leave in the second part into the first (exact: integers).
  const double whole = std::floor(fraction);
  return Epoch{jd_day + whole, fraction - whole};
}

std::string format_epoch(const Epoch& epoch, int decimals) {
  if (decimals < 0 || decimals > 9) {
    throw std::invalid_argument("format_epoch: decimals " + std::to_string(decimals) + " is out of range 0..9");
  }
  int year = 0;
  int month = 0;
  int day = 0;
  int hmsf[4] = {0, 0, 0, 0};
  if (eraD2dtf("TT", decimals, epoch.jd1_tt, epoch.jd2_tt, &year, &month, &day, hmsf) < 0) {
    throw std::invalid_argument("format_epoch: Julian date " + std::to_string(epoch.jd1_tt + epoch.jd2_tt) +
                                " cannot be expressed as a calendar date");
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

Epoch epoch_plus_tu(const Epoch& epoch, double t_tu) {
  const double days = t_tu / units::day_tu;
  const double offset_whole = std::round(days);
  const double jd2_whole = std::floor(epoch.jd2_tt);
  // Each difference is exact (a double minus its nearest or lower integer); their sum, in
  // [-0.5, 1.5), is the only rounding (~1e-16 day).
  const double fraction = (days - offset_whole) + (epoch.jd2_tt - jd2_whole);
  // Whole days: exact integer sum, then an error-free addition to jd1 whose error (zero for
  // the usual jd1 = n or n + 0.5) is carried into the fraction.
  double jd1 = 0.0;
  double carry = 0.0;
  two_sum(epoch.jd1_tt, offset_whole + jd2_whole, jd1, carry);
  return Epoch{jd1, fraction + carry};
}

double days_between(const Epoch& from, const Epoch& to) {
  return (to.jd1_tt - from.jd1_tt) + (to.jd2_tt - from.jd2_tt);
}

}  // namespace ff

#include "app/interchange/oem_writer.hpp"

#include <erfa.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace ff::oem {

const char* interpolation_name(Interpolation method) {
  switch (method) {
    case Interpolation::hermite: return "HERMITE";
    case Interpolation::lagrange: return "LAGRANGE";
    case Interpolation::linear: return "LINEAR";
  }
  return "?";
}

namespace {

void append_double(std::string& out, double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, result.ptr);
}

void check_value(const std::string& keyword, const std::string& value) {
  if (value.find_first_of("\r\n") != std::string::npos) {
    throw std::invalid_argument("OEM " + keyword + " must be one line");
  }
}

void keyword(std::string& out, const char* name, const std::string& value) {
  check_value(name, value);
  out += name;
  out += " = ";
  out += value;
  out += '\n';
}

void comments(std::string& out, const std::vector<std::string>& lines) {
  for (const std::string& line : lines) {
    check_value("COMMENT", line);
    out += line.empty() ? "COMMENT\n" : "COMMENT " + line + "\n";
  }
}

void put_digits(char*& out, long long value, int digits) {
  for (int k = digits - 1; k >= 0; --k) {
    out[k] = static_cast<char>('0' + value % 10);
    value /= 10;
  }
  out += digits;
}

// TT epochs, the bulk of every file formflight writes, without ERFA's general date formatter
// (eraD2dtf costs several microseconds a call): the day's 0h and the fraction of the day are
// split exactly, the fraction is rounded to 1 us, and the calendar date of a day is computed
// once (eraJd2cal) for all its samples. The same rounding as eraD2dtf: to nearest, carrying into
// the next day.
std::string tt_text(const Epoch& epoch) {
  static_assert(kEpochDecimals == 6, "tt_text writes microseconds");
  constexpr long long kMicrosecondsPerDay = 86400000000LL;
  const double a = epoch.jd1_tt - 0.5;
  const double whole_a = std::floor(a);
  const double whole_b = std::floor(epoch.jd2_tt);
  double fraction = (a - whole_a) + (epoch.jd2_tt - whole_b);  // in [0, 2)
  double day = whole_a + whole_b;                              // Julian date of the day's 0h, minus 0.5
  if (fraction >= 1.0) {
    fraction -= 1.0;
    day += 1.0;
  }
  long long us = std::llround(fraction * static_cast<double>(kMicrosecondsPerDay));
  if (us >= kMicrosecondsPerDay) {
    us -= kMicrosecondsPerDay;
    day += 1.0;
  }
  thread_local double cached_day = -1e300;
  thread_local int year = 0, month = 0, day_of_month = 0;
  if (day != cached_day) {
    double unused = 0.0;
    if (eraJd2cal(day + 0.5, 0.0, &year, &month, &day_of_month, &unused) != 0 || year < 0 || year > 9999) {
      throw std::invalid_argument("OEM epoch outside the years 0000..9999");
    }
    cached_day = day;
  }
  char text[32];
  char* out = text;
  put_digits(out, year, 4);
  *out++ = '-';
  put_digits(out, month, 2);
  *out++ = '-';
  put_digits(out, day_of_month, 2);
  *out++ = 'T';
  put_digits(out, us / 3600000000LL, 2);
  *out++ = ':';
  put_digits(out, us / 60000000LL % 60, 2);
  *out++ = ':';
  put_digits(out, us / 1000000 % 60, 2);
  *out++ = '.';
  put_digits(out, us % 1000000, 6);
  return std::string(text, out);
}

std::string epoch_text(const Epoch& epoch, TimeScale scale) {
  return scale == TimeScale::tt ? tt_text(epoch) : format_epoch_in(scale, epoch, kEpochDecimals);
}

}  // namespace

void append_sample_line(std::string& out, const Sample& sample, TimeScale scale) {
  out += epoch_text(sample.epoch, scale);
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    append_double(out, sample.r_km[i]);
  }
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    append_double(out, sample.v_kmps[i]);
  }
  out += '\n';
}

std::string kvn_segment_meta(const Segment& s) {
  std::string out;
  if (s.object_name.empty()) throw std::invalid_argument("OEM segment without OBJECT_NAME");
  if (s.samples.empty()) throw std::invalid_argument("OEM segment " + s.object_name + " has no samples");
  out += "\nMETA_START\n";
  comments(out, s.comments);
  keyword(out, "OBJECT_NAME", s.object_name);
  keyword(out, "OBJECT_ID", s.object_id);
  keyword(out, "CENTER_NAME", s.center_name);
  keyword(out, "REF_FRAME", s.ref_frame);
  keyword(out, "TIME_SYSTEM", time_scale_name(s.time_system));
  keyword(out, "START_TIME", epoch_text(s.start_time, s.time_system));
  if (s.useable_start_time) keyword(out, "USEABLE_START_TIME", epoch_text(*s.useable_start_time, s.time_system));
  if (s.useable_stop_time) keyword(out, "USEABLE_STOP_TIME", epoch_text(*s.useable_stop_time, s.time_system));
  keyword(out, "STOP_TIME", epoch_text(s.stop_time, s.time_system));
  if (s.interpolation) {
    keyword(out, "INTERPOLATION", interpolation_name(*s.interpolation));
    keyword(out, "INTERPOLATION_DEGREE", std::to_string(s.interpolation_degree));
  }
  out += "META_STOP\n\n";
  comments(out, s.data_comments);
  return out;
}

std::string kvn_header(const Message& message) {
  if (message.version != "2.0" && message.version != "1.0") {
    throw std::invalid_argument("OEM version must be 2.0 or 1.0, got '" + message.version + "'");
  }
  if (message.segments.empty()) throw std::invalid_argument("an OEM needs at least one segment");
  std::string out;
  keyword(out, "CCSDS_OEM_VERS", message.version);
  comments(out, message.header_comments);
  keyword(out, "CREATION_DATE", message.creation_date);
  keyword(out, "ORIGINATOR", message.originator);
  return out;
}

std::string write_kvn(const Message& message) {
  std::string out = kvn_header(message);
  // About 140 bytes a sample line (a 24-character epoch and six round-trip numbers): reserved at
  // once, so that a 56 MB message is not copied and faulted in again at each doubling.
  std::size_t samples = 0;
  for (const Segment& segment : message.segments) samples += segment.samples.size();
  out.reserve(4096 + 144 * samples);
  for (const Segment& segment : message.segments) {
    out += kvn_segment_meta(segment);
    for (const Sample& sample : segment.samples) append_sample_line(out, sample, segment.time_system);
  }
  return out;
}

}  // namespace ff::oem

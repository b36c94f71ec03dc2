#include "app/interchange/oem_writer.hpp"

#include <charconv>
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

std::string epoch_text(const Epoch& epoch, TimeScale scale) { return format_epoch_in(scale, epoch, kEpochDecimals); }

void write_segment(std::string& out, const Segment& s) {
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
  for (const Sample& sample : s.samples) append_sample_line(out, sample, s.time_system);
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

std::string write_kvn(const Message& message) {
  if (message.version != "2.0" && message.version != "1.0") {
    throw std::invalid_argument("OEM version must be 2.0 or 1.0, got '" + message.version + "'");
  }
  if (message.segments.empty()) throw std::invalid_argument("an OEM needs at least one segment");
  std::string out;
  keyword(out, "CCSDS_OEM_VERS", message.version);
  comments(out, message.header_comments);
  keyword(out, "CREATION_DATE", message.creation_date);
  keyword(out, "ORIGINATOR", message.originator);
  for (const Segment& segment : message.segments) write_segment(out, segment);
  return out;
}

}  // namespace ff::oem

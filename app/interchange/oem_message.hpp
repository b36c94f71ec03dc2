#pragma once
// A CCSDS Orbit Ephemeris Message (CCSDS 502.0-B-2, "Orbit Data Messages", section 5) as data:
// what formflight writes (oem_writer.hpp) and reads (oem_reader.hpp). Only the keyword-value
// notation (KVN) is handled, and only the ephemeris data lines of each segment (no covariance;
// a reader of this module rejects COVARIANCE_START). Epochs are held in TT whatever the file's
// TIME_SYSTEM; lengths in km, velocities in km/s, as in the file.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/ephemeris/time_scale.hpp"
#include "sim/model_config.hpp"
#include "sim/vec3.hpp"

namespace ff::oem {

enum class Interpolation { hermite, lagrange, linear };

struct Sample {
  Epoch epoch;   // TT
  Vec3 r_km;     // X, Y, Z
  Vec3 v_kmps;   // X_DOT, Y_DOT, Z_DOT
  int line = 0;  // 1-based line in the file it was read from (0 when built in memory)
};

struct Segment {
  std::vector<std::string> comments;  // COMMENT lines of the metadata block, without "COMMENT "
  std::string object_name;
  std::string object_id;
  std::string center_name = "EARTH";
  std::string ref_frame = "GCRF";
  TimeScale time_system = TimeScale::tt;
  Epoch start_time;
  Epoch stop_time;
  std::optional<Epoch> useable_start_time;
  std::optional<Epoch> useable_stop_time;
  std::optional<Interpolation> interpolation;
  int interpolation_degree = 0;            // meaningful when interpolation is set
  std::vector<std::string> data_comments;  // COMMENT lines at the start of the data block
  std::vector<Sample> samples;
  int meta_line = 0;  // line of META_START in the file (0 when built in memory)
  // Where each metadata keyword was read (keyword, 1-based line), for errors found after reading.
  std::vector<std::pair<std::string, int>> keyword_lines;
  int line_of(const std::string& keyword) const {
    for (const auto& [name, line] : keyword_lines)
      if (name == keyword) return line;
    return meta_line;
  }
};

struct Message {
  std::string version = "2.0";  // CCSDS_OEM_VERS: "2.0" (502.0-B-2) or "1.0" (502.0-B-1)
  std::vector<std::string> header_comments;
  std::string creation_date;  // as written (an epoch in UTC by the standard)
  std::string originator;
  std::vector<Segment> segments;
};

const char* interpolation_name(Interpolation method);

}  // namespace ff::oem

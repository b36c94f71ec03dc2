#pragma once
// Reads an OEM in KVN (CCSDS 502.0-B-2 section 5.2, and version 1.0 of 502.0-B-1) into
// oem_message.hpp's types. The reader is strict: every departure from the standard's layout that
// it can see is an OemError "FILE:LINE:COL: what is wrong", with the column of the offending
// token. It checks
//   - the header: CCSDS_OEM_VERS first ("1.0" or "2.0"), then COMMENT lines, CREATION_DATE and
//     ORIGINATOR, each once, in that order;
//   - each metadata block (META_START .. META_STOP): the keywords of the standard's table 5-3 in
//     its order, each at most once, the mandatory ones present (OBJECT_NAME, OBJECT_ID,
//     CENTER_NAME, REF_FRAME, TIME_SYSTEM, START_TIME, STOP_TIME), a REF_FRAME and TIME_SYSTEM
//     that formflight can convert (frames: GCRF, ICRF, EME2000 and the ITRF realisations;
//     time systems: TT, TAI, GPS, UTC, TDB), dates that exist, STOP_TIME >= START_TIME, useable
//     times inside them, INTERPOLATION one of HERMITE, LAGRANGE, LINEAR with an
//     INTERPOLATION_DEGREE of 1..32;
//   - each data block: data COMMENT lines only before the first sample, seven numbers a line
//     (ten in version 2.0 when accelerations follow; they are read and dropped), finite
//     numbers, epochs strictly increasing and inside START_TIME..STOP_TIME, at least one sample.
//   - size: lines of at most kMaxLineBytes, files of at most kMaxFileBytes.
// Covariance blocks are not read (COVARIANCE_START is an error that says so).
#include <filesystem>
#include <string>
#include <string_view>

#include "app/interchange/oem_message.hpp"
#include "sim/source_error.hpp"

namespace ff::oem {

inline constexpr std::size_t kMaxLineBytes = 1024;
inline constexpr std::uintmax_t kMaxFileBytes = std::uintmax_t{1} << 30;  // 1 GiB

class OemError : public SourceError {
 public:
  using SourceError::SourceError;
};

// source_name is the file name used in messages.
Message read_kvn(std::string_view text, const std::string& source_name);
// Reads a file (refusing one over kMaxFileBytes before reading it). Throws OemError.
Message read_file(const std::filesystem::path& path);

// The reference frames the reader accepts; is_earth_fixed_frame: the ITRF names.
bool is_known_frame(std::string_view ref_frame);
bool is_earth_fixed_frame(std::string_view ref_frame);

}  // namespace ff::oem

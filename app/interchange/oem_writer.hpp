#pragma once
// Writes an OEM (oem_message.hpp) as KVN text, CCSDS 502.0-B-2 section 5.2 for version "2.0" and
// 502.0-B-1 for "1.0". The layout, keyword by keyword:
//   header:   CCSDS_OEM_VERS, COMMENT lines, CREATION_DATE, ORIGINATOR
//   per segment: META_START, COMMENT lines, OBJECT_NAME, OBJECT_ID, CENTER_NAME, REF_FRAME,
//             TIME_SYSTEM, START_TIME, [USEABLE_START_TIME, USEABLE_STOP_TIME,] STOP_TIME,
//             [INTERPOLATION, INTERPOLATION_DEGREE,] META_STOP, data COMMENT lines, then one line
//             per sample: "EPOCH X Y Z X_DOT Y_DOT Z_DOT".
// Epochs are written in the segment's TIME_SYSTEM with kEpochDecimals digits of the second;
// numbers as the shortest decimal that reads back to the same double (std::to_chars), so a
// reader gets the written doubles bit for bit and equal messages give equal bytes.
#include <string>

#include "app/interchange/oem_message.hpp"

namespace ff::oem {

// 1 us: the rounding of an epoch moves a sample by at most 0.5 us, under 4 mm of orbital motion.
inline constexpr int kEpochDecimals = 6;

// Throws std::invalid_argument for a message the standard forbids (no segment, a segment without
// samples, a version other than "2.0" and "1.0", an empty OBJECT_NAME, a value with a line break).
std::string write_kvn(const Message& message);

// The pieces of write_kvn, for writers that format the data lines as the samples arrive: the
// message is kvn_header, then for each segment kvn_segment_meta and its sample lines, each as
// append_sample_line writes it. The same exceptions as write_kvn.
std::string kvn_header(const Message& message);
std::string kvn_segment_meta(const Segment& segment);
void append_sample_line(std::string& out, const Sample& sample, TimeScale scale);

}  // namespace ff::oem

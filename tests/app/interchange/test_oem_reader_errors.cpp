// Malformed OEM files: each is an OemError at FILE:LINE:COL with a message that says what is
// wrong (app/interchange/oem_reader.hpp); a valid message is the starting point of every case.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/interchange/oem_reader.hpp"
#include "support/temp_files.hpp"

namespace ff::oem {
namespace {

// Line k of the message is element k - 1.
const std::vector<std::string> kValid = {
    "CCSDS_OEM_VERS = 2.0",                            // 1
    "COMMENT a valid message",                         // 2
    "CREATION_DATE = 2015-01-01T00:00:00",             // 3
    "ORIGINATOR = test",                               // 4
    "",                                                // 5
    "META_START",                                      // 6
    "OBJECT_NAME = SAT1",                              // 7
    "OBJECT_ID = FORMFLIGHT-1",                        // 8
    "CENTER_NAME = EARTH",                             // 9
    "REF_FRAME = GCRF",                                // 10
    "TIME_SYSTEM = TT",                                // 11
    "START_TIME = 2015-01-01T00:00:00.000",            // 12
    "STOP_TIME = 2015-01-01T00:20:00.000",             // 13
    "INTERPOLATION = HERMITE",                         // 14
    "INTERPOLATION_DEGREE = 5",                        // 15
    "META_STOP",                                       // 16
    "",                                                // 17
    "2015-01-01T00:00:00.000 7000 0 0 0 7.5 0",        // 18
    "2015-01-01T00:10:00.000 6800 1500 0 -1.6 7.3 0",  // 19
    "2015-01-01T00:20:00.000 6300 2900 0 -3.2 6.8 0",  // 20
};

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

struct Case {
  const char* name;
  int line;                 // the line to change (1-based); 0: none
  const char* replacement;  // the new text of that line; nullptr: delete the line
  const char* where;        // expected "LINE:COL"
  const char* message;      // expected part of the message
};

const std::vector<Case> kCases = {
    {"version keyword missing", 1, "COMMENT no version", "1:1", "CCSDS_OEM_VERS"},
    {"unsupported version", 1, "CCSDS_OEM_VERS = 3.0", "1:18", "not supported"},
    {"creation date missing", 3, nullptr, "3:1", "ORIGINATOR must follow CREATION_DATE"},
    {"originator missing", 4, nullptr, "5:1", "lacks ORIGINATOR"},
    {"bad creation date", 3, "CREATION_DATE = 2015-13-01T00:00:00", "3:17", "month 13"},
    {"header keyword unknown", 4, "ORIGINATER = test", "4:1", "unexpected keyword ORIGINATER"},
    {"comment after creation date", 4, "COMMENT late", "4:1", "before CREATION_DATE"},
    {"object name missing", 7, nullptr, "7:1", "missing OBJECT_NAME"},
    {"center name missing", 9, nullptr, "9:1", "missing CENTER_NAME"},
    {"time system missing", 11, nullptr, "11:1", "missing TIME_SYSTEM"},
    {"stop time missing", 13, nullptr, "13:1", "missing STOP_TIME"},
    {"reference frame missing", 10, "TIME_SYSTEM = TT", "10:1", "missing REF_FRAME before TIME_SYSTEM"},
    {"keyword early", 8, "CENTER_NAME = EARTH", "8:1", "missing OBJECT_ID before CENTER_NAME"},
    {"keyword out of order", 14, "USEABLE_START_TIME = 2015-01-01T00:00:00", "14:1", "out of order"},
    {"keyword twice", 14, "STOP_TIME = 2015-01-01T00:20:00.000", "14:1", "given twice"},
    {"unknown frame", 10, "REF_FRAME = MARS_FIXED", "10:13", "unknown or unsupported REF_FRAME"},
    {"unknown time system", 11, "TIME_SYSTEM = UT1", "11:15", "unknown or unsupported TIME_SYSTEM"},
    {"bad start date", 12, "START_TIME = 2015-02-30T00:00:00", "12:14", "does not exist"},
    {"bad hour", 13, "STOP_TIME = 2015-01-01T25:00:00", "13:13", "hour 25"},
    {"garbled date", 12, "START_TIME = 2015/01/01 00:00:00", "12:14", "expected YYYY-MM-DD"},
    {"stop before start", 13, "STOP_TIME = 2014-12-31T00:00:00", "13:13", "before START_TIME"},
    {"unknown interpolation", 14, "INTERPOLATION = SPLINE", "14:17", "unknown INTERPOLATION"},
    {"bad degree", 15, "INTERPOLATION_DEGREE = five", "15:24", "integer in 1..32"},
    {"unknown metadata keyword", 14, "INTERPOLATION_METHOD = HERMITE", "14:1", "unknown keyword"},
    {"meta stop missing", 16, "2015-01-01T00:00:00.000 7000 0 0 0 7.5 0", "16:1", "expected 'KEYWORD = value'"},
    {"truncated data line", 19, "2015-01-01T00:10:00.000 6800 1500", "19:34", "got 3 fields"},
    {"eight fields", 19, "2015-01-01T00:10:00.000 6800 1500 0 -1.6 7.3 0 1", "19:48", "got 8"},
    {"not a number", 19, "2015-01-01T00:10:00.000 6800 15OO 0 -1.6 7.3 0", "19:30", "'15OO' is not a finite number"},
    {"non-finite number", 19, "2015-01-01T00:10:00.000 6800 nan 0 -1.6 7.3 0", "19:30", "not a finite number"},
    {"epochs not increasing", 20, "2015-01-01T00:05:00.000 6300 2900 0 -3.2 6.8 0", "20:1", "does not follow"},
    {"repeated epoch", 20, "2015-01-01T00:10:00.000 6300 2900 0 -3.2 6.8 0", "20:1", "does not follow"},
    {"sample after stop time", 20, "2015-01-01T00:30:00.000 6300 2900 0 -3.2 6.8 0", "20:1", "outside START_TIME"},
    {"comment between samples", 19, "COMMENT late", "19:1", "before the first sample"},
    {"covariance", 20, "COVARIANCE_START", "20:1", "covariance blocks are not supported"},
    {"control character", 7, "OBJECT_NAME = SAT\x01", "7:18", "not printable ASCII"},
    {"keyword without value", 8, "OBJECT_ID =", "8:12", "has no value"},
    {"GCRF in version 1.0", 1, "CCSDS_OEM_VERS = 1.0", "10:13", "not defined in OEM version 1.0"},
};

TEST(OemReaderErrors, EveryMalformedMessageIsReportedAtItsPosition) {
  ASSERT_NO_THROW(read_kvn(joined(kValid), "valid.oem"));
  for (const Case& c : kCases) {
    std::vector<std::string> lines = kValid;
    if (c.line > 0) {
      if (c.replacement) lines[static_cast<std::size_t>(c.line - 1)] = c.replacement;
      else lines.erase(lines.begin() + (c.line - 1));
    }
    try {
      read_kvn(joined(lines), "bad.oem");
      ADD_FAILURE() << c.name << ": no error";
    } catch (const OemError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(std::string("bad.oem:") + c.where + ": ", 0), 0u) << c.name << ": " << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << c.name << ": " << what;
    }
  }
  EXPECT_GE(kCases.size(), 20u);
}

TEST(OemReaderErrors, EmptyTruncatedAndOversizedInputs) {
  const auto where = [](const std::string& text) {
    try {
      read_kvn(text, "f.oem");
    } catch (const OemError& e) {
      return std::to_string(e.line()) + ":" + std::to_string(e.column()) + " " + e.message();
    }
    return std::string("no error");
  };
  EXPECT_EQ(where("").substr(0, 4), "1:1 ");
  // Cut after the metadata: the segment has no samples.
  std::vector<std::string> head(kValid.begin(), kValid.begin() + 16);
  EXPECT_NE(where(joined(head)).find("no data lines"), std::string::npos);
  // Cut inside the metadata.
  std::vector<std::string> inside(kValid.begin(), kValid.begin() + 12);
  EXPECT_NE(where(joined(inside)).find("end of file inside a metadata block"), std::string::npos);
  // A line over the limit.
  std::vector<std::string> long_line = kValid;
  long_line[1] = "COMMENT " + std::string(kMaxLineBytes, 'x');
  EXPECT_EQ(where(joined(long_line)).substr(0, 7), "2:1025 ");
  // No segment at all.
  std::vector<std::string> header(kValid.begin(), kValid.begin() + 4);
  EXPECT_NE(where(joined(header)).find("no segment"), std::string::npos);
}

TEST(OemReaderErrors, HugeFileIsRefusedBeforeReading) {
  test::TempDir dir;
  const auto path = dir / "huge.oem";
  { std::ofstream(path) << joined(kValid); }
  std::filesystem::resize_file(path, kMaxFileBytes + 1);  // sparse: costs no disk
  try {
    read_file(path);
    ADD_FAILURE() << "no error";
  } catch (const OemError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(std::string(e.what()).find("over the reader's limit"), std::string::npos) << e.what();
  }
}

TEST(OemReaderErrors, DayOfYearDatesAndAccelerationsAreRead) {
  std::vector<std::string> lines = kValid;
  lines[11] = "START_TIME = 2015-001T00:00:00";
  lines[18] = "2015-01-01T00:10:00.000 6800 1500 0 -1.6 7.3 0 -0.008 -0.002 0";
  const Message m = read_kvn(joined(lines), "doy.oem");
  EXPECT_EQ(m.segments[0].samples.size(), 3u);
  EXPECT_EQ(m.segments[0].samples[1].r_km.y(), 1500.0);
}

}  // namespace
}  // namespace ff::oem

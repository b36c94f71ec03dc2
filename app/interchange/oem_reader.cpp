#include "app/interchange/oem_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "sim/ephemeris/epoch.hpp"

namespace ff::oem {

namespace {

constexpr std::array<std::string_view, 4> kEarthFixedFrames = {"ITRF2000", "ITRF-93", "ITRF-97", "ITRF"};
constexpr std::array<std::string_view, 3> kInertialFrames = {"GCRF", "ICRF", "EME2000"};

// Metadata keywords in the order of CCSDS 502.0-B-2 table 5-3, and whether each is mandatory.
struct MetaKeyword {
  std::string_view name;
  bool mandatory;
};
constexpr std::array<MetaKeyword, 13> kMetaKeywords = {{
    {"OBJECT_NAME", true},
    {"OBJECT_ID", true},
    {"CENTER_NAME", true},
    {"REF_FRAME", true},
    {"REF_FRAME_EPOCH", false},
    {"TIME_SYSTEM", true},
    {"START_TIME", true},
    {"USEABLE_START_TIME", false},
    {"USEABLE_STOP_TIME", false},
    {"STOP_TIME", true},
    {"INTERPOLATION", false},
    {"INTERPOLATION_DEGREE", false},
    {"META_STOP", true},
}};

struct Line {
  int number = 0;
  std::string_view text;  // without the line break and the trailing blanks
  int indent = 0;         // 0-based offset of the first non-blank character
};

bool is_blank(char c) { return c == ' ' || c == '\t'; }

class Reader {
 public:
  Reader(std::string_view text, std::string source) : text_(text), source_(std::move(source)) {}

  Message read() {
    Message m;
    read_header(m);
    while (next_content()) {
      const Line line = current_;
      const std::string_view word = first_word(line);
      if (word == "COVARIANCE_START") fail(line, 1, "covariance blocks are not supported by this reader");
      if (word != "META_START") fail(line, 1, "expected META_START (a new segment), got '" + std::string(word) + "'");
      advance();
      m.segments.push_back(read_segment(line.number, m.version));
    }
    if (m.segments.empty()) fail_at(last_line_ + 1, 1, "the message has no segment (META_START expected)");
    return m;
  }

 private:
  [[noreturn]] void fail_at(int line, int column, const std::string& message) const {
    throw OemError(source_, line, column, message);
  }
  [[noreturn]] void fail(const Line& line, int column, const std::string& message) const {
    fail_at(line.number, line.indent + column, message);
  }

  // Reads the next line into current_; false at the end of the text.
  bool fetch() {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view raw = text_.substr(pos_, end - pos_);
    pos_ = end + 1;
    ++last_line_;
    if (raw.size() > kMaxLineBytes) {
      fail_at(last_line_, static_cast<int>(kMaxLineBytes) + 1,
              "line longer than " + std::to_string(kMaxLineBytes) + " bytes");
    }
    if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
    for (std::size_t k = 0; k < raw.size(); ++k) {
      const unsigned char c = static_cast<unsigned char>(raw[k]);
      if ((c < 0x20 && c != '\t') || c >= 0x7f) {
        fail_at(last_line_, static_cast<int>(k) + 1, "character 0x" + hex(c) + " is not printable ASCII");
      }
    }
    while (!raw.empty() && is_blank(raw.back())) raw.remove_suffix(1);
    int indent = 0;
    while (indent < static_cast<int>(raw.size()) && is_blank(raw[static_cast<std::size_t>(indent)])) ++indent;
    current_ = Line{last_line_, raw.substr(static_cast<std::size_t>(indent)), indent};
    has_current_ = true;
    return true;
  }
  static std::string hex(unsigned char c) {
    const char* digits = "0123456789abcdef";
    return {digits[c >> 4], digits[c & 15]};
  }

  // Makes current_ the next non-blank line (keeps it if it is already one); false at the end.
  bool next_content() {
    if (has_current_ && !current_.text.empty()) return true;
    while (fetch()) {
      if (!current_.text.empty()) return true;
    }
    has_current_ = false;
    return false;
  }
  void advance() { has_current_ = false; }

  static std::string_view first_word(const Line& line) {
    const std::size_t end = line.text.find_first_of(" \t=");
    return line.text.substr(0, end);
  }
  static bool is_comment(const Line& line) {
    return line.text.rfind("COMMENT", 0) == 0 && (line.text.size() == 7 || is_blank(line.text[7]));
  }
  static std::string comment_text(const Line& line) {
    std::string_view rest = line.text.substr(7);
    while (!rest.empty() && is_blank(rest.front())) rest.remove_prefix(1);
    return std::string(rest);
  }

  struct KeyValue {
    std::string_view key, value;
    int value_column = 1;  // 1-based, relative to the line's first non-blank character
  };
  KeyValue key_value(const Line& line) const {
    const std::size_t equals = line.text.find('=');
    if (equals == std::string_view::npos) {
      fail(line, 1, "expected 'KEYWORD = value', got '" + std::string(line.text.substr(0, 40)) + "'");
    }
    std::string_view key = line.text.substr(0, equals);
    while (!key.empty() && is_blank(key.back())) key.remove_suffix(1);
    std::size_t v = equals + 1;
    while (v < line.text.size() && is_blank(line.text[v])) ++v;
    KeyValue kv{key, line.text.substr(v), static_cast<int>(v) + 1};
    if (key.empty()) fail(line, 1, "a keyword is missing before '='");
    if (kv.value.empty()) fail(line, static_cast<int>(equals) + 2, std::string(key) + " has no value");
    return kv;
  }

  Epoch epoch(const Line& line, int column, std::string_view text, TimeScale scale) const {
    // YYYY-MM-DDThh:mm:ss[.d+][Z] or YYYY-DDDThh:mm:ss[.d+][Z] (502.0-B-2 section 7.5.10).
    const auto bad = [&](const std::string& why) {
      fail(line, column, "invalid epoch '" + std::string(text) + "': " + why);
    };
    std::string_view s = text;
    if (!s.empty() && s.back() == 'Z') s.remove_suffix(1);
    const auto digits = [&](std::size_t at, std::size_t count) {
      if (at + count > s.size()) return false;
      return std::all_of(s.begin() + static_cast<long>(at), s.begin() + static_cast<long>(at + count),
                         [](char c) { return c >= '0' && c <= '9'; });
    };
    const auto number = [&](std::size_t at, std::size_t count) {
      int value = 0;
      for (std::size_t k = at; k < at + count; ++k) value = 10 * value + (s[k] - '0');
      return value;
    };
    const std::string form = "expected YYYY-MM-DDThh:mm:ss[.fff] or YYYY-DDDThh:mm:ss[.fff]";
    if (!digits(0, 4) || s.size() < 5 || s[4] != '-') bad(form);
    const int year = number(0, 4);
    int month = 0;
    int day = 0;
    std::size_t t = 0;
    if (s.size() > 7 && digits(5, 2) && s[7] == '-' && digits(8, 2)) {
      month = number(5, 2);
      day = number(8, 2);
      t = 10;
    } else if (digits(5, 3) && (s.size() == 8 || s[8] == 'T')) {
      const int day_of_year = number(5, 3);
      const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
      if (day_of_year < 1 || day_of_year > (leap ? 366 : 365)) bad("day of year " + std::to_string(day_of_year));
      constexpr std::array<int, 12> lengths = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
      int remaining = day_of_year;
      month = 1;
      for (int length : lengths) {
        const int days = length + (month == 2 && leap ? 1 : 0);
        if (remaining <= days) break;
        remaining -= days;
        ++month;
      }
      day = remaining;
      t = 8;
    } else {
      bad(form);
    }
    int hour = 0;
    int minute = 0;
    double second = 0.0;
    if (s.size() > t) {
      if (s[t] != 'T' || !digits(t + 1, 2) || s.size() < t + 9 || s[t + 3] != ':' || !digits(t + 4, 2) ||
          s[t + 6] != ':' || !digits(t + 7, 2)) {
        bad(form);
      }
      hour = number(t + 1, 2);
      minute = number(t + 4, 2);
      const char* first = s.data() + t + 7;
      const char* last = s.data() + s.size();
      if (s.size() > t + 9 && (s[t + 9] != '.' || s.size() == t + 10 || !digits(t + 10, s.size() - t - 10))) bad(form);
      const auto [end, error] = std::from_chars(first, last, second, std::chars_format::fixed);
      if (error != std::errc{} || end != last) bad(form);
    }
    try {
      return tt_from_calendar(scale, year, month, day, hour, minute, second);
    } catch (const std::invalid_argument& e) {
      bad(e.what());
    }
    return {};
  }

  void read_header(Message& m) {
    if (!next_content()) fail_at(1, 1, "empty file: expected CCSDS_OEM_VERS");
    Line line = current_;
    if (first_word(line) != "CCSDS_OEM_VERS") {
      fail(line, 1, "the first keyword must be CCSDS_OEM_VERS, got '" + std::string(first_word(line)) + "'");
    }
    KeyValue kv = key_value(line);
    if (kv.value != "2.0" && kv.value != "1.0") {
      fail(line, kv.value_column, "CCSDS_OEM_VERS " + std::string(kv.value) + " is not supported (1.0 or 2.0)");
    }
    m.version = std::string(kv.value);
    advance();
    bool creation = false;
    bool originator = false;
    while (next_content()) {
      line = current_;
      if (is_comment(line)) {
        if (creation) fail(line, 1, "COMMENT in the header must come before CREATION_DATE");
        m.header_comments.push_back(comment_text(line));
        advance();
        continue;
      }
      if (first_word(line) == "META_START") break;
      kv = key_value(line);
      if (kv.key == "CREATION_DATE") {
        if (creation) fail(line, 1, "CREATION_DATE is given twice");
        epoch(line, kv.value_column, kv.value, TimeScale::utc);
        m.creation_date = std::string(kv.value);
        creation = true;
      } else if (kv.key == "ORIGINATOR") {
        if (!creation) fail(line, 1, "ORIGINATOR must follow CREATION_DATE");
        if (originator) fail(line, 1, "ORIGINATOR is given twice");
        m.originator = std::string(kv.value);
        originator = true;
      } else {
        fail(line, 1, "unexpected keyword " + std::string(kv.key) + " in the OEM header");
      }
      advance();
    }
    if (!creation) fail_at(last_line_ + (has_current_ ? 0 : 1), 1, "the header lacks CREATION_DATE");
    if (!originator) fail_at(last_line_ + (has_current_ ? 0 : 1), 1, "the header lacks ORIGINATOR");
  }

  Segment read_segment(int meta_line, const std::string& version) {
    Segment s;
    s.meta_line = meta_line;
    std::size_t next_keyword = 0;  // index into kMetaKeywords of the earliest keyword still allowed
    std::vector<bool> seen(kMetaKeywords.size(), false);
    std::optional<TimeScale> scale;
    // Epoch values wait for TIME_SYSTEM (which precedes them in order, so this holds no state long).
    while (true) {
      if (!next_content()) fail_at(last_line_ + 1, 1, "end of file inside a metadata block (META_STOP expected)");
      const Line line = current_;
      advance();
      if (is_comment(line)) {
        if (next_keyword != 0) fail(line, 1, "COMMENT in the metadata must come before OBJECT_NAME");
        s.comments.push_back(comment_text(line));
        continue;
      }
      const bool stop = first_word(line) == "META_STOP";
      const KeyValue kv = stop ? KeyValue{"META_STOP", "", 1} : key_value(line);
      const auto found = std::find_if(kMetaKeywords.begin(), kMetaKeywords.end(),
                                      [&](const MetaKeyword& k) { return k.name == kv.key; });
      if (found == kMetaKeywords.end()) {
        fail(line, 1, "unknown keyword " + std::string(kv.key) + " in an OEM metadata block");
      }
      const std::size_t index = static_cast<std::size_t>(found - kMetaKeywords.begin());
      if (seen[index]) fail(line, 1, std::string(kv.key) + " is given twice");
      if (index < next_keyword) {
        fail(line, 1,
             std::string(kv.key) + " is out of order (it must come before " +
                 std::string(kMetaKeywords[next_keyword - 1].name) + ")");
      }
      for (std::size_t k = next_keyword; k < index; ++k) {
        if (kMetaKeywords[k].mandatory) {
          fail(line, 1, "missing " + std::string(kMetaKeywords[k].name) + " before " + std::string(kv.key));
        }
      }
      seen[index] = true;
      next_keyword = index + 1;
      if (stop) break;
      s.keyword_lines.emplace_back(std::string(kv.key), line.number);
      const std::string value(kv.value);
      const int col = kv.value_column;
      if (kv.key == "OBJECT_NAME") {
        s.object_name = value;
      } else if (kv.key == "OBJECT_ID") {
        s.object_id = value;
      } else if (kv.key == "CENTER_NAME") {
        s.center_name = value;
      } else if (kv.key == "REF_FRAME") {
        if (!is_known_frame(value)) {
          fail(line, col,
               "unknown or unsupported REF_FRAME '" + value +
                   "' (this reader takes GCRF, ICRF, EME2000, ITRF2000, ITRF-93, ITRF-97)");
        }
        if (version == "1.0" && value == "GCRF") fail(line, col, "REF_FRAME GCRF is not defined in OEM version 1.0");
        s.ref_frame = value;
      } else if (kv.key == "REF_FRAME_EPOCH") {
        fail(line, 1, "REF_FRAME_EPOCH is only meaningful for frames of date, which this reader does not take");
      } else if (kv.key == "TIME_SYSTEM") {
        scale = time_scale_from_name(value);
        if (!scale) fail(line, col, "unknown or unsupported TIME_SYSTEM '" + value + "' (TT, TAI, GPS, UTC, TDB)");
        s.time_system = *scale;
      } else if (kv.key == "START_TIME") {
        s.start_time = epoch(line, col, kv.value, *scale);
      } else if (kv.key == "USEABLE_START_TIME") {
        s.useable_start_time = epoch(line, col, kv.value, *scale);
        if (days_between(s.start_time, *s.useable_start_time) < 0.0)
          fail(line, col, "USEABLE_START_TIME is before START_TIME");
      } else if (kv.key == "USEABLE_STOP_TIME") {
        s.useable_stop_time = epoch(line, col, kv.value, *scale);
        if (s.useable_start_time && days_between(*s.useable_start_time, *s.useable_stop_time) < 0.0)
          fail(line, col, "USEABLE_STOP_TIME is before USEABLE_START_TIME");
      } else if (kv.key == "STOP_TIME") {
        s.stop_time = epoch(line, col, kv.value, *scale);
        if (days_between(s.start_time, s.stop_time) < 0.0) fail(line, col, "STOP_TIME is before START_TIME");
        if (s.useable_stop_time && days_between(*s.useable_stop_time, s.stop_time) < 0.0)
          fail(line, col, "USEABLE_STOP_TIME is after STOP_TIME");
      } else if (kv.key == "INTERPOLATION") {
        if (value == "HERMITE") s.interpolation = Interpolation::hermite;
        else if (value == "LAGRANGE") s.interpolation = Interpolation::lagrange;
        else if (value == "LINEAR") s.interpolation = Interpolation::linear;
        else fail(line, col, "unknown INTERPOLATION '" + value + "' (HERMITE, LAGRANGE, LINEAR)");
      } else if (kv.key == "INTERPOLATION_DEGREE") {
        int degree = 0;
        const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), degree);
        if (error != std::errc{} || end != value.data() + value.size() || degree < 1 || degree > 32) {
          fail(line, col, "INTERPOLATION_DEGREE must be an integer in 1..32, got '" + value + "'");
        }
        if (!s.interpolation) fail(line, 1, "INTERPOLATION_DEGREE without INTERPOLATION");
        s.interpolation_degree = degree;
      }
    }
    if (s.interpolation && s.interpolation_degree == 0) {
      fail_at(last_line_, 1, "INTERPOLATION without INTERPOLATION_DEGREE");
    }
    read_data(s, version);
    return s;
  }

  void read_data(Segment& s, const std::string& version) {
    const std::size_t max_fields = version == "2.0" ? 10 : 7;
    while (next_content()) {
      const Line line = current_;
      const std::string_view word = first_word(line);
      if (word == "META_START" || word == "COVARIANCE_START") break;
      advance();
      if (is_comment(line)) {
        if (!s.samples.empty()) fail(line, 1, "COMMENT in the data must come before the first sample");
        s.data_comments.push_back(comment_text(line));
        continue;
      }
      // Fields separated by blanks.
      std::array<std::string_view, 11> fields{};
      std::array<int, 11> columns{};
      std::size_t count = 0;
      std::size_t k = 0;
      while (k < line.text.size()) {
        while (k < line.text.size() && is_blank(line.text[k])) ++k;
        if (k >= line.text.size()) break;
        const std::size_t begin = k;
        while (k < line.text.size() && !is_blank(line.text[k])) ++k;
        if (count == fields.size()) fail(line, static_cast<int>(begin) + 1, "too many fields on a data line");
        fields[count] = line.text.substr(begin, k - begin);
        columns[count] = static_cast<int>(begin) + 1;
        ++count;
      }
      if (count < 7) {
        fail(line, static_cast<int>(line.text.size()) + 1,
             "a data line needs an epoch and 6 numbers (X Y Z X_DOT Y_DOT Z_DOT), got " + std::to_string(count) +
                 " fields");
      }
      if (count != 7 && count != max_fields) {
        fail(line, columns[7],
             "a data line has 7 fields (10 with accelerations in version 2.0), got " + std::to_string(count));
      }
      Sample sample;
      sample.line = line.number;
      sample.epoch = epoch(line, columns[0], fields[0], s.time_system);
      for (std::size_t f = 1; f < count; ++f) {
        double x = 0.0;
        const char* first = fields[f].data();
        const char* last = first + fields[f].size();
        if (*first == '+') ++first;
        const auto [end, error] = std::from_chars(first, last, x);
        if (error != std::errc{} || end != last || !std::isfinite(x)) {
          std::string message(1, '\'');
          message.append(fields[f]).append("' is not a finite number");
          fail(line, columns[f], message);
        }
        if (f <= 3) sample.r_km[static_cast<int>(f - 1)] = x;
        else if (f <= 6) sample.v_kmps[static_cast<int>(f - 4)] = x;
      }
      if (days_between(s.start_time, sample.epoch) < 0.0 || days_between(sample.epoch, s.stop_time) < 0.0) {
        fail(line, columns[0], "epoch " + std::string(fields[0]) + " is outside START_TIME..STOP_TIME");
      }
      if (!s.samples.empty() && !(days_between(s.samples.back().epoch, sample.epoch) > 0.0)) {
        fail(line, columns[0],
             "epoch " + std::string(fields[0]) + " does not follow the previous sample's (line " +
                 std::to_string(s.samples.back().line) + ")");
      }
      s.samples.push_back(sample);
    }
    if (s.samples.empty())
      fail_at(last_line_ + (has_current_ ? 0 : 1), 1, "segment " + s.object_name + " has no data lines");
  }

  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
  int last_line_ = 0;
  Line current_;
  bool has_current_ = false;
};

}  // namespace

bool is_earth_fixed_frame(std::string_view ref_frame) {
  return std::find(kEarthFixedFrames.begin(), kEarthFixedFrames.end(), ref_frame) != kEarthFixedFrames.end();
}

bool is_known_frame(std::string_view ref_frame) {
  return is_earth_fixed_frame(ref_frame) ||
         std::find(kInertialFrames.begin(), kInertialFrames.end(), ref_frame) != kInertialFrames.end();
}

Message read_kvn(std::string_view text, const std::string& source_name) { return Reader(text, source_name).read(); }

Message read_file(const std::filesystem::path& path) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) throw OemError(path.string(), 1, 1, "cannot open the OEM file: " + error.message());
  if (size > kMaxFileBytes) {
    throw OemError(
        path.string(), 1, 1,
        "the file has " + std::to_string(size) + " bytes, over the reader's limit of " + std::to_string(kMaxFileBytes));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw OemError(path.string(), 1, 1, "cannot open the OEM file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw OemError(path.string(), 1, 1, "cannot read the OEM file");
  return read_kvn(text.str(), path.string());
}

}  // namespace ff::oem

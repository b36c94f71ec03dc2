#pragma once
// A minimal JSON writer for the tool's own outputs: keys in the order written, numbers in
// their shortest exact form, non-finite numbers as null, two-space indentation. Deterministic.
#include <string>
#include <string_view>
#include <vector>

namespace ff {

class JsonWriter {
 public:
  JsonWriter& begin_object(std::string_view key = {});
  JsonWriter& end_object();
  JsonWriter& begin_array(std::string_view key = {});
  JsonWriter& end_array();
  JsonWriter& value(std::string_view key, double number);
  JsonWriter& value(std::string_view key, long long number);
  JsonWriter& value(std::string_view key, int number) { return value(key, static_cast<long long>(number)); }
  JsonWriter& value(std::string_view key, unsigned long long number);
  JsonWriter& value(std::string_view key, bool flag);
  JsonWriter& value(std::string_view key, std::string_view text);
  JsonWriter& value(std::string_view key, const char* text) { return value(key, std::string_view(text)); }
  JsonWriter& null(std::string_view key);
  // The finished document (with a trailing newline).
  std::string str() const { return out_ + "\n"; }

 private:
  void key_prefix(std::string_view key);
  void append_string(std::string_view text);
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written yet
};

}  // namespace ff

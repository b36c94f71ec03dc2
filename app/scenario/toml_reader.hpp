#pragma once
// A checked reader over toml++ tables, used by the scenario parser. Every lookup verifies the
// value's type and rejects NaN and infinities; every failure throws ScenarioError at the
// offending value's line:column. A TableReader declares the valid keys of its table up front
// and rejects any other key at construction (with a "did you mean" suggestion, or the list of
// valid keys), so a misspelt key can never be silently ignored.
//
// Errors are collected so that a file's mistakes are all reported at once (docs/SCENARIOS.md):
// a bad key is recorded and read as absent (its default applies), and the checks of a value
// already reported are skipped, so one mistake gives one message, not a cascade. A check that
// cannot go on throws; Source::attempt records it and the reader goes on with the next check.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "sim/source_error.hpp"
#include "sim/vec3.hpp"

namespace ff::scenario_toml {

// 1-based line and column in the scenario text.
struct Position {
  int line = 1;
  int column = 1;
};

// Where a node or key starts (1:1 when toml++ does not know it).
Position position_of(const toml::node& node);
Position position_of(const toml::key& key);
Position position_of(const toml::source_position& p);
// Whether a comes before b in reading order; the later of two positions.
bool before(Position a, Position b);
Position later_of(Position a, Position b);

// The text being read. Names the source in error messages and converts single nodes.
// `what` in each function names the value in messages, e.g. "thrust.terms[2]".
class Source {
 public:
  explicit Source(std::string name) : name_(std::move(name)), errors_(name_) {}
  const std::string& name() const { return name_; }

  // Runs `check`; a located error it throws is recorded and false returned (a follow-on error
  // of a value already reported is dropped).
  template <class Check>
  bool attempt(Check&& check) const {
    try {
      check();
      return true;
    } catch (const FollowOnError&) {
      return false;
    } catch (const SourceError& e) {
      errors_.add(e);
      return false;
    }
  }
  void record(const SourceError& e) const { errors_.add(e); }
  bool has_errors() const { return !errors_.empty(); }
  // Throws every recorded error as one ScenarioError (in file order, at most 20).
  void throw_if_errors() const;

  // Thrown instead of an error about a value whose own error was already recorded.
  struct FollowOnError {};

  [[noreturn]] void fail(Position at, const std::string& message) const;
  [[noreturn]] void fail(const toml::node& at, const std::string& message) const;

  // An integer or a float, finite.
  double number(const toml::node& node, std::string_view what) const;
  // An integer (a float such as 2.0 is rejected: counts and indices are whole by type).
  std::int64_t integer(const toml::node& node, std::string_view what) const;
  // An integer within [lo, hi], as an int.
  int integer_in(const toml::node& node, std::string_view what, int lo, int hi) const;
  bool boolean(const toml::node& node, std::string_view what) const;
  std::string string(const toml::node& node, std::string_view what) const;
  const toml::array& array(const toml::node& node, std::string_view what) const;
  const toml::table& table(const toml::node& node, std::string_view what) const;
  // [x, y, z], three finite numbers.
  Vec3 vector3(const toml::node& node, std::string_view what) const;

 private:
  [[noreturn]] void wrong_type(const toml::node& node, std::string_view what, std::string_view expected) const;
  std::string name_;
  mutable SourceErrorList errors_;
};

// One table of the scenario. `name` is its dotted name for messages ("" for the top level,
// "formation", "satellite"); `header` is the position of its [header] (used for missing keys).
class TableReader {
 public:
  TableReader(const Source& source, const toml::table& table, std::string name, Position header,
              std::vector<std::string_view> valid_keys);

  const Source& source() const { return source_; }
  const toml::table& table() const { return table_; }
  Position header() const { return header_; }

  bool has(std::string_view key) const { return find(key) != nullptr; }
  const toml::node* find(std::string_view key) const;
  // Position of the key's value; the table header when the key is absent.
  Position position(std::string_view key) const;
  // "formation.a_km", or just "title" at the top level.
  std::string qualified(std::string_view key) const;

  // Checked values; std::nullopt (or nullptr) when the key is absent, or when its value is
  // wrong (the error is recorded and the key counts as reported).
  std::optional<double> number(std::string_view key) const;
  std::optional<std::int64_t> integer(std::string_view key) const;
  std::optional<int> integer_in(std::string_view key, int lo, int hi) const;
  std::optional<bool> boolean(std::string_view key) const;
  std::optional<std::string> string(std::string_view key) const;
  const toml::array* array(std::string_view key) const;
  const toml::table* table(std::string_view key) const;

  // Throws at the key's value (or the header if absent); the message is prefixed with the
  // qualified key.
  // Throws Source::FollowOnError instead when the key's value was already reported.
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  // Throws Source::FollowOnError instead when a value or an unknown key of the table was
  // already reported (a "missing key" would then most often be that value read as absent, or
  // the misspelt key).
  [[noreturn]] void fail_header(const std::string& message) const;
  // Whether an error about the key's value was recorded.
  bool reported(std::string_view key) const;
  // When both keys are present, throws at whichever was written later.
  void exclusive(std::string_view key_a, std::string_view key_b) const;

 private:
  void reject_unknown_keys() const;
  // Reads the key's node with `read`; a wrong value is recorded and gives std::nullopt.
  template <class Read>
  auto checked(std::string_view key, Read&& read) const -> std::optional<decltype(read(*find(key)))>;

  const Source& source_;
  const toml::table& table_;
  std::string name_;
  Position header_;
  std::vector<std::string_view> valid_keys_;
  mutable std::vector<std::string> reported_keys_;
};

// A number for messages ("%.10g": 1e-06, 7000, nan).
std::string to_text(double x);

// The valid key closest to `unknown` (edit distance <= 2, or one a prefix of the other), or "".
std::string_view closest_key(std::string_view unknown, const std::vector<std::string_view>& valid_keys);

}  // namespace ff::scenario_toml

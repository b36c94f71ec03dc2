#include "app/scenario/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/scenario/scenario.hpp"

namespace ff::scenario_toml {

namespace {

std::string_view type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    case toml::node_type::none: break;
  }
  return "nothing";
}

// Levenshtein distance, case-insensitive (keys are short, so O(n m) is nothing).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const std::size_t substitution = diagonal + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      row[j] = std::min({above + 1, row[j - 1] + 1, substitution});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string to_text(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

Position position_of(const toml::source_position& p) {
  if (p.line == 0) return {};
  return {static_cast<int>(p.line), static_cast<int>(p.column)};
}

Position position_of(const toml::node& node) { return position_of(node.source().begin); }
Position position_of(const toml::key& key) { return position_of(key.source().begin); }

bool before(Position a, Position b) { return a.line != b.line ? a.line < b.line : a.column < b.column; }

Position later_of(Position a, Position b) { return before(a, b) ? b : a; }

// ---- Source ----

void Source::throw_if_errors() const { errors_.throw_if_any<ScenarioError>(); }

void Source::fail(Position at, const std::string& message) const {
  throw ScenarioError(name_, at.line, at.column, message);
}

void Source::fail(const toml::node& at, const std::string& message) const { fail(position_of(at), message); }

void Source::wrong_type(const toml::node& node, std::string_view what, std::string_view expected) const {
  fail(node, std::string(what) + ": expected " + std::string(expected) + ", got " + std::string(type_name(node)));
}

double Source::number(const toml::node& node, std::string_view what) const {
  double x = 0.0;
  if (const auto* i = node.as_integer()) {
    x = static_cast<double>(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    x = f->get();
  } else {
    wrong_type(node, what, "a number");
  }
  if (!std::isfinite(x)) fail(node, std::string(what) + ": must be finite, got " + to_text(x));
  return x;
}

std::int64_t Source::integer(const toml::node& node, std::string_view what) const {
  const auto* i = node.as_integer();
  if (i == nullptr) wrong_type(node, what, "an integer");
  return i->get();
}

int Source::integer_in(const toml::node& node, std::string_view what, int lo, int hi) const {
  const std::int64_t value = integer(node, what);
  if (value < lo || value > hi) {
    fail(node, std::string(what) + ": must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                   std::to_string(value));
  }
  return static_cast<int>(value);
}

bool Source::boolean(const toml::node& node, std::string_view what) const {
  const auto* b = node.as_boolean();
  if (b == nullptr) wrong_type(node, what, "a boolean (true or false)");
  return b->get();
}

std::string Source::string(const toml::node& node, std::string_view what) const {
  const auto* s = node.as_string();
  if (s == nullptr) wrong_type(node, what, "a string");
  return s->get();
}

const toml::array& Source::array(const toml::node& node, std::string_view what) const {
  const auto* a = node.as_array();
  if (a == nullptr) wrong_type(node, what, "an array");
  return *a;
}

const toml::table& Source::table(const toml::node& node, std::string_view what) const {
  const auto* t = node.as_table();
  if (t == nullptr) wrong_type(node, what, "a table");
  return *t;
}

Vec3 Source::vector3(const toml::node& node, std::string_view what) const {
  const toml::array& a = array(node, what);
  if (a.size() != 3) fail(node, std::string(what) + ": expected 3 numbers [x, y, z], got " + std::to_string(a.size()));
  Vec3 v;
  for (std::size_t k = 0; k < 3; ++k)
    v[static_cast<Eigen::Index>(k)] = number(a[k], std::string(what) + "[" + std::to_string(k) + "]");
  return v;
}

// ---- TableReader ----

TableReader::TableReader(const Source& source, const toml::table& table, std::string name, Position header,
                         std::vector<std::string_view> valid_keys)
    : source_(source), table_(table), name_(std::move(name)), header_(header), valid_keys_(std::move(valid_keys)) {
  reject_unknown_keys();
}

void TableReader::reject_unknown_keys() const {
  // Every unknown key is recorded (the list is sorted into file order when reported).
  for (auto&& [key, value] : table_) {
    if (std::find(valid_keys_.begin(), valid_keys_.end(), key.str()) != valid_keys_.end()) continue;
    const std::string_view k = key.str();
    std::string message =
        "unknown key '" + std::string(k) + "' " + (name_.empty() ? "at the top level" : "in [" + name_ + "]");
    const std::string_view suggestion = closest_key(k, valid_keys_);
    if (!suggestion.empty()) {
      message += "; did you mean '" + std::string(suggestion) + "'?";
    } else {
      message += "; valid keys:";
      for (std::size_t j = 0; j < valid_keys_.size(); ++j)
        message += (j == 0 ? " " : ", ") + std::string(valid_keys_[j]);
    }
    const Position at = position_of(key);
    source_.record(ScenarioError(source_.name(), at.line, at.column, message));
    // A misspelt key is most likely the one a "missing key" check would ask for.
    reported_keys_.emplace_back(k);
  }
}

const toml::node* TableReader::find(std::string_view key) const { return table_.get(key); }

Position TableReader::position(std::string_view key) const {
  const toml::node* node = find(key);
  return node != nullptr ? position_of(*node) : header_;
}

std::string TableReader::qualified(std::string_view key) const {
  return name_.empty() ? std::string(key) : name_ + "." + std::string(key);
}

template <class Read>
auto TableReader::checked(std::string_view key, Read&& read) const -> std::optional<decltype(read(*find(key)))> {
  const toml::node* node = find(key);
  if (node == nullptr) return std::nullopt;
  try {
    return read(*node);
  } catch (const ScenarioError& e) {
    source_.record(e);
    reported_keys_.emplace_back(key);
    return std::nullopt;
  }
}

bool TableReader::reported(std::string_view key) const {
  return std::find(reported_keys_.begin(), reported_keys_.end(), key) != reported_keys_.end();
}

std::optional<double> TableReader::number(std::string_view key) const {
  return checked(key, [&](const toml::node& n) { return source_.number(n, qualified(key)); });
}

std::optional<std::int64_t> TableReader::integer(std::string_view key) const {
  return checked(key, [&](const toml::node& n) { return source_.integer(n, qualified(key)); });
}

std::optional<int> TableReader::integer_in(std::string_view key, int lo, int hi) const {
  return checked(key, [&](const toml::node& n) { return source_.integer_in(n, qualified(key), lo, hi); });
}

std::optional<bool> TableReader::boolean(std::string_view key) const {
  return checked(key, [&](const toml::node& n) { return source_.boolean(n, qualified(key)); });
}

std::optional<std::string> TableReader::string(std::string_view key) const {
  return checked(key, [&](const toml::node& n) { return source_.string(n, qualified(key)); });
}

const toml::array* TableReader::array(std::string_view key) const {
  return checked(key, [&](const toml::node& n) { return &source_.array(n, qualified(key)); }).value_or(nullptr);
}

const toml::table* TableReader::table(std::string_view key) const {
  return checked(key, [&](const toml::node& n) { return &source_.table(n, qualified(key)); }).value_or(nullptr);
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  if (reported(key)) throw Source::FollowOnError{};
  source_.fail(position(key), qualified(key) + ": " + message);
}

void TableReader::fail_header(const std::string& message) const {
  if (!reported_keys_.empty()) throw Source::FollowOnError{};
  source_.fail(header_, (name_.empty() ? std::string() : "[" + name_ + "]: ") + message);
}

void TableReader::exclusive(std::string_view key_a, std::string_view key_b) const {
  if (!has(key_a) || !has(key_b)) return;
  const Position later = later_of(position(key_a), position(key_b));
  source_.fail(later, qualified(key_a) + " and " + qualified(key_b) + " exclude each other; give only one");
}

std::string_view closest_key(std::string_view unknown, const std::vector<std::string_view>& valid_keys) {
  std::string_view best;
  std::size_t best_distance = 3;  // suggest only within two edits
  for (std::string_view k : valid_keys) {
    const std::size_t d = edit_distance(unknown, k);
    if (d < best_distance) {
      best = k;
      best_distance = d;
    }
  }
  if (!best.empty()) return best;
  // "duration" for "duration_tu": a prefix of at least three characters either way.
  for (std::string_view k : valid_keys) {
    const std::size_t n = std::min(unknown.size(), k.size());
    if (n >= 3 && unknown.substr(0, n) == k.substr(0, n)) return k;
  }
  return {};
}

}  // namespace ff::scenario_toml

#include "app/sweep/sweep_spec.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "app/scenario/toml_reader.hpp"

namespace ff::sweep {

namespace {

using scenario_toml::Position;
using scenario_toml::Source;
using scenario_toml::TableReader;

SourcePosition to_position(Position p) { return {p.line, p.column}; }

std::string read_text(const std::filesystem::path& file, const char* what) {
  std::ifstream in;
  std::error_code error;
  if (std::filesystem::is_regular_file(file, error)) in.open(file, std::ios::binary);
  if (!in.is_open()) throw SweepError(file.string(), 1, 1, std::string("cannot open the ") + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// [a, b] or [a, b, count]: two finite numbers and, for the grid kinds, a count >= 1.
void read_pair(const Source& source, const toml::node& node, const std::string& what, bool with_count, Axis& axis) {
  const toml::array& a = source.array(node, what);
  const std::size_t want = with_count ? 3 : 2;
  if (a.size() != want)
    source.fail(node, what + ": expected " + std::to_string(want) + " numbers" +
                          (with_count ? " [start, stop, count]" : " [first, second]"));
  axis.first = source.number(*a.get(0), what + "[0]");
  axis.second = source.number(*a.get(1), what + "[1]");
  if (with_count) {
    axis.count = source.integer(*a.get(2), what + "[2]");
    if (axis.count < 1 || axis.count > kMaxRunsLimit)
      source.fail(*a.get(2), what + ": the count must be in 1.." + std::to_string(kMaxRunsLimit));
  }
}

Axis read_axis(const Source& source, const toml::table& table, std::size_t number) {
  const std::string name = "axis[" + std::to_string(number) + "]";
  const TableReader reader(
      source, table, name, scenario_toml::position_of(table),
      {"key", "values", "linspace", "logspace", "uniform", "log_uniform", "normal", "run_seed", "integer"});
  Axis axis;
  const auto key = reader.string("key");
  if (!key) reader.fail_header("missing required key 'key' (the scenario key this axis varies, e.g. thrust.epsilon)");
  if (key->empty()) reader.fail("key", "must not be empty");
  axis.key = *key;
  axis.at = to_position(reader.position("key"));
  axis.integer = reader.boolean("integer").value_or(false);
  int kinds = 0;
  const auto pick = [&](const char* kind_key, AxisKind kind) {
    if (!reader.has(kind_key)) return false;
    if (++kinds > 1)
      reader.fail(kind_key,
                  "an axis takes exactly one of values, linspace, logspace, uniform, log_uniform, normal, run_seed");
    axis.kind = kind;
    return true;
  };
  if (pick("values", AxisKind::values)) {
    axis.values = source.array(*reader.find("values"), reader.qualified("values"));
    if (axis.values.empty()) reader.fail("values", "must list at least one value");
  }
  if (pick("linspace", AxisKind::linspace)) read_pair(source, *reader.find("linspace"), name + ".linspace", true, axis);
  if (pick("logspace", AxisKind::logspace)) {
    read_pair(source, *reader.find("logspace"), name + ".logspace", true, axis);
    if (!(axis.first > 0 && axis.second > 0)) reader.fail("logspace", "start and stop must be > 0");
  }
  if (pick("uniform", AxisKind::uniform)) {
    read_pair(source, *reader.find("uniform"), name + ".uniform", false, axis);
    if (!(axis.first < axis.second)) reader.fail("uniform", "needs low < high");
  }
  if (pick("log_uniform", AxisKind::log_uniform)) {
    read_pair(source, *reader.find("log_uniform"), name + ".log_uniform", false, axis);
    if (!(axis.first > 0 && axis.first < axis.second)) reader.fail("log_uniform", "needs 0 < low < high");
  }
  if (pick("normal", AxisKind::normal)) {
    read_pair(source, *reader.find("normal"), name + ".normal", false, axis);
    if (!(axis.second >= 0)) reader.fail("normal", "the standard deviation must be >= 0");
  }
  if (pick("run_seed", AxisKind::run_seed)) {
    if (!*reader.boolean("run_seed")) reader.fail("run_seed", "write run_seed = true, or leave the key out");
  }
  if (kinds == 0)
    reader.fail_header(name + " (" + axis.key +
                       "): give one of values, linspace, logspace, uniform, log_uniform, normal, run_seed");
  return axis;
}

// One CSV record from `line` (RFC 4180 quoting, no embedded newlines); the columns of each cell.
std::vector<std::pair<std::string, int>> split_csv(const std::string& line, const std::string& file, int line_number) {
  std::vector<std::pair<std::string, int>> cells;
  std::size_t i = 0;
  while (true) {
    std::string cell;
    const int column = static_cast<int>(i) + 1;
    if (i < line.size() && line[i] == '"') {
      ++i;
      while (true) {
        if (i >= line.size()) throw SweepError(file, line_number, column, "unterminated quoted cell");
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            cell += '"';
            i += 2;
            continue;
          }
          ++i;
          break;
        }
        cell += line[i++];
      }
      if (i < line.size() && line[i] != ',')
        throw SweepError(file, line_number, static_cast<int>(i) + 1, "expected ',' after a quoted cell");
    } else {
      while (i < line.size() && line[i] != ',') cell += line[i++];
    }
    cells.emplace_back(cell, column);
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return cells;
}

RunTable read_table(const std::filesystem::path& path) {
  RunTable table;
  table.path = path;
  std::istringstream in(read_text(path, "run table"));
  const std::string file = path.string();
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const auto cells = split_csv(line, file, line_number);
    if (table.keys.empty()) {
      for (const auto& [key, column] : cells) {
        if (key.empty()) throw SweepError(file, line_number, column, "empty column name (a scenario key)");
        table.keys.push_back(key);
        table.key_at.push_back({line_number, column});
      }
      continue;
    }
    if (cells.size() != table.keys.size())
      throw SweepError(file, line_number, 1,
                       "expected " + std::to_string(table.keys.size()) + " cells, got " + std::to_string(cells.size()));
    TableRow row;
    row.line = line_number;
    for (const auto& [cell, column] : cells) {
      toml::table parsed;
      try {
        parsed = toml::parse("v = " + cell);
      } catch (const toml::parse_error& e) {
        throw SweepError(file, line_number, column,
                         "'" + cell + "' is not a TOML value (" + std::string(e.description()) + ")");
      }
      row.values.push_back(*parsed.get("v"));
    }
    table.rows.push_back(std::move(row));
  }
  if (table.keys.empty()) throw SweepError(file, 1, 1, "the run table has no header line");
  if (table.rows.empty()) throw SweepError(file, line_number + 1, 1, "the run table has no runs");
  return table;
}

}  // namespace

bool is_grid(AxisKind kind) {
  return kind == AxisKind::values || kind == AxisKind::linspace || kind == AxisKind::logspace;
}

const char* to_string(AxisKind kind) {
  switch (kind) {
    case AxisKind::values: return "values";
    case AxisKind::linspace: return "linspace";
    case AxisKind::logspace: return "logspace";
    case AxisKind::uniform: return "uniform";
    case AxisKind::log_uniform: return "log_uniform";
    case AxisKind::normal: return "normal";
    case AxisKind::run_seed: return "run_seed";
  }
  return "?";
}

SweepSpec parse_sweep(const std::string& text, const std::filesystem::path& file) {
  const Source source(file.string());
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(file.string()));
  } catch (const toml::parse_error& e) {
    source.fail(scenario_toml::position_of(e.source().begin), std::string(e.description()));
  }
  const TableReader top(source, root, "", Position{},
                        {"base", "seed", "samples", "max_runs", "chunk_size", "timeseries", "escape_km", "collide_km",
                         "axis", "table", "map", "slurm"});
  SweepSpec spec;
  spec.file = file;
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  const auto base = top.string("base");
  if (!base) top.fail_header("missing required key 'base' (the scenario file every run starts from)");
  spec.base = dir / *base;
  spec.base_at = to_position(top.position("base"));
  if (const auto seed = top.integer("seed")) {
    if (*seed < 0) top.fail("seed", "must be >= 0");
    spec.seed = static_cast<std::uint64_t>(*seed);
  }
  spec.max_runs = top.integer("max_runs").value_or(spec.max_runs);
  if (spec.max_runs < 1 || spec.max_runs > kMaxRunsLimit)
    top.fail("max_runs", "must be in 1.." + std::to_string(kMaxRunsLimit));
  spec.samples = top.integer("samples").value_or(1);
  if (spec.samples < 1 || spec.samples > kMaxRunsLimit)
    top.fail("samples", "must be in 1.." + std::to_string(kMaxRunsLimit));
  spec.chunk_size = top.integer("chunk_size").value_or(spec.chunk_size);
  if (spec.chunk_size < 1) top.fail("chunk_size", "must be >= 1");
  spec.timeseries = top.boolean("timeseries").value_or(false);
  spec.escape_km = top.number("escape_km").value_or(spec.escape_km);
  spec.collide_km = top.number("collide_km").value_or(spec.collide_km);
  if (!(spec.collide_km >= 0 && spec.collide_km < spec.escape_km))
    top.fail("collide_km", "needs 0 <= collide_km < escape_km");

  if (const toml::node* axes = top.find("axis")) {
    const toml::array& list = source.array(*axes, "axis ([[axis]] tables)");
    for (std::size_t k = 0; k < list.size(); ++k)
      spec.axes.push_back(read_axis(source, source.table(*list.get(k), "axis"), k + 1));
  }
  if (const auto table = top.string("table")) {
    if (!spec.axes.empty()) top.exclusive("table", "axis");
    spec.table = read_table(dir / *table);
  }
  if (spec.axes.empty() && !spec.table)
    top.fail_header("a sweep needs [[axis]] tables or a run table (table = FILE.csv)");
  const bool monte_carlo =
      std::any_of(spec.axes.begin(), spec.axes.end(), [](const Axis& a) { return !is_grid(a.kind); });
  if (top.has("samples") && !monte_carlo)
    top.fail("samples", "only Monte Carlo axes (uniform, log_uniform, normal, run_seed) draw samples");

  if (const toml::node* maps = top.find("map")) {
    const toml::array& list = source.array(*maps, "map ([[map]] tables)");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const toml::table& t = source.table(*list.get(k), "map");
      const TableReader reader(source, t, "map", scenario_toml::position_of(t), {"x", "y"});
      MapSpec map;
      const auto x = reader.string("x");
      if (!x) reader.fail_header("missing required key 'x' (an axis key)");
      map.x = *x;
      map.y = reader.string("y").value_or("");
      const auto known = [&](const std::string& key) {
        return std::any_of(spec.axes.begin(), spec.axes.end(), [&](const Axis& a) { return a.key == key; }) ||
               (spec.table &&
                std::find(spec.table->keys.begin(), spec.table->keys.end(), key) != spec.table->keys.end());
      };
      if (!known(map.x)) reader.fail("x", "'" + map.x + "' is not the key of an axis of this sweep");
      if (!map.y.empty() && !known(map.y)) reader.fail("y", "'" + map.y + "' is not the key of an axis of this sweep");
      spec.maps.push_back(map);
    }
  }
  if (const toml::table* slurm = top.table("slurm")) {
    const TableReader reader(source, *slurm, "slurm", scenario_toml::position_of(*slurm),
                             {"partition", "time_limit", "throttle", "sbatch_lines"});
    spec.slurm.partition = reader.string("partition").value_or("");
    spec.slurm.time_limit = reader.string("time_limit").value_or(spec.slurm.time_limit);
    spec.slurm.throttle = reader.integer_in("throttle", 0, 1000000).value_or(0);
    if (const toml::array* lines = reader.array("sbatch_lines"))
      for (std::size_t k = 0; k < lines->size(); ++k)
        spec.slurm.extra.push_back(source.string(*lines->get(k), "slurm.sbatch_lines"));
  }
  return spec;
}

SweepSpec load_sweep(const std::filesystem::path& file) { return parse_sweep(read_text(file, "sweep file"), file); }

}  // namespace ff::sweep

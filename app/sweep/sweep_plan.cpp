#include "app/sweep/sweep_plan.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "app/io/json_writer.hpp"
#include "app/io/number_format.hpp"
#include "app/io/state_hash.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/thrust/thrust_noise.hpp"

namespace ff::sweep {

namespace {

std::uint64_t hash_bytes(std::uint64_t h, std::string_view bytes) {
  return fnv1a64(h, {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
}

std::uint64_t hash_file(std::uint64_t h, const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return hash_bytes(h, text.str());
}

toml::table parse_base(const SweepSpec& spec) {
  std::ifstream in;
  std::error_code error;
  if (std::filesystem::is_regular_file(spec.base, error)) in.open(spec.base, std::ios::binary);
  if (!in.is_open())
    throw SweepError(spec.file.string(), spec.base_at.line, spec.base_at.column,
                     "base: cannot open the scenario file " + spec.base.string());
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return toml::parse(text.str(), spec.base.string());
  } catch (const toml::parse_error& e) {
    throw SweepError(spec.base.string(), static_cast<int>(e.source().begin.line),
                     static_cast<int>(e.source().begin.column), std::string(e.description()));
  }
}

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return parts;
}

// Writes `value` at the dotted `key` of `root`, making the tables on the way. "satellite.K.name"
// is key `name` of the [[satellite]] table with index = K (appended when the base has none),
// "schedule.K.name" key `name` of the base's K-th [[schedule]] table.
// Returns an error message, or "" on success.
std::string set_key(toml::table& root, const std::string& key, const toml::node& value) {
  const std::vector<std::string> parts = split_key(key);
  for (const auto& p : parts)
    if (p.empty()) return "'" + key + "' is not a dotted scenario key (e.g. thrust.epsilon)";
  toml::table* table = &root;
  std::size_t next = 0;
  if (parts.size() == 3 && (parts[0] == "satellite" || parts[0] == "schedule")) {
    char* end = nullptr;
    const long long index = std::strtoll(parts[1].c_str(), &end, 10);
    if (*end != '\0' || index < 1) return "'" + key + "': " + parts[0] + ".K.key needs a number K >= 1";
    if (!root.contains(parts[0])) root.insert(parts[0], toml::array{});
    toml::array* list = root.get(parts[0])->as_array();
    if (list == nullptr) return "'" + key + "': the base's '" + parts[0] + "' is not an array of tables";
    table = nullptr;
    if (parts[0] == "satellite") {  // by its index key, appended when the base has none
      for (auto& node : *list)
        if (auto* t = node.as_table())
          if (auto i = (*t)["index"].value<long long>(); i && *i == index) table = t;
      if (table == nullptr) {
        list->push_back(toml::table{{"index", index}});
        table = list->back().as_table();
      }
    } else {  // the K-th [[schedule]] table of the base
      if (static_cast<std::size_t>(index) > list->size())
        return "'" + key + "': the base scenario has " + std::to_string(list->size()) + " [[schedule]] tables";
      table = list->get(static_cast<std::size_t>(index - 1))->as_table();
      if (table == nullptr) return "'" + key + "': not a table in the base scenario";
    }
    next = 2;
  }
  for (; next + 1 < parts.size(); ++next) {
    toml::node* child = table->get(parts[next]);
    if (child == nullptr) {
      table->insert(parts[next], toml::table{});
      child = table->get(parts[next]);
    }
    table = child->as_table();
    if (table == nullptr) return "'" + key + "': '" + parts[next] + "' is not a table in the base scenario";
  }
  table->insert_or_assign(parts.back(), value);
  return "";
}

double draw_unit(SplitMix64& generator) { return static_cast<double>(generator.next() >> 11) * 0x1.0p-53; }

}  // namespace

std::uint64_t run_seed(std::uint64_t sweep_seed, long long index) {
  SplitMix64 generator(sweep_seed ^ static_cast<std::uint64_t>(index));
  return generator.next();
}

std::string value_text(const toml::node& value) {
  if (const auto* i = value.as_integer()) return std::to_string(i->get());
  if (const auto* f = value.as_floating_point()) return format_number(f->get());
  if (const auto* b = value.as_boolean()) return b->get() ? "true" : "false";
  if (const auto* s = value.as_string()) return s->get();
  std::ostringstream out;
  if (const auto* a = value.as_array()) out << toml::toml_formatter(*a, toml::format_flags::none);
  if (const auto* t = value.as_table()) out << toml::toml_formatter(*t, toml::format_flags::none);
  return out.str();
}

PlanContext::PlanContext(const SweepSpec& spec, std::filesystem::path asset_dir)
    : spec_(spec), asset_dir_(std::move(asset_dir)), base_(parse_base(spec)) {}

toml::table PlanContext::edited(const PlannedRun& run, const std::vector<std::string>& keys) const {
  toml::table doc = base_;
  for (std::size_t c = 0; c < keys.size(); ++c) {
    const std::string error = set_key(doc, keys[c], *run.values.get(c));
    if (!error.empty()) {
      SourcePosition at{1, 1};
      std::string file = spec_.file.string();
      if (spec_.table) {
        file = spec_.table->path.string();
        at = spec_.table->key_at[c];
      } else {
        at = spec_.axes[c].at;
      }
      throw SweepError(file, at.line, at.column, error);
    }
  }
  return doc;
}

std::string PlanContext::scenario_text(const PlannedRun& run, const std::vector<std::string>& keys) const {
  std::ostringstream out;
  out << toml::toml_formatter(edited(run, keys));
  return out.str();
}

Scenario PlanContext::scenario(const PlannedRun& run, const std::vector<std::string>& keys) const {
  const toml::table doc = edited(run, keys);
  const std::filesystem::path dir = spec_.base.has_parent_path() ? spec_.base.parent_path() : ".";
  // Where a rejected value came from: the sweep file's axis (or the table's row) when the message
  // names a swept key or the value has no position in the base file (the edit inserted it).
  const auto locate = [&](const SourceError& e) -> SweepError {
    std::size_t column = keys.size();
    for (std::size_t c = 0; c < keys.size() && column == keys.size(); ++c)
      if (e.message().find(keys[c]) != std::string::npos) column = c;
    const bool inserted = e.line() == 1 && e.column() == 1;
    if (column == keys.size() && !inserted)
      return SweepError(e.file(), e.line(), e.column(), e.message() + " (run " + std::to_string(run.index) + ")");
    if (column == keys.size()) column = 0;
    std::string values;
    for (std::size_t c = 0; c < keys.size(); ++c)
      values += (c ? ", " : "") + keys[c] + " = " + value_text(*run.values.get(c));
    const std::string message = "run " + std::to_string(run.index) + " (" + values + "): " + e.message();
    if (spec_.table)
      return SweepError(spec_.table->path.string(), spec_.table->rows[static_cast<std::size_t>(run.index)].line,
                        spec_.table->key_at[column].column, message);
    return SweepError(spec_.file.string(), spec_.axes[column].at.line, spec_.axes[column].at.column, message);
  };
  Scenario s;
  try {
    s = read_scenario(doc, spec_.base.string(), dir, asset_dir_);
    s.path = spec_.base;
    simulation_setup(s);  // the formation must be buildable, as `formflight run` checks
  } catch (const SourceError& e) {
    throw locate(e);
  } catch (const std::invalid_argument& e) {
    throw locate(SourceError(spec_.base.string(), 1, 1, e.what()));
  }
  return s;
}

Plan build_plan(const PlanContext& context) {
  const SweepSpec& spec = context.spec();
  Plan plan;
  plan.sweep_hash = hash_file(kFnvOffsetBasis, spec.file);
  plan.base_hash = hash_file(kFnvOffsetBasis, spec.base);
  if (spec.table) plan.base_hash = hash_file(plan.base_hash, spec.table->path);

  // Grid values per axis (Monte Carlo axes contribute one "point").
  std::vector<std::vector<toml::array>> grid;  // per grid axis: its values, each wrapped in an array
  double points = 1;
  long long count = 0;
  if (spec.table) {
    plan.keys = spec.table->keys;
    count = static_cast<long long>(spec.table->rows.size());
  } else {
    for (const Axis& axis : spec.axes) {
      plan.keys.push_back(axis.key);
      if (axis.kind == AxisKind::values) points *= static_cast<double>(axis.values.size());
      if (axis.kind == AxisKind::linspace || axis.kind == AxisKind::logspace) points *= static_cast<double>(axis.count);
    }
    const double runs = points * static_cast<double>(spec.samples);
    if (runs > static_cast<double>(spec.max_runs)) {
      const SourcePosition at = spec.axes.front().at;
      throw SweepError(spec.file.string(), at.line, at.column,
                       "the sweep has " + format_number(runs) +
                           " runs, more than max_runs = " + std::to_string(spec.max_runs) + " (set max_runs, at most " +
                           std::to_string(kMaxRunsLimit) + ", or use fewer values)");
    }
    count = static_cast<long long>(runs);
  }
  if (spec.table && count > spec.max_runs)
    throw SweepError(
        spec.table->path.string(), 1, 1,
        "the table has " + std::to_string(count) + " runs, more than max_runs = " + std::to_string(spec.max_runs));

  const auto grid_value = [](const Axis& axis, long long k) -> toml::array {
    toml::array out;
    if (axis.kind == AxisKind::values) {
      out.push_back(*axis.values.get(static_cast<std::size_t>(k)));
      return out;
    }
    const double f = axis.count == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(axis.count - 1);
    double x = 0;
    if (axis.kind == AxisKind::linspace)
      x = k == axis.count - 1 ? axis.second : axis.first + (axis.second - axis.first) * f;
    if (axis.kind == AxisKind::logspace) {
      const double l0 = std::log10(axis.first), l1 = std::log10(axis.second);
      x = k == 0 ? axis.first : k == axis.count - 1 ? axis.second : std::pow(10.0, l0 + (l1 - l0) * f);
    }
    if (axis.integer) out.push_back(static_cast<std::int64_t>(std::llround(x)));
    else out.push_back(x);
    return out;
  };

  plan.runs.reserve(static_cast<std::size_t>(count));
  std::uint64_t h = kFnvOffsetBasis;
  for (long long index = 0; index < count; ++index) {
    PlannedRun run;
    run.index = index;
    run.seed = run_seed(spec.seed, index);
    if (spec.table) {
      run.values = spec.table->rows[static_cast<std::size_t>(index)].values;
    } else {
      // Row-major over the grid axes: the last grid axis varies fastest.
      long long point = index / spec.samples;
      std::vector<long long> k(spec.axes.size(), 0);
      for (std::size_t a = spec.axes.size(); a-- > 0;) {
        const Axis& axis = spec.axes[a];
        const long long n = axis.kind == AxisKind::values ? static_cast<long long>(axis.values.size())
                            : is_grid(axis.kind)          ? axis.count
                                                          : 1;
        k[a] = point % n;
        point /= n;
      }
      SplitMix64 draws(run.seed);
      for (std::size_t a = 0; a < spec.axes.size(); ++a) {
        const Axis& axis = spec.axes[a];
        if (is_grid(axis.kind)) {
          run.values.push_back(*grid_value(axis, k[a]).get(0));
          continue;
        }
        double x = 0;
        if (axis.kind == AxisKind::uniform) x = axis.first + (axis.second - axis.first) * draw_unit(draws);
        if (axis.kind == AxisKind::log_uniform) {
          const double l0 = std::log10(axis.first), l1 = std::log10(axis.second);
          x = std::pow(10.0, l0 + (l1 - l0) * draw_unit(draws));
        }
        if (axis.kind == AxisKind::normal) {  // Box-Muller; 1 - u is in (0, 1]
          const double u1 = 1.0 - draw_unit(draws), u2 = draw_unit(draws);
          x = axis.first + axis.second * std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
        }
        if (axis.kind == AxisKind::run_seed) {
          run.values.push_back(static_cast<std::int64_t>(run.seed >> 1));  // TOML integers are signed
          continue;
        }
        if (axis.integer) run.values.push_back(static_cast<std::int64_t>(std::llround(x)));
        else run.values.push_back(x);
      }
    }
    context.scenario(run, plan.keys);  // throws for a run `formflight run` would refuse
    run.scenario_hash = hash_bytes(kFnvOffsetBasis, context.scenario_text(run, plan.keys));
    const std::uint64_t fields[3] = {static_cast<std::uint64_t>(index), run.seed, run.scenario_hash};
    h = fnv1a64(h, {reinterpret_cast<const std::uint8_t*>(fields), sizeof fields});
    plan.runs.push_back(std::move(run));
  }
  plan.hash = h;
  return plan;
}

std::string plan_json(const SweepSpec& spec, const Plan& plan) {
  JsonWriter json;
  json.begin_object()
      .value("sweep", spec.file.string())
      .value("base", spec.base.string())
      .value("sweep_hash", hash_hex(plan.sweep_hash))
      .value("base_hash", hash_hex(plan.base_hash))
      .value("plan_hash", hash_hex(plan.hash))
      .value("seed", static_cast<unsigned long long>(spec.seed))
      .value("runs_total", static_cast<long long>(plan.runs.size()))
      .value("chunk_size", spec.chunk_size);
  json.begin_array("keys");
  for (const auto& k : plan.keys) json.value("", k);
  json.end_array().begin_array("runs");
  for (const PlannedRun& run : plan.runs) {
    json.begin_object().value("index", run.index).value("seed", static_cast<unsigned long long>(run.seed));
    json.begin_object("values");
    for (std::size_t c = 0; c < plan.keys.size(); ++c) {
      const toml::node& v = *run.values.get(c);
      if (const auto* i = v.as_integer()) json.value(plan.keys[c], static_cast<long long>(i->get()));
      else if (const auto* f = v.as_floating_point()) json.value(plan.keys[c], f->get());
      else if (const auto* b = v.as_boolean()) json.value(plan.keys[c], b->get());
      else json.value(plan.keys[c], value_text(v));
    }
    json.end_object().value("scenario_hash", hash_hex(run.scenario_hash)).end_object();
  }
  json.end_array().end_object();
  return json.str();
}

}  // namespace ff::sweep

// [integrator] and [run].
#include <algorithm>
#include <cmath>

#include "app/scenario/scenario_sections.hpp"
#include "sim/ephemeris/ephemeris.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/integrators/integrator.hpp"
#include "sim/units.hpp"

namespace ff::scenario_toml {

namespace {
// Tighter than 1e-3 is needed for anything but a smoke test; looser tolerances let the
// formation's relative motion (1e-4 of the orbit) drown in integration error.
constexpr double kLoosestTolerance = 1e-3;
// Limits that keep a run finite: 1e7 tu is about 255 years, and 1e8 samples make a
// timeseries.csv of some 20 GB for two satellites (more would fill a disk, not answer a question).
constexpr double kLongestDurationTu = 1e7;
constexpr double kMostSamples = 1e8;
// A run shorter than the integrators' smallest step cannot take a single step: it would end
// as a step collapse, which reads as a physical event, while it is a typing mistake.
const double kShortestDurationTu = IntegratorOptions{}.min_step_tu;

std::string_view duration_key_of(const TableReader& t) {
  return t.has("duration_days") ? "duration_days" : "duration_tu";
}
const double kShortestIntervalTu = kShortestDurationTu;
}  // namespace

const toml::table& table_or_empty(const toml::table* table) {
  static const toml::table empty;
  return table != nullptr ? *table : empty;
}

Position header_of(const toml::table* table) { return table != nullptr ? position_of(*table) : Position{}; }

IntegratorConfig read_integrator(const Source& source, const toml::table* table) {
  const TableReader t(source, table_or_empty(table), "integrator", header_of(table), {"method", "tolerance"});
  IntegratorConfig c;
  const std::vector<std::string> names = integrator_names();
  source.attempt([&] {
    c.method = t.string("method").value_or("");  // empty: default_integrator (chosen from the physics)
    if (!c.method.empty() && std::find(names.begin(), names.end(), c.method) == names.end()) {
      std::string valid;
      for (const std::string& name : names) valid += (valid.empty() ? "\"" : ", \"") + name + "\"";
      t.fail("method", "unknown integrator \"" + c.method + "\"; valid: " + valid);
    }
  });
  source.attempt([&] {
    c.tolerance = t.number("tolerance").value_or(c.tolerance);
    if (!(c.tolerance > 0.0 && c.tolerance <= kLoosestTolerance)) {
      t.fail("tolerance", "must be in (0, 1e-3], got " + to_text(c.tolerance));
    }
  });
  return c;
}

RunConfig read_run(const Source& source, const toml::table* table) {
  const TableReader t(source, table_or_empty(table), "run", header_of(table),
                      {"duration_tu", "duration_days", "sample_tu", "min_separation_km"});
  t.exclusive("duration_tu", "duration_days");
  RunConfig c;
  std::string_view duration_key = "duration_tu";
  if (const auto tu = t.number("duration_tu")) {
    c.duration_tu = *tu;
  } else if (const auto days = t.number("duration_days")) {
    c.duration_tu = units::days_to_tu(*days);
    duration_key = "duration_days";
  } else if (table == nullptr) {
    source.fail(Position{}, "missing [run] table with duration_tu or duration_days (the length of the run)");
  } else {
    t.fail_header("missing required key run.duration_tu (or run.duration_days)");
  }
  // Messages give the value in the unit it was written in, and the limit in both units.
  const bool in_days = duration_key == "duration_days";
  const std::string written = to_text(*t.number(duration_key)) + (in_days ? " days" : " tu");
  if (!(c.duration_tu > 0.0)) t.fail(duration_key, "must be positive, got " + written);
  if (!(c.duration_tu <= kLongestDurationTu)) {
    t.fail(duration_key, "at most 1e7 tu (" + to_text(units::tu_to_days(kLongestDurationTu)) +
                             " days, about 255 years), got " + written);
  }
  if (!(c.duration_tu >= kShortestDurationTu)) {
    t.fail(duration_key, written + " is shorter than the integrators' smallest step " + to_text(kShortestDurationTu) +
                             " tu, so no step fits in the run");
  }
  // A run shorter than the default interval is sampled once, at its end.
  c.sample_tu = t.number("sample_tu").value_or(std::min(c.sample_tu, c.duration_tu));
  if (!(c.sample_tu > 0.0)) t.fail("sample_tu", "must be positive, got " + to_text(c.sample_tu));
  if (c.sample_tu > c.duration_tu) {
    t.fail("sample_tu", to_text(c.sample_tu) + " tu exceeds the run's duration " + to_text(c.duration_tu) + " tu");
  }
  if (!(c.duration_tu / c.sample_tu <= kMostSamples)) {
    t.fail("sample_tu", to_text(c.sample_tu) + " tu gives " + to_text(c.duration_tu / c.sample_tu) +
                            " samples; at most 1e8 (take a larger sample_tu)");
  }
  if (!(c.sample_tu >= kShortestIntervalTu))
    t.fail("sample_tu", "at least 1e-9 tu (the shortest integrator step), got " + to_text(c.sample_tu));
  c.min_separation_km = t.number("min_separation_km").value_or(c.min_separation_km);
  if (!(c.min_separation_km >= 0.0) || !std::isfinite(c.min_separation_km))
    t.fail("min_separation_km", "must be >= 0 (0: no collision events), got " + to_text(c.min_separation_km));
  return c;
}

void check_run_within_ephemerides(const Source& source, const toml::table* run_table, const GravityConfig& gravity,
                                  const RunConfig& run) {
  if (!gravity.sun && !gravity.moon) return;
  const Epoch end = epoch_plus_tu(gravity.epoch, run.duration_tu);
  if (within_ephemeris_range(end)) return;
  const TableReader t(source, table_or_empty(run_table), "run", header_of(run_table),
                      {"duration_tu", "duration_days", "sample_tu"});
  t.fail(duration_key_of(t), "the run ends at " + format_epoch(end, 0) + ", outside " + ephemeris_range_text() +
                                 ", the range of the Sun and Moon ephemerides (model.third_bodies)");
}

}  // namespace ff::scenario_toml

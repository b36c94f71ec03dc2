// [[schedule]]: parameter changes at planned times (docs/SCENARIOS.md). The simulation stops
// its integrator exactly at each time and restarts after the change (sim/simulation.hpp).
#include "app/scenario/scenario_sections.hpp"

namespace ff::scenario_toml {

namespace {

// A list of 1-based satellite indices, each in 1..satellites.
void read_switches(const TableReader& t, std::string_view key, bool on, int satellites, ParameterChange& change) {
  const toml::array* list = t.array(key);
  if (list == nullptr) return;
  for (std::size_t k = 0; k < list->size(); ++k) {
    const int index = t.source().integer_in(*list->get(k), t.qualified(key), 1, satellites);
    change.thrusters.push_back(ThrusterSwitch{static_cast<std::size_t>(index - 1), on});
  }
}

}  // namespace

std::vector<TimedChange> read_schedule(const Source& source, const toml::array& schedule, int satellites,
                                       double duration_tu) {
  std::vector<TimedChange> out;
  for (std::size_t k = 0; k < schedule.size(); ++k) {
    const toml::table& table = source.table(*schedule.get(k), "schedule ([[schedule]] tables)");
    const TableReader t(source, table, "schedule", position_of(table), {"at_tu", "thrusters_off", "thrusters_on"});
    const auto at = t.number("at_tu");
    if (!at) t.fail_header("missing required key schedule.at_tu (when the change happens, tu)");
    if (!(*at > 0.0 && *at < duration_tu))
      t.fail("at_tu", "must be inside the run, 0 < at_tu < " + to_text(duration_tu) + ", got " + to_text(*at));
    if (!out.empty() && !(*at > out.back().t_tu))
      t.fail("at_tu", "the [[schedule]] tables must be in increasing at_tu");
    TimedChange c;
    c.t_tu = *at;
    read_switches(t, "thrusters_off", false, satellites, c.change);
    read_switches(t, "thrusters_on", true, satellites, c.change);
    if (c.change.empty()) t.fail_header("a [[schedule]] table needs thrusters_off or thrusters_on");
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace ff::scenario_toml

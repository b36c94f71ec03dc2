#pragma once
// How a run ended, in the words of its message and of summary.json's `event` object
// (docs/OUTPUTS.md, "Events").
#include <optional>
#include <string>
#include <vector>

#include "app/io/json_writer.hpp"
#include "sim/simulation.hpp"

namespace ff {

struct RunEnd {
  std::string status = "ok";          // summary.json's status
  double t_tu = 0.0;                  // where the run stopped (the event's time for a located event)
  std::vector<int> satellites;        // 1-based: the satellite that hit or escaped, the pair that collided
  std::optional<double> distance_km;  // collision: the pair's distance at the event
  bool located = false;               // a located event: the outputs end with the state at it
};

// The end of `sim` as it stands, with `status` the run's status ("hyperbolic" from the diagnostics
// counts too, at the time of the state that could not be diagnosed).
RunEnd run_end(const Simulation& sim, const std::string& status);
// "impact of satellite 2", "collision of satellites 1 and 3 (0.999999 km apart)", "step_collapse".
std::string describe(const RunEnd& end);
// "event": null for ok, else {"type", "t_tu", "satellites", "distance_km" (collision only)}.
void write_event_json(JsonWriter& json, const RunEnd& end);

}  // namespace ff

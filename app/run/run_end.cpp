#include "app/run/run_end.hpp"

#include <cstdio>

#include "sim/units.hpp"

namespace ff {

RunEnd run_end(const Simulation& sim, const std::string& status) {
  RunEnd end;
  end.status = status;
  end.t_tu = sim.state().t_tu;
  if (const LocatedEvent* located = sim.event()) {
    const Event& e = located->event;
    end.t_tu = e.t_tu;
    end.located = true;
    if (e.satellite >= 0) end.satellites.push_back(e.satellite + 1);
    if (e.other >= 0) end.satellites.push_back(e.other + 1);
    if (e.status == RunStatus::collision) end.distance_km = e.distance * units::earth_radius_km;
  }
  return end;
}

std::string describe(const RunEnd& end) {
  std::string text = end.status;
  if (end.satellites.size() == 1) {
    text += " of satellite " + std::to_string(end.satellites[0]);
  } else if (end.satellites.size() == 2) {
    text += " of satellites " + std::to_string(end.satellites[0]) + " and " + std::to_string(end.satellites[1]);
  }
  if (end.distance_km) {
    char distance[64];
    std::snprintf(distance, sizeof distance, " (%.6g km apart)", *end.distance_km);
    text += distance;
  }
  return text;
}

void write_event_json(JsonWriter& json, const RunEnd& end) {
  if (end.status == "ok") {
    json.null("event");
    return;
  }
  json.begin_object("event").value("type", end.status).value("t_tu", end.t_tu);
  json.begin_array("satellites");
  for (int k : end.satellites) json.value("", k);
  json.end_array();
  if (end.distance_km) json.value("distance_km", *end.distance_km);
  json.end_object();
}

}  // namespace ff

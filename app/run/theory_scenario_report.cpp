#include "app/run/theory_scenario_report.hpp"

#include <cstdio>
#include <limits>
#include <vector>

#include "app/io/json_writer.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

struct Field {
  const char* name;
  double value;
  const char* meaning;
};

// Every number of the prediction; the amplitude and periods are NaN (null) when it is not valid.
std::vector<Field> fields(const theory::ThetaPrediction& p) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto valid_only = [&](double x) { return p.valid ? x : nan; };
  return {
      {"a_mean_km", units::re_to_km(p.a_mean), "mean a of the pair (J2 short-period terms removed)"},
      {"delta_a_osculating_km", units::re_to_km(p.delta_a_osculating), "a2 - a1 of the initial states"},
      {"delta_a_j2_offset_km", units::re_to_km(p.delta_a_j2_offset), "mean minus osculating a2 - a1, J2"},
      {"delta_a_thrust_offset_km", units::re_to_km(p.delta_a_thrust_offset), "mean minus osculating, thrust"},
      {"delta_a_mean_km", units::re_to_km(p.delta_a_mean), "mean a2 - a1: sets theta'(0)"},
      {"etilde", p.etilde, "mean |e2 - e1|"},
      {"theta0_rad", p.theta0_rad, "initial theta = lambda2 - lambda1"},
      {"phase_w0_rad", p.phase_w0_rad, "initial phase w of the relative ellipse"},
      {"theta_rate0_rad_per_tu", p.theta_rate0_rad_per_tu, "theta'(0) = -(3/2) n delta_a_mean / a"},
      {"inclination_deg", p.inclination_rad / units::deg, "of satellite 1"},
      {"thrusters_factor", p.thrusters_factor, "k: 6 both thrust, 3 one"},
      {"amplitude_ratio", valid_only(p.amplitude_ratio), "t_max = theta_max / etilde"},
      {"theta_amplitude_predicted_rad", valid_only(p.amplitude_rad), "theta_max"},
      {"theta_period_harmonic_tu", p.harmonic_period_tu, "the paper's harmonic period at a_mean, etilde"},
      {"anharmonic_factor", valid_only(p.anharmonic_factor), "R(t_max)"},
      {"j2_period_factor", valid_only(p.j2_period_factor), "1 + (1.06 - 2.74 cos^2 i) J2 (R_E/a)^2, fitted"},
      {"theta_period_predicted_tu", valid_only(p.period_tu), "harmonic x anharmonic x J2 factor"},
      {"theta_period_predicted_days", valid_only(units::tu_to_days(p.period_tu)), ""},
  };
}

}  // namespace

std::string theta_prediction_json(const Scenario& scenario, const theory::ThetaPrediction& p) {
  JsonWriter w;
  w.begin_object()
      .value("scenario", scenario.path.string())
      .value("title", scenario.title)
      .value("theta_prediction_valid", p.valid)
      .value("theta_prediction_reason", p.reason);
  for (const Field& f : fields(p)) w.value(f.name, f.value);
  w.end_object();
  return w.str();
}

std::string theta_prediction_table(const Scenario& scenario, const theory::ThetaPrediction& p) {
  std::string out = "theta prediction for " + scenario.path.string() + " (" + scenario.title + ")\n";
  out += p.valid ? "valid" : "NOT VALID";
  if (!p.reason.empty()) out += ": " + p.reason;
  out += "\n\n";
  char line[200];
  for (const Field& f : fields(p)) {
    std::snprintf(line, sizeof line, "  %-30s %-20.12g %s\n", f.name, f.value, f.meaning);
    out += line;
  }
  return out;
}

}  // namespace ff

#pragma once
// The validation grid of the theta prediction (docs/THEORY.md, "Validation"): a pair of satellites
// set up from a few parameters, integrated in-process, and the measured theta period and half range
// put beside the prediction that `formflight theory` makes from the same scenario.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "app/scenario/scenario_theory.hpp"
#include "sim/diagnostics/run_statistics.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff::test {

struct GridCase {
  std::string name;
  double j2_scale = 1.0;  // 0: point mass; 1: the J2 model; other: a degree-2 field with C20 scaled
  double a_km = 7000.0, delta_a_km = 1.0, e = 0.01, i_deg = 30.0;
  double argp_deg = 0.0, mean_anomaly_deg = 0.0;  // the recipe's start (argument of latitude argp + f)
  double epsilon = 1e-6;
  std::string thrusters = "\"all\"";
  double periods = 3.3;  // run length in predicted periods (at least three upward crossings)
};

struct GridResult {
  theory::ThetaPrediction prediction;
  double period_tu = NAN, half_range_rad = NAN;
  double period_residual = NAN, amplitude_residual = NAN, harmonic_residual = NAN;
};

// A degree-2 field in the paper's constants whose only term is C20 = -scale J2 / sqrt(5).
inline std::string scaled_j2_field(double scale) {
  const auto dir = std::filesystem::temp_directory_path() / "formflight_theta_grid";
  std::filesystem::create_directories(dir);
  char name[64];
  std::snprintf(name, sizeof name, "j2_times_%.4g.gfc", scale);
  const auto path = dir / name;
  std::ofstream out(path);
  char text[512];
  std::snprintf(text, sizeof text,
                "begin_of_head\nproduct_type gravity_field\nmodelname J2x%.4g\nearth_gravity_constant %.17g\n"
                "radius %.17g\nmax_degree 2\nnorm fully_normalized\nend_of_head\n"
                "gfc 2 0 %.17g 0\ngfc 2 1 0 0\ngfc 2 2 0 0\n",
                scale, units::gm_earth_km3_s2 * 1e9, units::earth_radius_km * 1000.0,
                -scale * units::j2_paper / std::sqrt(5.0));
  out << text;
  return path.string();
}

inline std::string grid_scenario_text(const GridCase& c, double duration_tu) {
  std::string model = "gravity = \"j2\"\n";
  if (c.j2_scale == 0.0) model = "gravity = \"point\"\n";
  if (c.j2_scale != 0.0 && c.j2_scale != 1.0)
    model = "gravity = \"harmonics\"\nfield = \"" + scaled_j2_field(c.j2_scale) + "\"\ndegree = 2\norder = 0\n";
  char text[1024];
  std::snprintf(text, sizeof text,
                "title = \"%s\"\n[model]\n%s[thrust]\nepsilon = %.17g\nthrusters = %s\n"
                "[formation]\nsatellites = 2\na_km = %.17g\ndelta_a_km = %.17g\ne = %.17g\ni_deg = %.17g\n"
                "argp_deg = %.17g\nmean_anomaly_deg = %.17g\n[run]\nduration_tu = %.17g\nsample_tu = 0.5\n",
                c.name.c_str(), model.c_str(), c.epsilon, c.thrusters.c_str(), c.a_km, c.delta_a_km, c.e, c.i_deg,
                c.argp_deg, c.mean_anomaly_deg, duration_tu);
  return text;
}

inline Scenario grid_scenario(const GridCase& c, double duration_tu) {
  return parse_scenario(grid_scenario_text(c, duration_tu), c.name + ".toml", std::filesystem::temp_directory_path(),
                        FORMFLIGHT_ASSET_DIR);
}

// Predicts, runs for c.periods predicted periods and measures as `formflight run` does.
inline GridResult run_grid_case(const GridCase& c) {
  GridResult out;
  const Scenario probe = grid_scenario(c, 1.0);
  const SimulationSetup probe_setup = simulation_setup(probe);
  out.prediction = predict_setup_theta(probe_setup);
  if (!out.prediction.valid) return out;
  const Scenario scenario = grid_scenario(c, std::ceil(c.periods * out.prediction.period_tu));
  const SimulationSetup setup = simulation_setup(scenario);
  Simulation sim(setup);
  const double window_tu = units::two_pi * std::pow(diagnose(setup.initial).satellites[0].a, 1.5);
  RunStatistics stats(2, window_tu, setup.thrust);
  for (long long k = 0;; ++k) {
    const double t = std::min(static_cast<double>(k) * scenario.run.sample_tu, scenario.run.duration_tu);
    if (sim.advance_to(t) != RunStatus::ok) return out;
    stats.add(diagnose(sim.state()));
    if (t >= scenario.run.duration_tu) break;
  }
  const PairSummary pair = stats.summarize().front();
  out.period_tu = pair.theta_period_tu;
  out.half_range_rad = pair.theta_half_range_rad;
  out.period_residual = out.prediction.period_tu / out.period_tu - 1.0;
  out.amplitude_residual = out.prediction.amplitude_rad / out.half_range_rad - 1.0;
  out.harmonic_residual = out.prediction.harmonic_period_tu / out.period_tu - 1.0;
  return out;
}

// One line per case, the rows of docs/THEORY.md's validation table.
inline void print_grid_row(const GridCase& c, const GridResult& r) {
  std::printf(
      "| %s | %.4g | %.0f | %.3g | %.3g | %.0f | %.0f | %s | %.3f | %.6g | %.6g | %+.3f %% | %.5g | %+.2f %% | "
      "%+.2f %% |\n",
      c.name.c_str(), c.j2_scale, c.a_km, c.delta_a_km, c.e, c.i_deg, c.argp_deg + c.mean_anomaly_deg,
      c.thrusters == "\"all\"" ? "2" : "1", r.prediction.amplitude_ratio, r.prediction.period_tu, r.period_tu,
      100 * r.period_residual, r.half_range_rad, 100 * r.amplitude_residual, 100 * r.harmonic_residual);
}

}  // namespace ff::test

// `formflight run SCENARIO.toml --check --out DIR`: is the answer converged? The scenario is run
// three times (in memory, sampled like `run`): as written, at a tolerance 100 times tighter (not
// below 1e-15), and with the other integrator at the scenario's tolerance. The table on stdout and
// DIR/check.json say how far the theta period and amplitude and the mean etilde of the pair (1, 2),
// and the event (type, satellites, time), moved from the first run (docs/OUTPUTS.md, "run --check").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "app/io/atomic_file.hpp"
#include "app/io/exit_codes.hpp"
#include "app/io/json_writer.hpp"
#include "app/io/progress.hpp"
#include "app/run/run_check.hpp"
#include "app/run/run_end.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/diagnostics/run_statistics.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

// Converged when every quantity moved by less than its bound (relative to its size):
//  * theta period and amplitude: 1e-4, ten times the agreement of the two integrators with an
//    independent propagator in the paper's regime (docs/PERFORMANCE.md), and far below the
//    few per cent by which the paper's analytic periods differ from numerical ones;
//  * mean etilde: 1e-6 (an average over the whole run; integration errors of 1e-12 per
//    revolution move it by orders of magnitude less);
//  * the event: the same type and satellites, at a time within 1e-6 of it (at least 1e-6 tu:
//    a thousand times the location accuracy).
constexpr double kThetaBound = 1e-4;
constexpr double kEtildeBound = 1e-6;
constexpr double kEventTimeBound = 1e-6;
constexpr double kTightestTolerance = 1e-15;

struct CheckRun {
  std::string label;
  std::string method;
  double tolerance = 0.0;
  RunEnd end;
  double period_tu = NAN, amplitude_rad = NAN, etilde_mean = NAN;
};

CheckRun run_once(const Scenario& scenario, const std::string& label, const std::string& method, double tolerance,
                  bool quiet) {
  Scenario s = scenario;
  s.integrator.method = method;
  s.integrator.tolerance = tolerance;
  const SimulationSetup setup = simulation_setup(s);
  Simulation sim(setup);
  CheckRun out;
  out.label = label;
  out.method = std::string(sim.integrator_name());
  out.tolerance = tolerance;
  const double window_tu = units::two_pi * std::pow(diagnose(setup.initial).satellites[0].a, 1.5);
  RunStatistics stats(setup.initial.size(), window_tu, setup.thrust);
  Progress progress("check " + label, s.run.duration_tu, "tu", quiet);
  std::string status = "ok";
  for (long long k = 0;; ++k) {
    const double t = std::min(static_cast<double>(k) * s.run.sample_tu, s.run.duration_tu);
    const RunStatus sim_status = sim.advance_to(t);
    if (sim_status != RunStatus::ok) status = to_string(sim_status);
    if (stats.samples() == 0 || sim.state().t_tu > stats.last_time_tu()) {
      try {
        stats.add(diagnose(sim.state()));
      } catch (const std::domain_error&) {
        status = "hyperbolic";
        break;
      }
    }
    progress.update(sim.state().t_tu);
    if (status != "ok" || t >= s.run.duration_tu) break;
  }
  out.end = run_end(sim, status);
  progress.stop(out.end.t_tu, "");
  const std::vector<PairSummary> pairs = stats.summarize();
  if (!pairs.empty()) {
    out.period_tu = pairs.front().theta_period_tu;
    out.amplitude_rad = pairs.front().theta_amplitude_rad;
    out.etilde_mean = pairs.front().etilde_mean;
  }
  return out;
}

// |x - reference| / |reference|; NaN when either is missing (a period needs two crossings).
double relative_change(double x, double reference) {
  if (!std::isfinite(x) || !std::isfinite(reference)) return NAN;
  return reference == 0.0 ? std::abs(x) : std::abs(x - reference) / std::abs(reference);
}

struct Comparison {
  double period, amplitude, etilde, event_time;
  bool same_event;
  bool converged;
};

Comparison compare(const CheckRun& run, const CheckRun& reference) {
  Comparison c;
  c.period = relative_change(run.period_tu, reference.period_tu);
  c.amplitude = relative_change(run.amplitude_rad, reference.amplitude_rad);
  c.etilde = relative_change(run.etilde_mean, reference.etilde_mean);
  c.same_event = run.end.status == reference.end.status && run.end.satellites == reference.end.satellites;
  c.event_time = std::abs(run.end.t_tu - reference.end.t_tu);
  // A quantity that one run has and the other lacks (one period found, one not) has moved.
  const auto within = [](double change, double x, double reference_value, double bound) {
    if (std::isfinite(x) != std::isfinite(reference_value)) return false;
    return !std::isfinite(change) || change <= bound;
  };
  c.converged = within(c.period, run.period_tu, reference.period_tu, kThetaBound) &&
                within(c.amplitude, run.amplitude_rad, reference.amplitude_rad, kThetaBound) &&
                within(c.etilde, run.etilde_mean, reference.etilde_mean, kEtildeBound) && c.same_event &&
                c.event_time <= kEventTimeBound * std::max(1.0, std::abs(reference.end.t_tu));
  return c;
}

void write_run_json(JsonWriter& json, const CheckRun& run) {
  json.value("label", run.label).value("integrator", run.method).value("tolerance", run.tolerance);
  json.value("status", run.end.status).value("t_end_tu", run.end.t_tu);
  write_event_json(json, run.end);
  json.value("theta_period_tu", run.period_tu)
      .value("theta_amplitude_rad", run.amplitude_rad)
      .value("etilde_mean", run.etilde_mean);
}

std::string check_json(const Scenario& scenario, const std::vector<CheckRun>& runs,
                       const std::vector<Comparison>& comparisons, bool converged) {
  JsonWriter json;
  json.begin_object().value("scenario", scenario.path.string()).value("converged", converged);
  json.begin_object("bounds")
      .value("theta_relative", kThetaBound)
      .value("etilde_relative", kEtildeBound)
      .value("event_time_relative", kEventTimeBound)
      .end_object();
  json.begin_array("runs");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    json.begin_object();
    write_run_json(json, runs[i]);
    if (i > 0) {
      const Comparison& c = comparisons[i - 1];
      json.begin_object("change")
          .value("theta_period_relative", c.period)
          .value("theta_amplitude_relative", c.amplitude)
          .value("etilde_mean_relative", c.etilde)
          .value("same_event", c.same_event)
          .value("event_time_tu", c.event_time)
          .value("converged", c.converged)
          .end_object();
    }
    json.end_object();
  }
  json.end_array().end_object();
  return json.str();
}

std::string number(double x) {
  if (!std::isfinite(x)) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

void print_table(const std::vector<CheckRun>& runs, const std::vector<Comparison>& comparisons) {
  std::printf("%-10s %-15s %-9s %-34s %-14s %-14s %-14s\n", "run", "integrator", "tolerance", "end", "period_tu",
              "amplitude_rad", "etilde_mean");
  for (const CheckRun& r : runs)
    std::printf("%-10s %-15s %-9s %-34s %-14s %-14s %-14s\n", r.label.c_str(), r.method.c_str(),
                number(r.tolerance).c_str(), (describe(r.end) + " @ " + number(r.end.t_tu)).c_str(),
                number(r.period_tu).c_str(), number(r.amplitude_rad).c_str(), number(r.etilde_mean).c_str());
  std::printf("\nchange from the first run (relative; event time in tu):\n");
  std::printf("%-10s %-12s %-12s %-12s %-12s %s\n", "run", "period", "amplitude", "etilde", "event_time",
              "within bounds");
  for (std::size_t i = 0; i < comparisons.size(); ++i) {
    const Comparison& c = comparisons[i];
    std::printf("%-10s %-12s %-12s %-12s %-12s %s\n", runs[i + 1].label.c_str(), number(c.period).c_str(),
                number(c.amplitude).c_str(), number(c.etilde).c_str(),
                c.same_event ? number(c.event_time).c_str() : "other event", c.converged ? "yes" : "no");
  }
}

}  // namespace

int run_check(const Scenario& scenario, const std::filesystem::path& out_dir, bool quiet, bool force) {
  const auto check_path = out_dir / "check.json";
  if (!force && std::filesystem::exists(check_path)) {
    std::fprintf(stderr, "%s: output exists (use --force to overwrite)\n", check_path.c_str());
    return kExitBadInput;
  }
  std::vector<CheckRun> runs;
  try {
    const Simulation probe(simulation_setup(scenario));
    const std::string method(probe.integrator_name());
    const std::string other = method == "dop853" ? "gauss_jackson8" : "dop853";
    const double tolerance = scenario.integrator.tolerance;
    runs.push_back(run_once(scenario, "as given", method, tolerance, quiet));
    runs.push_back(run_once(scenario, "tighter", method, std::max(tolerance / 100.0, kTightestTolerance), quiet));
    runs.push_back(run_once(scenario, "other", other, tolerance, quiet));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", scenario.path.c_str(), e.what());
    return kExitBadInput;
  }
  std::vector<Comparison> comparisons;
  bool converged = true;
  for (std::size_t i = 1; i < runs.size(); ++i) {
    comparisons.push_back(compare(runs[i], runs.front()));
    converged = converged && comparisons.back().converged;
  }
  print_table(runs, comparisons);
  try {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw IoError("cannot create " + out_dir.string() + ": " + ec.message());
    write_file_atomically(check_path, check_json(scenario, runs, comparisons, converged));
  } catch (const IoError& e) {
    std::fprintf(stderr, "formflight run --check: %s\n", e.what());
    return kExitFailure;
  }
  std::printf("%s (bounds: theta %g, etilde %g, event time %g relative); wrote %s\n",
              converged ? "converged" : "NOT converged", kThetaBound, kEtildeBound, kEventTimeBound,
              check_path.c_str());
  return converged ? kExitOk : kExitNotConverged;
}

}  // namespace ff

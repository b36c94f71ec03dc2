#include "app/sweep/sweep_run.hpp"
#include "app/run/timeseries_csv.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include "app/io/atomic_file.hpp"
#include "app/io/number_format.hpp"
#include "app/run/run_summary.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/simulation.hpp"
#include "sim/thrust/thrust.hpp"
#include "sim/units.hpp"

namespace ff::sweep {

namespace {

// The thrust acceleration magnitudes of every satellite at one sample, summed.
double thrust_magnitude_sum(const ThrustForce& thrust, const FormationState& state, std::vector<Vec3>& scratch) {
  scratch.assign(state.size(), Vec3::Zero());
  thrust.add_acceleration(state.t_tu, state.r, scratch);
  double sum = 0;
  for (const Vec3& a : scratch) sum += a.norm();
  return sum;
}

}  // namespace

std::string classify_run(const std::string& sim_status, const std::vector<PairSummary>& pairs, const SweepSpec& spec) {
  if (sim_status == "impact") return "impact";
  if (sim_status == "hyperbolic") return "escaped";
  if (sim_status == "collision") return "collided";  // the run's own event (run.min_separation_km)
  if (sim_status != "ok") return "integration_failed";
  for (const PairSummary& p : pairs)
    if (p.distance_max_km > spec.escape_km) return "escaped";
  for (const PairSummary& p : pairs)
    if (p.distance_min_km < spec.collide_km) return "collided";
  return "bounded";
}

RunMetrics execute_run(const Scenario& scenario, const SweepSpec& spec, const std::filesystem::path& run_dir) {
  const auto wall_start = std::chrono::steady_clock::now();
  const SimulationSetup setup = simulation_setup(scenario);
  Simulation sim(setup);
  const std::size_t n = setup.initial.size();
  const double window_tu = units::two_pi * std::pow(diagnose(setup.initial).satellites[0].a, 1.5);
  RunStatistics stats(n, window_tu, setup.thrust);
  const ThrustForce thrust(sim.thrust(), n);
  std::vector<Vec3> scratch;

  std::error_code ec;
  std::filesystem::create_directories(run_dir, ec);
  if (ec) throw IoError("cannot create " + run_dir.string() + ": " + ec.message());
  std::string csv;
  if (spec.timeseries) csv = timeseries_header(n);

  const double duration = scenario.run.duration_tu;
  const double sample = scenario.run.sample_tu;
  std::string status = "ok";
  double impulse = 0, previous_magnitude = 0, previous_t = 0;  // trapezoidal integral of |a| dt
  for (long long k = 0;; ++k) {
    const double t = std::min(static_cast<double>(k) * sample, duration);
    const RunStatus sim_status = sim.advance_to(t);
    if (sim_status != RunStatus::ok) status = std::string(to_string(sim_status));
    // An event's state is at its own time, before t; a failure's last good state may be a
    // sample already taken: never a row twice, never one out of order (as `formflight run`).
    if (stats.samples() == 0 || sim.state().t_tu > stats.last_time_tu()) {
      SampleDiagnostics d;
      try {
        d = diagnose(sim.state());
      } catch (const std::domain_error&) {
        status = "hyperbolic";
        break;
      }
      if (spec.timeseries) append_timeseries_row(csv, d);
      stats.add(d);
    }
    const double magnitude = thrust_magnitude_sum(thrust, sim.state(), scratch);
    if (k > 0) impulse += 0.5 * (magnitude + previous_magnitude) * (sim.state().t_tu - previous_t);
    previous_magnitude = magnitude;
    previous_t = sim.state().t_tu;
    if (status != "ok" || t >= duration) break;
  }
  const std::vector<PairSummary> pairs = pair_summaries(stats, setup);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (spec.timeseries) write_file_atomically(run_dir / "timeseries.csv", csv);
  write_file_atomically(run_dir / "summary.json", summary_json(scenario, sim, run_end(sim, status), pairs, wall_s,
                                                               stats.samples(), stats.last_time_tu()));

  RunMetrics m;
  m.sim_status = status;
  m.status = classify_run(status, pairs, spec);
  m.t_end_tu = stats.last_time_tu();
  m.steps = sim.steps();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.theta_amplitude_rad = pairs.empty() ? nan : pairs.front().theta_amplitude_rad;
  m.theta_period_tu = pairs.empty() ? nan : pairs.front().theta_period_tu;
  m.theta_period_analytic_tu = pairs.empty() ? nan : pairs.front().theta_period_analytic_tu;
  m.distance_min_km = pairs.empty() ? nan : std::numeric_limits<double>::infinity();
  m.distance_max_km = pairs.empty() ? nan : -std::numeric_limits<double>::infinity();
  for (const PairSummary& p : pairs) {
    m.distance_min_km = std::min(m.distance_min_km, p.distance_min_km);
    m.distance_max_km = std::max(m.distance_max_km, p.distance_max_km);
  }
  const double dv_mps = impulse * units::velocity_unit_kmps * 1000.0;
  m.delta_v_mps_per_year = m.t_end_tu > 0 ? dv_mps / m.t_end_tu * units::julian_year_tu : nan;
  return m;
}

std::string metrics_header() {
  return "status,sim_status,t_end_tu,theta_amplitude_rad,theta_period_tu,theta_period_analytic_tu,distance_min_km,"
         "distance_max_km,delta_v_mps_per_year,steps";
}

std::string metrics_cells(const RunMetrics& m) {
  std::string out = m.status;
  out += ',';
  out += m.sim_status;
  for (double x : {m.t_end_tu, m.theta_amplitude_rad, m.theta_period_tu, m.theta_period_analytic_tu, m.distance_min_km,
                   m.distance_max_km, m.delta_v_mps_per_year}) {
    out += ',';
    append_number(out, x);
  }
  out += ',';
  out += std::to_string(m.steps);
  return out;
}

std::string empty_metrics_cells(const std::string& status) { return status + ",,,,,,,,,"; }

}  // namespace ff::sweep

// Accuracy and cost of the integrators over long LEO arcs: force evaluations per revolution
// against the position error after 1000 revolutions, two-body (reference: the analytic Kepler
// solution) and J2 (reference: gauss_jackson8 with 400 steps per revolution, cross-checked
// against dop853 at tolerance 1e-16), plus the calibration data of gauss_jackson8.
// Prints Markdown tables (docs/PERFORMANCE.md, "Integrators").
//
// Built as build/bench/integrator_accuracy (FORMFLIGHT_BENCHMARKS).
#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sim/gravity/j2_gravity.hpp"
#include "sim/gravity/point_mass.hpp"
#include "sim/integrators/dop853.hpp"
#include "sim/integrators/gauss_jackson.hpp"
#include "sim/kepler.hpp"
#include "sim/units.hpp"

namespace {

using namespace ff;

constexpr double kRevolutions = 1000.0;

struct Run {
  FormationState state;
  double evaluations_per_rev = 0.0;
  double steps_per_rev = 0.0;
  double seconds = 0.0;
};

// Integrates `initial` over `revolutions` periods with the named method (fixed GJ steps per
// revolution when steps_per_rev > 0).
Run run(const ForceModel& model, const FormationState& initial, const std::string& method, double tolerance,
        double period_tu, double revolutions, double gj_steps_per_rev = 0.0) {
  Acceleration f(model);
  IntegratorOptions options;
  options.tolerance = tolerance;
  if (gj_steps_per_rev > 0.0) options.initial_step_tu = period_tu / gj_steps_per_rev;
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<Integrator> integrator;
  if (method == "dop853") integrator = std::make_unique<Dop853>(f, initial, options);
  else integrator = std::make_unique<GaussJackson8>(f, initial, options);
  Run result;
  integrator->advance_to(initial.t_tu + revolutions * period_tu, result.state);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.evaluations_per_rev = static_cast<double>(f.evaluations()) / revolutions;
  result.steps_per_rev = static_cast<double>(integrator->steps()) / revolutions;
  return result;
}

double max_position_error_m(const FormationState& a, const FormationState& b) {
  double e = 0.0;
  for (std::size_t k = 0; k < a.r.size(); ++k) e = std::max(e, (a.r[k] - b.r[k]).norm());
  return units::re_to_km(e) * 1000.0;
}

// Error of the separation r_2 - r_1 (the formation geometry).
double separation_error_m(const FormationState& a, const FormationState& b) {
  return units::re_to_km(((a.r[1] - a.r[0]) - (b.r[1] - b.r[0])).norm()) * 1000.0;
}

KeplerElements leo(double a_km, double e) {
  KeplerElements el;
  el.a = units::km_to_re(a_km);
  el.e = e;
  el.i_rad = 30.0 * units::deg;
  el.raan_rad = 0.3;
  el.argp_rad = 1.0;
  el.mean_anomaly_rad = 0.2;
  return el;
}

FormationState state_of(const std::vector<KeplerElements>& elements) {
  FormationState s;
  for (const KeplerElements& el : elements) {
    const CartesianState c = elements_to_state(el);
    s.r.push_back(c.r);
    s.v.push_back(c.v);
  }
  return s;
}

void calibration() {
  std::printf("\n### gauss_jackson8 calibration (two-body, a = 7000 km, e = 0.01)\n\n");
  std::printf(
      "| steps/rev | evaluations/rev | rel. error after 1 rev | rel. error after 1000 revs |\n|---|---|---|---|\n");
  const PointMass model;
  const KeplerElements el = leo(7000.0, 0.01);
  const FormationState initial = state_of({el});
  const double n = std::sqrt(1.0 / (el.a * el.a * el.a)), period = units::two_pi / n;
  for (double steps : {24.0, 32.0, 40.0, 50.0, 64.0, 80.0, 100.0, 128.0, 160.0, 200.0, 256.0, 320.0}) {
    double errors[2];
    double evals = 0.0;
    int i = 0;
    for (double revs : {1.0, kRevolutions}) {
      const Run r = run(model, initial, "gauss_jackson8", 1e-12, period, revs, steps);
      KeplerElements exact = el;
      exact.mean_anomaly_rad += n * revs * period;
      errors[i++] = (r.state.r[0] - elements_to_state(exact).r).norm() / el.a;
      evals = r.evaluations_per_rev;
    }
    std::printf("| %.0f | %.1f | %.2e | %.2e |\n", steps, evals, errors[0], errors[1]);
  }
}

void two_body_table(double a_km, double e) {
  std::printf("\n### Two-body, a = %.0f km, e = %.2f, %.0f revolutions (reference: analytic Kepler)\n\n", a_km, e,
              kRevolutions);
  std::printf("| method | tolerance | steps/rev | evaluations/rev | position error (m) | relative | time (s) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  const PointMass model;
  const KeplerElements el = leo(a_km, e);
  const FormationState initial = state_of({el});
  const double n = std::sqrt(1.0 / (el.a * el.a * el.a)), period = units::two_pi / n;
  KeplerElements exact_el = el;
  exact_el.mean_anomaly_rad += n * kRevolutions * period;
  FormationState exact = state_of({exact_el});
  for (const std::string method : {"dop853", "gauss_jackson8"})
    for (double tol : {1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15}) {
      const Run r = run(model, initial, method, tol, period, kRevolutions);
      const double err_m = max_position_error_m(r.state, exact);
      std::printf("| %s | %.0e | %.1f | %.1f | %.3g | %.2e | %.2f |\n", method.c_str(), tol, r.steps_per_rev,
                  r.evaluations_per_rev, err_m, err_m / 1000.0 / a_km, r.seconds);
    }
}

void j2_table() {
  std::printf("\n### J2, two satellites (a = 7000 / 7001 km, e = 0.01, i = 30 deg), %.0f revolutions\n\n",
              kRevolutions);
  ForceSum model;
  model.add(std::make_unique<PointMass>());
  model.add(std::make_unique<J2Gravity>());
  KeplerElements el1 = leo(7000.0, 0.01), el2 = leo(7001.0, 0.01);
  el2.argp_rad += units::pi;  // the paper's recipe for N = 2: omega + 180 deg, M - 180 deg
  el2.mean_anomaly_rad -= units::pi;
  const FormationState initial = state_of({el1, el2});
  const double period = units::two_pi * std::sqrt(el1.a * el1.a * el1.a);
  const Run reference = run(model, initial, "gauss_jackson8", 1e-12, period, kRevolutions, 400.0);
  const Run check = run(model, initial, "dop853", 1e-16, period, kRevolutions);
  std::printf(
      "Reference: gauss_jackson8 with 400 steps/rev; dop853 at 1e-16 differs from it by %.3g m "
      "(positions), %.3g m (separation).\n\n",
      max_position_error_m(check.state, reference.state), separation_error_m(check.state, reference.state));
  std::printf(
      "| method | tolerance | steps/rev | evaluations/rev | position error (m) | separation error (m) | time (s) |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const std::string method : {"dop853", "gauss_jackson8"})
    for (double tol : {1e-9, 1e-10, 1e-11, 1e-12, 1e-13, 1e-14, 1e-15}) {
      const Run r = run(model, initial, method, tol, period, kRevolutions);
      std::printf("| %s | %.0e | %.1f | %.1f | %.3g | %.3g | %.2f |\n", method.c_str(), tol, r.steps_per_rev,
                  r.evaluations_per_rev, max_position_error_m(r.state, reference.state),
                  separation_error_m(r.state, reference.state), r.seconds);
    }
}

}  // namespace

int main() {
  calibration();
  two_body_table(7000.0, 0.01);
  two_body_table(8000.0, 0.1);
  two_body_table(10000.0, 0.3);
  two_body_table(15000.0, 0.5);
  j2_table();
  return 0;
}

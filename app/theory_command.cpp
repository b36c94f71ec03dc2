// `formflight theory`: prints the paper's averaged-theory coefficients, computed by quadrature in
// sim/theory.cpp, and optionally the predicted theta period of one two-satellite configuration.
//
//   formflight theory [--json] [--a-km A --etilde E --epsilon EPS [--power N] [--thrusters all|one]]
//
// Without options: mean_delta_coeff, theta2_coeff, theta_ddot_coeff and F_n''(0) (d2_by_power) for
// n = -4, -3.5, ..., 4 (n != 0). --a-km, --etilde and --epsilon go together and add the theta
// period for R12 = epsilon Delta^n (Delta in R_E; for n = 1, epsilon is the thruster acceleration
// in GM_E/R_E^2, i.e. in units of 9.7983 m/s^2). --thrusters all: both satellites of the pair carry
// a thruster (omega^2 factor 6, the paper's case); one: only one does (factor 3, period x sqrt 2).
// --json prints exactly one JSON object, numbers with 17 significant digits (round-trip exact).
// Bad option values: a one-line message on stderr and exit code 2.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.hpp"
#include "app/json_writer.hpp"
#include "sim/theory.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

struct TheoryOptions {
  bool json = false;
  double a_km = 0.0;
  double etilde = 0.0;
  double epsilon = 0.0;
  double power = 1.0;
  std::string thrusters = "all";
  CLI::Option* a_km_option = nullptr;
  CLI::Option* etilde_option = nullptr;
  CLI::Option* epsilon_option = nullptr;
  CLI::Option* power_option = nullptr;
  CLI::Option* thrusters_option = nullptr;
};

struct PowerValue {
  double n;
  double value;
};

struct PeriodPrediction {
  double a_km, etilde, epsilon, power;
  std::string thrusters;
  double thrusters_factor;
  double omega_rad_per_tu, period_tu, period_days;
};

struct TheoryReport {
  double mean_delta_coeff, theta2_coeff, theta_ddot_coeff;
  std::vector<PowerValue> d2_by_power;
  bool has_period = false;
  PeriodPrediction period{};
};

std::string shown(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

// Checks the option values; returns an empty string when they are usable, else the message.
std::string validate(const TheoryOptions& o) {
  const bool have_a = o.a_km_option->count() > 0;
  const bool have_e = o.etilde_option->count() > 0;
  const bool have_eps = o.epsilon_option->count() > 0;
  const bool any = have_a || have_e || have_eps;
  if (any && !(have_a && have_e && have_eps)) return "--a-km, --etilde and --epsilon must be given together";
  if (!any && (o.power_option->count() > 0 || o.thrusters_option->count() > 0))
    return "--power and --thrusters need --a-km, --etilde and --epsilon";
  if (!any) return {};
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(o.a_km)) return "--a-km must be a finite number > 0, got " + shown(o.a_km);
  if (!positive(o.etilde)) return "--etilde must be a finite number > 0, got " + shown(o.etilde);
  if (!positive(o.epsilon)) return "--epsilon must be a finite number > 0, got " + shown(o.epsilon);
  if (!std::isfinite(o.power) || o.power == 0.0) return "--power must be a finite number != 0, got " + shown(o.power);
  return {};
}

TheoryReport compute_report(const TheoryOptions& o) {
  TheoryReport report{theory::mean_delta_coeff(), theory::theta2_coeff(), theory::theta_ddot_coeff(), {}};
  // n = -4 + 0.5 k is exact in binary; k = 8 (n = 0) is excluded: Delta^0 exerts no force.
  for (int k = 0; k <= 16; ++k) {
    if (k == 8) continue;
    const double n = -4.0 + 0.5 * k;
    report.d2_by_power.push_back({n, theory::d2_by_power(n)});
  }
  if (o.a_km_option->count() > 0) {
    const double factor = o.thrusters == "one" ? theory::kOneThrusterFactor : theory::kBothThrustersFactor;
    const PowerTerm term{o.power, o.epsilon};
    const std::span<const PowerTerm> terms(&term, 1);
    const double omega = theory::theta_angular_frequency_km(o.a_km, o.etilde, terms, factor);
    const double period_tu = theory::theta_period_tu_km(o.a_km, o.etilde, terms, factor);
    report.has_period = true;
    report.period = {
        o.a_km, o.etilde, o.epsilon, o.power, o.thrusters, factor, omega, period_tu, units::tu_to_days(period_tu)};
  }
  return report;
}

std::string format_json(const TheoryReport& r) {
  JsonWriter w;
  w.begin_object()
      .value("mean_delta_coeff", r.mean_delta_coeff)
      .value("theta2_coeff", r.theta2_coeff)
      .value("theta_ddot_coeff", r.theta_ddot_coeff);
  w.begin_array("d2_by_power");
  for (const PowerValue& p : r.d2_by_power) w.begin_object().value("n", p.n).value("value", p.value).end_object();
  w.end_array();
  if (r.has_period) {
    const PeriodPrediction& p = r.period;
    w.value("thrusters", p.thrusters)
        .value("a_km", p.a_km)
        .value("etilde", p.etilde)
        .value("epsilon", p.epsilon)
        .value("power", p.power)
        .value("thrusters_factor", p.thrusters_factor)
        .value("theta_angular_frequency_rad_per_tu", p.omega_rad_per_tu)
        .value("theta_period_tu", p.period_tu)
        .value("theta_period_days", p.period_days);
  }
  w.end_object();
  return w.str();
}

std::string format_table(const TheoryReport& r) {
  std::string out;
  char line[160];
  auto add = [&](const char* format, auto... values) {
    std::snprintf(line, sizeof line, format, values...);
    out += line;
  };
  out += "Averaged theory of theta (Mikkola & Prioroc), by trapezoid quadrature over w\n";
  out += "Delta^2 = a^2 (etilde^2 cos^2 w + (theta + 2 etilde sin w)^2)\n\n";
  add("  %-18s %#-20.12g %s\n", "mean_delta_coeff", r.mean_delta_coeff,
      "<Delta>/(a etilde) at theta = 0 (paper 1.542)");
  add("  %-18s %#-20.12g %s\n", "theta2_coeff", r.theta2_coeff,
      "<Delta>/a = c0 etilde + c theta^2/etilde (paper 0.1426)");
  add("  %-18s %#-20.12g %s\n", "theta_ddot_coeff", r.theta_ddot_coeff,
      "theta'' = -c eps theta/(a etilde), 2 thrusters (paper 1.711)");
  out += "\nd2_by_power: F_n''(0) = d^2/dtheta^2 [etilde^(2-n) <Delta^n>] at theta = 0, a = 1 (paper Fig. 7)\n";
  add("  %6s  %s\n", "n", "F_n''(0)");
  for (const PowerValue& p : r.d2_by_power) add("  %6.1f  %#.12g\n", p.n, p.value);
  if (r.has_period) {
    const PeriodPrediction& p = r.period;
    out += "\ntheta oscillation for R12 = epsilon Delta^n (theta'' = -omega^2 theta)\n";
    add("  %-20s %.12g\n", "a_km", p.a_km);
    add("  %-20s %.12g\n", "etilde", p.etilde);
    add("  %-20s %.12g\n", "epsilon", p.epsilon);
    add("  %-20s %.12g\n", "power n", p.power);
    add("  %-20s %s (omega^2 factor %g)\n", "thrusters", p.thrusters.c_str(), p.thrusters_factor);
    add("  %-20s %.12g\n", "omega_rad_per_tu", p.omega_rad_per_tu);
    add("  %-20s %.12g\n", "theta_period_tu", p.period_tu);
    add("  %-20s %.12g\n", "theta_period_days", p.period_days);
  }
  return out;
}

}  // namespace

void add_theory_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<TheoryOptions>();
  CLI::App* sub = root.add_subcommand("theory", "print the paper's averaged-theory coefficients and theta period");
  sub->add_flag("--json", options->json, "print one JSON object instead of a table");
  options->a_km_option = sub->add_option("--a-km", options->a_km, "semi-major axis a in km (> 0)");
  options->etilde_option = sub->add_option("--etilde", options->etilde, "relative eccentricity |e2 - e1| (> 0)");
  options->epsilon_option = sub->add_option(
      "--epsilon", options->epsilon, "R12 = epsilon Delta^n; for n = 1 the thrust in GM_E/R_E^2 (the paper's g) (> 0)");
  options->power_option = sub->add_option("--power", options->power, "power n of Delta in R12 (!= 0, default 1)");
  options->thrusters_option =
      sub->add_option("--thrusters", options->thrusters, "all: both satellites thrust (default); one: only one")
          ->check(CLI::IsMember({"all", "one"}));
  sub->callback([options, &exit_code] {
    const std::string problem = validate(*options);
    if (!problem.empty()) {
      std::fprintf(stderr, "formflight theory: %s\n", problem.c_str());
      exit_code = kExitBadInput;
      return;
    }
    std::string text;
    try {
      const TheoryReport report = compute_report(*options);
      text = options->json ? format_json(report) : format_table(report);
    } catch (const std::logic_error& e) {  // invalid_argument or domain_error: caused by the inputs
      std::fprintf(stderr, "formflight theory: %s\n", e.what());
      exit_code = kExitBadInput;
      return;
    }
    std::fputs(text.c_str(), stdout);
    exit_code = std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
  });
}

}  // namespace ff

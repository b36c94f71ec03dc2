// `formflight theory`: prints the paper's averaged-theory coefficients, computed by quadrature in
// sim/theory/theory.cpp, and optionally the predicted theta period of one two-satellite configuration.
//
//   formflight theory [--json] [--a-km A --etilde E --epsilon EPS [--power N] [--thrusters all|one]
//                               [--delta-a-km D | --theta-amplitude-rad X]]
//   formflight theory SCENARIO.toml [--json]
//
// Without options: mean_delta_coeff, theta2_coeff, theta_ddot_coeff and F_n''(0) (d2_by_power) for
// n = -4, -3.5, ..., 4 (n != 0). --a-km, --etilde and --epsilon go together and add the theta
// period for R12 = epsilon Delta^n (Delta in R_E; for n = 1, epsilon is the thruster acceleration
// in GM_E/R_E^2, i.e. in units of 9.7983 m/s^2). --thrusters all: both satellites of the pair carry
// a thruster (omega^2 factor 6, the paper's case); one: only one does (factor 3, period x sqrt 2).
// --delta-a-km (the mean a2 - a1 at theta = 0) or --theta-amplitude-rad adds the amplitude and the
// anharmonic period (sim/theory/anharmonic_theta.hpp). With a scenario file: the prediction for its pair
// from the initial states (app/scenario/scenario_theory.hpp, docs/THEORY.md).
// --json prints exactly one JSON object, numbers with 17 significant digits (round-trip exact).
// Bad option values or inputs that are not physical: a one-line message on stderr and exit code 2.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "app/cli/commands.hpp"
#include "app/io/json_writer.hpp"
#include "app/run/theory_scenario_report.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "app/scenario/scenario_theory.hpp"
#include "sim/theory/anharmonic_theta.hpp"
#include "sim/theory/theory.hpp"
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
  double delta_a_km = 0.0;
  double theta_amplitude_rad = 0.0;
  std::string scenario_path;
  CLI::Option* delta_a_option = nullptr;
  CLI::Option* amplitude_option = nullptr;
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
  bool has_amplitude = false;
  double amplitude_ratio, amplitude_rad, anharmonic_factor, anharmonic_period_tu;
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

// The ranges in which the inputs describe a real pair of Earth satellites (docs/THEORY.md).
constexpr double kMoonDistanceKm = 384400.0;

std::string plausibility(const TheoryOptions& o) {
  if (o.a_km <= units::earth_radius_km) return "--a-km " + shown(o.a_km) + " is inside the Earth (R_E = 6378.137 km)";
  if (o.a_km > kMoonDistanceKm)
    return "--a-km " + shown(o.a_km) + " is beyond the Moon (384400 km): the pair is no longer an Earth formation";
  // Each orbit needs its perigee above the surface, e_k < 1 - R_E / a, and etilde <= e1 + e2.
  const double etilde_max = 2.0 * (1.0 - units::earth_radius_km / o.a_km);
  if (o.etilde >= etilde_max)
    return "--etilde " + shown(o.etilde) + " is not physical: with both perigees above the surface etilde < " +
           shown(etilde_max) + " at a = " + shown(o.a_km) + " km";
  const double a = units::km_to_re(o.a_km);
  if (o.power == 1.0 && o.epsilon >= 1.0 / (a * a))
    return "--epsilon " + shown(o.epsilon) + " is not a weak thrust: it exceeds the Earth's gravity at a (" +
           shown(1.0 / (a * a)) + " GM_E/R_E^2)";
  if (o.amplitude_option->count() > 0 && !(std::isfinite(o.theta_amplitude_rad) && o.theta_amplitude_rad >= 0.0 &&
                                           o.theta_amplitude_rad < theory::kAmplitudeSearchLimit * o.etilde))
    return "--theta-amplitude-rad must be >= 0 and below 1.975 etilde (the pair collides at 2 etilde), got " +
           shown(o.theta_amplitude_rad);
  if (o.delta_a_option->count() > 0 && !(std::isfinite(o.delta_a_km) && std::abs(o.delta_a_km) < 0.01 * o.a_km))
    return "--delta-a-km must be finite and below 1 % of a, got " + shown(o.delta_a_km);
  return {};
}

// Checks the option values; returns an empty string when they are usable, else the message.
std::string validate(const TheoryOptions& o) {
  const bool have_a = o.a_km_option->count() > 0;
  const bool have_e = o.etilde_option->count() > 0;
  const bool have_eps = o.epsilon_option->count() > 0;
  const bool any = have_a || have_e || have_eps;
  if (any && !(have_a && have_e && have_eps)) return "--a-km, --etilde and --epsilon must be given together";
  const bool amplitude_given = o.delta_a_option->count() > 0 || o.amplitude_option->count() > 0;
  if (!o.scenario_path.empty() &&
      (any || amplitude_given || o.power_option->count() > 0 || o.thrusters_option->count() > 0))
    return "a scenario file takes no --a-km, --etilde, --epsilon, --power, --thrusters, --delta-a-km or "
           "--theta-amplitude-rad";
  if (!any && (o.power_option->count() > 0 || o.thrusters_option->count() > 0 || amplitude_given))
    return "--power, --thrusters, --delta-a-km and --theta-amplitude-rad need --a-km, --etilde and --epsilon";
  if (o.delta_a_option->count() > 0 && o.amplitude_option->count() > 0)
    return "give --delta-a-km or --theta-amplitude-rad, not both";
  if (!any) return {};
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(o.a_km)) return "--a-km must be a finite number > 0, got " + shown(o.a_km);
  if (!positive(o.etilde)) return "--etilde must be a finite number > 0, got " + shown(o.etilde);
  if (!positive(o.epsilon)) return "--epsilon must be a finite number > 0, got " + shown(o.epsilon);
  if (!std::isfinite(o.power) || o.power == 0.0) return "--power must be a finite number != 0, got " + shown(o.power);
  return plausibility(o);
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
    if (o.delta_a_option->count() > 0 || o.amplitude_option->count() > 0) {
      PeriodPrediction& p = report.period;
      const theory::ThetaPotential potential{units::km_to_re(o.a_km), o.etilde, {term}, factor};
      p.has_amplitude = true;
      if (o.amplitude_option->count() > 0) {
        p.amplitude_ratio = o.theta_amplitude_rad / o.etilde;
      } else {
        // theta'(0) = -(3/2) n delta_a / a at theta = 0, in t = theta / etilde.
        const double a = units::km_to_re(o.a_km);
        const double rate = -1.5 * std::pow(a, -1.5) * units::km_to_re(o.delta_a_km) / a / o.etilde;
        p.amplitude_ratio = theory::theta_amplitude_ratio(potential, 0.0, rate);
      }
      p.amplitude_rad = p.amplitude_ratio * o.etilde;
      p.anharmonic_period_tu = theory::anharmonic_period_tu(potential, p.amplitude_ratio);
      p.anharmonic_factor = p.anharmonic_period_tu / p.period_tu;
    }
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
        .value("omega_rad_per_tu", p.omega_rad_per_tu)
        .value("theta_period_tu", p.period_tu)
        .value("theta_period_days", p.period_days);
    if (p.has_amplitude)
      w.value("amplitude_ratio", p.amplitude_ratio)
          .value("theta_amplitude_rad", p.amplitude_rad)
          .value("anharmonic_factor", p.anharmonic_factor)
          .value("theta_period_anharmonic_tu", p.anharmonic_period_tu)
          .value("theta_period_anharmonic_days", units::tu_to_days(p.anharmonic_period_tu));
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
    if (p.has_amplitude) {
      out += "\nwith the amplitude (exact averaged equation, docs/THEORY.md)\n";
      add("  %-28s %.12g\n", "amplitude_ratio", p.amplitude_ratio);
      add("  %-28s %.12g\n", "theta_amplitude_rad", p.amplitude_rad);
      add("  %-28s %.12g\n", "anharmonic_factor", p.anharmonic_factor);
      add("  %-28s %.12g\n", "theta_period_anharmonic_tu", p.anharmonic_period_tu);
      add("  %-28s %.12g\n", "theta_period_anharmonic_days", units::tu_to_days(p.anharmonic_period_tu));
    }
  }
  return out;
}

// `formflight theory SCENARIO`: bad scenarios exit 2 with FILE:LINE:COL; a scenario that the theory
// does not cover is an answer (valid = false and the reason), exit 0.
int predict_scenario(const TheoryOptions& o) {
  std::string text;
  try {
    const Scenario scenario = load_scenario(o.scenario_path, asset_directory());
    const SimulationSetup setup = simulation_setup(scenario);
    const theory::ThetaPrediction prediction = predict_setup_theta(setup);
    text = o.json ? theta_prediction_json(scenario, prediction) : theta_prediction_table(scenario, prediction);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::logic_error& e) {  // an impossible formation, or a start off any ellipse
    std::fprintf(stderr, "%s: %s\n", o.scenario_path.c_str(), e.what());
    return kExitBadInput;
  }
  std::fputs(text.c_str(), stdout);
  return std::fflush(stdout) == 0 ? kExitOk : kExitFailure;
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
  options->delta_a_option = sub->add_option(
      "--delta-a-km", options->delta_a_km, "mean a2 - a1 in km at theta = 0: adds the amplitude and anharmonic period");
  options->amplitude_option = sub->add_option("--theta-amplitude-rad", options->theta_amplitude_rad,
                                              "theta amplitude in rad (< 2 etilde): adds the anharmonic period");
  sub->add_option("scenario", options->scenario_path,
                  "scenario file: predict its pair's theta period and amplitude from the initial states");
  sub->callback([options, &exit_code] {
    const std::string problem = validate(*options);
    if (!problem.empty()) {
      std::fprintf(stderr, "formflight theory: %s\n", problem.c_str());
      exit_code = kExitBadInput;
      return;
    }
    std::string text;
    if (!options->scenario_path.empty()) {
      exit_code = predict_scenario(*options);
      return;
    }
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

// `formflight bench propagate [--span TU] [--peer]`: the paper's full two-satellite run (36x36 +
// Sun + Moon + thrust 1e-6, 1e5 tu by default) with each integrator, against a reference run of
// dop853 at a much tighter tolerance; accuracy is max |theta - theta_ref| over the samples, cost
// is CPU and wall time and force evaluations per orbit. --peer also runs bench/peers/odeint_peer
// (Boost.odeint + GeographicLib + ERFA, build/bench/odeint_peer) at several tolerances and prints
// our time over the peer's at equal (or better) theta accuracy.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/bench/bench_commands.hpp"
#include "app/io/child_process.hpp"
#include "app/io/exit_codes.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/diagnostics/relative_motion.hpp"
#include "sim/diagnostics/run_statistics.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff {

std::string full_model_scenario(int satellites, double duration_tu) {
  std::ostringstream toml;
  toml.precision(17);
  toml << "title = \"bench: full model, " << satellites << " satellites\"\n"
       << "[model]\ngravity = \"harmonics\"\nfield = \"egm96_to36\"\ndegree = 36\norder = 36\nearth_rotation = true\n"
       << "third_bodies = [\"sun\", \"moon\"]\nepoch = \"2015-01-01T00:00:00\"\n"
       << "[thrust]\nepsilon = 1e-6\nthrusters = \"all\"\n"
       << "[formation]\nsatellites = " << satellites << "\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\ni_deg = 30.0\n"
       << "[run]\nduration_tu = " << duration_tu << "\nsample_tu = 0.5\n";
  return toml.str();
}

namespace {

struct PropagateOptions {
  double span_tu = 1e5;
  double sample_tu = 1.0;
  double reference_tolerance = 1e-15;
  std::vector<std::string> ours = {"gauss_jackson8:1e-12", "gauss_jackson8:1e-13", "dop853:1e-12", "dop853:1e-13"};
  std::vector<std::string> peers = {"bs:1e-10",    "bs:1e-11",    "bs:1e-12",   "bs:1e-13",
                                    "rkf78:1e-11", "rkf78:1e-12", "rkf78:1e-13"};
  bool peer = false;
  std::string peer_binary;
};

struct Measured {
  std::string label;
  double max_dtheta_rad = 0.0;
  double cpu_s = 0.0, wall_s = 0.0;
  double evaluations_per_orbit = 0.0;
  bool ok = false;
};

std::pair<std::string, double> method_and_tolerance(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) throw std::invalid_argument("expected METHOD:TOLERANCE, got " + spec);
  return {spec.substr(0, colon), std::stod(spec.substr(colon + 1))};
}

double theta_of(const FormationState& s) { return diagnose(s).pairs.at(0).theta_rad; }

// |a - b| for angles (wrapped to (-pi, pi]).
double angle_difference(double a, double b) { return std::abs(std::remainder(a - b, units::two_pi)); }

// Our run: the Simulation of `setup` with the given method and tolerance, sampled every sample_tu.
std::vector<double> our_thetas(SimulationSetup setup, const std::string& method, double tolerance,
                               const PropagateOptions& o, Measured& m) {
  setup.method = method;
  setup.options.tolerance = tolerance;
  const double cpu_start = process_cpu_seconds();
  const auto wall_start = std::chrono::steady_clock::now();
  Simulation sim(setup);
  std::vector<double> thetas;
  for (long long k = 0;; ++k) {
    const double t = std::min(static_cast<double>(k) * o.sample_tu, o.span_tu);
    if (sim.advance_to(t) != RunStatus::ok) return thetas;
    thetas.push_back(theta_of(sim.state()));
    if (t >= o.span_tu) break;
  }
  m.cpu_s = process_cpu_seconds() - cpu_start;
  m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const double period_tu = units::two_pi * std::pow(diagnose(setup.initial).satellites[0].a, 1.5);
  m.evaluations_per_orbit = static_cast<double>(sim.force_evaluations()) / (o.span_tu / period_tu);
  m.ok = true;
  return thetas;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return NAN;
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) worst = std::max(worst, angle_difference(a[k], b[k]));
  return worst;
}

// The peer in SI units: writes the initial state, runs it, reads its samples back into thetas.
std::vector<double> peer_thetas(const SimulationSetup& setup, const std::string& method, double tolerance,
                                const PropagateOptions& o, const std::filesystem::path& folder, Measured& m) {
  const double metre = units::earth_radius_km * 1000.0, mps = metre / units::time_unit_s;
  const auto state_path = folder / "state.txt", out_path = folder / "samples.bin";
  {
    std::ofstream state(state_path);
    state.precision(17);
    state << setup.gravity.epoch.jd1_tt << ' ' << setup.gravity.epoch.jd2_tt << '\n';
    for (std::size_t k = 0; k < setup.initial.size(); ++k) {
      const Vec3 r = setup.initial.r[k] * metre, v = setup.initial.v[k] * mps;
      state << r.x() << ' ' << r.y() << ' ' << r.z() << ' ' << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    }
  }
  char number[64];
  const auto text = [&](double x) {
    std::snprintf(number, sizeof number, "%.17g", x);
    return std::string(number);
  };
  const ChildRun run =
      run_child({o.peer_binary, "--gfc", setup.gravity.field_path, "--state", state_path.string(), "--span-s",
                 text(o.span_tu * units::time_unit_s), "--sample-s", text(o.sample_tu * units::time_unit_s), "--method",
                 method, "--tolerance", text(tolerance), "--out", out_path.string()});
  std::vector<double> thetas;
  long long evaluations = 0;
  double peer_cpu = 0.0, peer_wall = 0.0;
  if (!run.ok || std::sscanf(run.stdout_text.c_str(), "evaluations %lld cpu_s %lf wall_s %lf", &evaluations, &peer_cpu,
                             &peer_wall) != 3)
    return thetas;
  std::ifstream in(out_path, std::ios::binary);
  double values[12];
  FormationState s;
  s.r.resize(2);
  s.v.resize(2);
  while (in.read(reinterpret_cast<char*>(values), sizeof values)) {
    for (int k = 0; k < 2; ++k) {
      s.r[k] = Vec3(values[6 * k], values[6 * k + 1], values[6 * k + 2]) / metre;
      s.v[k] = Vec3(values[6 * k + 3], values[6 * k + 4], values[6 * k + 5]) / mps;
    }
    thetas.push_back(theta_of(s));
  }
  // The peer's own timing of the integration (its start-up and file reading excluded, as for ours).
  m.cpu_s = peer_cpu;
  m.wall_s = peer_wall;
  const double period_tu = units::two_pi * std::pow(diagnose(setup.initial).satellites[0].a, 1.5);
  m.evaluations_per_orbit = static_cast<double>(evaluations) / (o.span_tu / period_tu);
  m.ok = true;
  return thetas;
}

void print_row(const Measured& m) {
  if (!m.ok) {
    std::printf("| %s | failed | | | |\n", m.label.c_str());
  } else {
    std::printf("| %s | %.2e | %.1f | %.2f | %.2f |\n", m.label.c_str(), m.max_dtheta_rad, m.evaluations_per_orbit,
                m.cpu_s, m.wall_s);
  }
  std::fflush(stdout);
}

int bench_propagate(const PropagateOptions& o) {
  try {
    if (!(o.span_tu > 0) || !(o.sample_tu > 0)) throw std::invalid_argument("--span and --sample must be positive");
    const Scenario scenario =
        parse_scenario(full_model_scenario(2, o.span_tu), "bench scenario", ".", asset_directory());
    const SimulationSetup setup = simulation_setup(scenario);
    std::printf(
        "bench propagate: two satellites, EGM96 36x36 rotating + Sun + Moon + thrust 1e-6, span %.6g tu "
        "(%.1f days), theta sampled every %g tu; reference dop853 at tolerance %g\n",
        o.span_tu, o.span_tu / units::day_tu, o.sample_tu, o.reference_tolerance);
    std::printf(
        "| run | max abs(theta - theta_ref) (rad) | evaluations/orbit | CPU s | wall s |\n|---|---|---|---|---|\n");
    char label[64];
    std::snprintf(label, sizeof label, "reference dop853:%g", o.reference_tolerance);
    Measured reference{label};
    const auto theta_ref = our_thetas(setup, "dop853", o.reference_tolerance, o, reference);
    print_row(reference);
    if (!reference.ok) return kExitFailure;

    std::vector<Measured> ours, peers;
    for (const auto& spec : o.ours) {
      const auto [method, tolerance] = method_and_tolerance(spec);
      Measured m{"formflight " + spec};
      const auto thetas = our_thetas(setup, method, tolerance, o, m);
      m.max_dtheta_rad = max_difference(thetas, theta_ref);
      m.ok = m.ok && std::isfinite(m.max_dtheta_rad);
      print_row(m);
      ours.push_back(m);
    }
    if (o.peer) {
      if (!std::filesystem::exists(o.peer_binary)) {
        std::printf("peer skipped: no %s (build the odeint_peer target)\n", o.peer_binary.c_str());
      } else {
        const std::filesystem::path folder =
            std::filesystem::temp_directory_path() / ("formflight_peer_" + std::to_string(::getpid()));
        std::filesystem::create_directories(folder);
        for (const auto& spec : o.peers) {
          const auto [method, tolerance] = method_and_tolerance(spec);
          Measured m{"odeint peer " + spec};
          const auto thetas = peer_thetas(setup, method, tolerance, o, folder, m);
          m.max_dtheta_rad = max_difference(thetas, theta_ref);
          m.ok = m.ok && std::isfinite(m.max_dtheta_rad);
          print_row(m);
          peers.push_back(m);
        }
        std::filesystem::remove_all(folder);
      }
    }
    // Equal accuracy: for each of our runs, the cheapest peer run at least as accurate.
    for (const auto& m : ours) {
      if (!m.ok || peers.empty()) continue;
      const Measured* best = nullptr;
      for (const auto& p : peers)
        if (p.ok && p.max_dtheta_rad <= m.max_dtheta_rad && (!best || p.cpu_s < best->cpu_s)) best = &p;
      if (best) {
        std::printf("equal accuracy: %s (%.2e rad) vs %s (%.2e rad): peer / formflight CPU time = %.1f, wall = %.1f\n",
                    m.label.c_str(), m.max_dtheta_rad, best->label.c_str(), best->max_dtheta_rad, best->cpu_s / m.cpu_s,
                    best->wall_s / m.wall_s);
      } else {
        std::printf("equal accuracy: %s (%.2e rad): no peer run reached it at the tolerances tried\n", m.label.c_str(),
                    m.max_dtheta_rad);
      }
    }
    return kExitOk;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight bench propagate: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace

void add_bench_propagate_command(CLI::App& bench, int& exit_code) {
  auto o = std::make_shared<PropagateOptions>();
  o->peer_binary = executable_folder() + "/bench/odeint_peer";
  CLI::App* cmd = bench.add_subcommand(
      "propagate", "the paper's full two-satellite run with each integrator (and --peer: Boost.odeint)");
  cmd->add_option("--span", o->span_tu, "simulated time, tu (the paper: 1e5)")->capture_default_str();
  cmd->add_option("--sample", o->sample_tu, "theta sampling interval, tu")->capture_default_str();
  cmd->add_option("--reference-tolerance", o->reference_tolerance, "dop853 tolerance of the reference run")
      ->capture_default_str();
  cmd->add_option("--ours", o->ours, "METHOD:TOLERANCE runs of formflight")->capture_default_str();
  cmd->add_option("--peers", o->peers, "bs|rkf78:TOLERANCE runs of the odeint peer")->capture_default_str();
  cmd->add_flag("--peer", o->peer, "also run the Boost.odeint + GeographicLib peer");
  cmd->add_option("--peer-binary", o->peer_binary, "the peer executable")->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = bench_propagate(*o); });
}

}  // namespace ff

// `formflight bench scaling [--satellites 2,3,6,24,96] [--span TU]`: the full model (36x36 + Sun +
// Moon + thrust) for formations of N satellites with the default integrator of each N, simulated
// days per CPU second and per wall second, and the cost per force evaluation and satellite (how it
// grows with N). The peer in the same run is formflight itself with the gravity field evaluated one
// satellite at a time (GravityLanes::scalar), which gives the same bits: the ratio is the gain of
// the batched (satellite-lane) path.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/bench/bench_commands.hpp"
#include "app/io/child_process.hpp"
#include "app/io/exit_codes.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/gravity/spherical_harmonics.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

struct ScalingOptions {
  std::vector<int> satellites = {2, 3, 6, 24, 96};
  double span_tu = units::day_tu;
};

struct ScalingRun {
  double cpu_s = 0.0, wall_s = 0.0;
  std::uint64_t evaluations = 0;
  std::string integrator;
};

// Sets the gravity kernel of a simulation's spherical-harmonic model (the force sum owns it).
void set_gravity_lanes(const Simulation& sim, GravityLanes lanes) {
  const auto* sum = dynamic_cast<const ForceSum*>(&sim.forces());
  if (!sum) return;
  for (const auto& model : sum->models())
    if (auto* harmonics = dynamic_cast<SphericalHarmonicGravity*>(model.get())) harmonics->set_lanes(lanes);
}

ScalingRun run_once(const SimulationSetup& setup, double span_tu, GravityLanes lanes) {
  ScalingRun run;
  const double cpu_start = process_cpu_seconds();
  const auto wall_start = std::chrono::steady_clock::now();
  Simulation sim(setup);
  set_gravity_lanes(sim, lanes);
  if (sim.advance_to(span_tu) != RunStatus::ok) throw std::runtime_error("the scaling run stopped early");
  run.cpu_s = process_cpu_seconds() - cpu_start;
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  run.evaluations = sim.force_evaluations();
  run.integrator = std::string(sim.integrator_name());
  return run;
}

int bench_scaling(const ScalingOptions& o) {
  try {
    if (!(o.span_tu > 0)) throw std::invalid_argument("--span must be positive");
    const double days = o.span_tu / units::day_tu;
    std::printf(
        "bench scaling: full model (EGM96 36x36 rotating + Sun + Moon + thrust 1e-6, mean direction), "
        "span %.6g tu (%.2f days), default integrator per N; gravity kernel %s\n",
        o.span_tu, days,
        SphericalHarmonicGravity::lanes_supported(GravityLanes::avx512) ? "8 lanes (AVX-512F)"
        : SphericalHarmonicGravity::lanes_supported(GravityLanes::avx2) ? "4 lanes (AVX2)"
                                                                        : "scalar");
    std::printf(
        "| N | integrator | evaluations/day | days per CPU s | days per wall s | CPU us per evaluation "
        "per satellite | scalar gravity: days per CPU s | batched / scalar |\n|---|---|---|---|---|---|---|---|\n");
    double first_cost = 0.0;
    for (int n : o.satellites) {
      const Scenario scenario =
          parse_scenario(full_model_scenario(n, o.span_tu), "bench scenario", ".", asset_directory());
      const SimulationSetup setup = simulation_setup(scenario);
      const ScalingRun batched = run_once(setup, o.span_tu, GravityLanes::automatic);
      const ScalingRun scalar = run_once(setup, o.span_tu, GravityLanes::scalar);
      const double cost_us = 1e6 * batched.cpu_s / static_cast<double>(batched.evaluations) / n;
      if (first_cost == 0.0) first_cost = cost_us;
      std::printf("| %d | %s | %.0f | %.2f | %.2f | %.2f (x%.2f) | %.2f | %.2f |\n", n, batched.integrator.c_str(),
                  static_cast<double>(batched.evaluations) / days, days / batched.cpu_s, days / batched.wall_s, cost_us,
                  cost_us / first_cost, days / scalar.cpu_s, scalar.cpu_s / batched.cpu_s);
      std::fflush(stdout);
    }
    return kExitOk;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight bench scaling: %s\n", e.what());
    return kExitFailure;
  }
}

}  // namespace

void add_bench_scaling_command(CLI::App& bench, int& exit_code) {
  auto o = std::make_shared<ScalingOptions>();
  CLI::App* cmd = bench.add_subcommand("scaling", "simulated days per second for 2..96 satellites, full model");
  cmd->add_option("--satellites", o->satellites, "formation sizes")->capture_default_str()->delimiter(',');
  cmd->add_option("--span", o->span_tu, "simulated time per size, tu")->capture_default_str();
  cmd->callback([o, &exit_code] { exit_code = bench_scaling(*o); });
}

}  // namespace ff

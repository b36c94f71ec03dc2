#pragma once
// The simulation benchmarks of `formflight bench` (propagation against the Boost.odeint peer,
// scaling with the number of satellites, memory, start-up), registered on the `bench` command.
#include <CLI/CLI.hpp>
#include <string>

#include "app/io/exit_codes.hpp"

namespace ff {

void add_bench_propagate_command(CLI::App& bench, int& exit_code);   // app/bench/bench_propagate.cpp
void add_bench_scaling_command(CLI::App& bench, int& exit_code);     // app/bench/bench_scaling.cpp
void add_bench_resources_commands(CLI::App& bench, int& exit_code);  // app/bench/bench_resources.cpp: memory, startup
// `formflight bench live` (app/bench/live_bench.cpp): the live mode's frame rate and latency.
void add_live_bench_command(CLI::App& bench, int& exit_code);

// The paper's full model (assets/scenarios/tandem_full_i30.toml: EGM96 36x36 rotating, Sun, Moon,
// constant repulsive thrusters of 1e-6 g) for `satellites` satellites over `duration_tu`, inlined so
// that the benchmarks do not change when the asset does.
std::string full_model_scenario(int satellites, double duration_tu);

}  // namespace ff

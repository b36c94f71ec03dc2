#pragma once
// Each subcommand of `formflight` registers itself on the root CLI11 app. Its callback
// stores the process exit code: 0 success, 1 other failure (I/O), 2 bad input,
// 3 a run stopped on a physical event, 4 `run --check` found the answer not converged.
#include <CLI/CLI.hpp>

namespace ff {

// The version `--version` prints and campaign manifests record.
inline constexpr const char* kFormflightVersion = "0.1.0";

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitPhysicalEvent = 3;
inline constexpr int kExitNotConverged = 4;  // run --check: the reruns moved beyond the stated bounds

void add_run_command(CLI::App& root, int& exit_code);
void add_theory_command(CLI::App& root, int& exit_code);
void add_render_command(CLI::App& root, int& exit_code);
void add_bench_command(CLI::App& root, int& exit_code);
void add_paper_command(CLI::App& root, int& exit_code);
void add_replay_command(CLI::App& root, int& exit_code);
void add_live_command(CLI::App& root, int& exit_code);
void add_export_command(CLI::App& root, int& exit_code);
// `formflight sweep` (app/sweep/): campaigns of runs.
void add_sweep_command(CLI::App& root, int& exit_code);
// `formflight bench live` (app/live_bench.cpp), added to the `bench` subcommand.
void add_live_bench_command(CLI::App& bench, int& exit_code);

}  // namespace ff

#pragma once
// Each subcommand of `formflight` registers itself on the root CLI11 app (one file each in
// app/cli/). Its callback stores the process exit code (app/io/exit_codes.hpp).
#include <CLI/CLI.hpp>

#include "app/io/exit_codes.hpp"
#include "app/io/version.hpp"

namespace ff {

void add_run_command(CLI::App& root, int& exit_code);
void add_theory_command(CLI::App& root, int& exit_code);
void add_render_command(CLI::App& root, int& exit_code);
void add_bench_command(CLI::App& root, int& exit_code);
void add_paper_command(CLI::App& root, int& exit_code);
void add_replay_command(CLI::App& root, int& exit_code);
void add_live_command(CLI::App& root, int& exit_code);
void add_export_command(CLI::App& root, int& exit_code);
void add_sweep_command(CLI::App& root, int& exit_code);

}  // namespace ff

// formflight: simulate and show satellite formation flight held together by weak thrusters.
#include <cstdio>
#include <exception>
#include <string>

#include "app/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App root{"formflight: quasi-satellite formation flight with weak thrusters (Mikkola & Prioroc)"};
  root.require_subcommand(1);
  root.set_version_flag("--version", std::string("formflight ") + ff::kFormflightVersion);
  int exit_code = ff::kExitOk;
  ff::add_run_command(root, exit_code);
  ff::add_theory_command(root, exit_code);
  ff::add_render_command(root, exit_code);
  ff::add_bench_command(root, exit_code);
  ff::add_paper_command(root, exit_code);
  ff::add_replay_command(root, exit_code);
  ff::add_live_command(root, exit_code);
  ff::add_export_command(root, exit_code);
  ff::add_sweep_command(root, exit_code);
  try {
    root.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return root.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return root.exit(e);
  } catch (const CLI::ParseError& e) {
    root.exit(e);
    return ff::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight: %s\n", e.what());
    return ff::kExitFailure;
  }
  return exit_code;
}

// `formflight paper --out DIR [--quick] [--force] [--jobs N] [--quiet]` and
// `formflight paper --resume DIR`: reproduces the figures and numbers of Mikkola & Prioroc
// (docs/PAPER.md). Exit codes: 0 done (even when a number falls outside its tolerance: the report
// says so), 1 I/O failure, 2 bad input (non-empty DIR without --force, no PLplot cairo driver, a
// checkpoint that is missing, damaged or of other inputs), 3 an experiment stopped on a physical
// event, 130/143 SIGINT/SIGTERM (finished experiments kept for --resume).
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/cli/commands.hpp"
#include "app/cli/long_command.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/checkpoint.hpp"
#include "app/paper/paper_run.hpp"

namespace ff {

namespace {

const LongCommand kPaperCommand("paper");

int run_paper_command(paper::PaperOptions& options, const std::string& out, const std::string& resume) {
  options.resume = !resume.empty();
  try {
    options.out_dir = kPaperCommand.output_folder(out, resume, "--out DIR (or --resume DIR) is required");
  } catch (const std::invalid_argument& e) {
    return kPaperCommand.bad_input(e.what());
  }
  try {
    const paper::PaperOutcome outcome = paper::run_paper(options);
    int exit_code = kExitOk;
    for (const paper::ExperimentResult& r : outcome.report.results) {
      if (r.status == "ok") continue;
      std::fprintf(stderr, "formflight paper: experiment %s stopped: %s\n", r.spec.id.c_str(), r.status.c_str());
      exit_code = kExitPhysicalEvent;
    }
    return exit_code;
  } catch (const paper::PaperInterrupted& e) {
    return kPaperCommand.interrupted(
        e.signal,
        "; " + std::to_string(e.finished) + " of " + std::to_string(e.total) + " experiments finished and kept",
        options.out_dir);
  } catch (const CheckpointError& e) {
    return kPaperCommand.bad_input(e.what());
  } catch (const paper::PaperInputError& e) {
    return kPaperCommand.bad_input(e.what());
  } catch (const IoError& e) {
    return kPaperCommand.failure(e.what());
  }
}

}  // namespace

void add_paper_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<paper::PaperOptions>();
  auto out = std::make_shared<std::string>();
  CLI::App* cmd = root.add_subcommand("paper", "reproduce the paper's figures and numbers (report.md, report.html)");
  auto resume = std::make_shared<std::string>();
  cmd->add_option("--out", *out, "output folder (must be empty or absent unless --force)");
  cmd->add_option("--resume", *resume,
                  "continue the interrupted run whose output folder is DIR (finished experiments are kept)");
  cmd->add_flag("--quick", options->quick, "shorter runs (1e4 tu instead of 1e5 tu), every figure still drawn");
  cmd->add_flag("--force", options->force, "write into a non-empty folder, replacing the report's files");
  cmd->add_option("--jobs", options->jobs, "experiments run in parallel (default: hardware threads)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", options->quiet, "no progress lines on stderr");
  cmd->callback([options, out, resume, &exit_code] { exit_code = run_paper_command(*options, *out, *resume); });
}

}  // namespace ff

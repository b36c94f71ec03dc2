// `formflight paper --out DIR [--quick] [--force] [--jobs N] [--quiet]` and
// `formflight paper --resume DIR`: reproduces the figures and numbers of Mikkola & Prioroc
// (docs/PAPER.md). Exit codes: 0 done (even when a number falls outside its tolerance: the report
// says so), 1 I/O failure, 2 bad input (non-empty DIR without --force, no PLplot cairo driver, a
// checkpoint that is missing, damaged or of other inputs), 3 an experiment stopped on a physical
// event, 130/143 SIGINT/SIGTERM (finished experiments kept for --resume).
#include <cstdio>
#include <memory>

#include "app/cli/commands.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/checkpoint.hpp"
#include "app/paper/paper_run.hpp"

namespace ff {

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
  cmd->callback([options, out, resume, &exit_code] {
    options->resume = !resume->empty();
    if (options->resume && !out->empty() && *out != *resume) {
      std::fprintf(stderr, "formflight paper: --out and --resume name different folders\n");
      exit_code = kExitBadInput;
      return;
    }
    if (!options->resume && out->empty()) {
      std::fprintf(stderr, "formflight paper: --out DIR (or --resume DIR) is required\n");
      exit_code = kExitBadInput;
      return;
    }
    options->out_dir = options->resume ? *resume : *out;
    try {
      const paper::PaperOutcome outcome = paper::run_paper(*options);
      exit_code = kExitOk;
      for (const paper::ExperimentResult& r : outcome.report.results) {
        if (r.status == "ok") continue;
        std::fprintf(stderr, "formflight paper: experiment %s stopped: %s\n", r.spec.id.c_str(), r.status.c_str());
        exit_code = kExitPhysicalEvent;
      }
    } catch (const paper::PaperInterrupted& e) {
      std::fprintf(stderr,
                   "formflight paper: interrupted; %zu of %zu experiments finished and kept; continue with: "
                   "formflight paper --resume %s\n",
                   e.finished, e.total, options->out_dir.string().c_str());
      exit_code = 128 + e.signal;
    } catch (const CheckpointError& e) {
      std::fprintf(stderr, "formflight paper: %s\n", e.what());
      exit_code = kExitBadInput;
    } catch (const paper::PaperInputError& e) {
      std::fprintf(stderr, "formflight paper: %s\n", e.what());
      exit_code = kExitBadInput;
    } catch (const IoError& e) {
      std::fprintf(stderr, "formflight paper: %s\n", e.what());
      exit_code = kExitFailure;
    }
  });
}

}  // namespace ff

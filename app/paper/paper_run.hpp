#pragma once
// `formflight paper` as a library call: runs the experiments on worker threads, draws the figures
// on the calling thread (PLplot is not thread-safe), writes DIR/figures/*.png|svg, DIR/report.md,
// DIR/report.html and DIR/timings.json, each file written under a temporary name and renamed.
#include <filesystem>
#include <stdexcept>

#include "app/paper/paper_report.hpp"

namespace ff::paper {

struct PaperOptions {
  std::filesystem::path out_dir;
  bool quick = false;
  bool force = false;  // allow a non-empty out_dir (known files are replaced)
  int jobs = 0;        // worker threads; <= 0: std::thread::hardware_concurrency()
  bool quiet = false;  // no progress lines on stderr
  // Continue the interrupted run whose folder is out_dir: experiments with a checkpoint in
  // out_dir/checkpoint/ are not run again; quick is taken from the checkpoint.
  bool resume = false;
};

// A user error: non-empty output folder without force, missing plot driver.
class PaperInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// SIGINT or SIGTERM arrived: the finished experiments are kept in out_dir/checkpoint/.
class PaperInterrupted : public std::runtime_error {
 public:
  PaperInterrupted(int signal, std::size_t finished, std::size_t total)
      : std::runtime_error("interrupted"), signal(signal), finished(finished), total(total) {}
  int signal;
  std::size_t finished, total;
};

struct PaperOutcome {
  ReportInput report;
  double wall_seconds = 0.0;
  int jobs = 1;
};

// Each finished experiment is checkpointed (app/paper/paper_checkpoint.hpp); the checkpoints are removed
// once the report is written. Throws PaperInputError, PaperInterrupted, CheckpointError (a
// resume whose checkpoints are missing, damaged or of other inputs), IoError
// (app/io/atomic_file.hpp) or what an experiment throws.
PaperOutcome run_paper(const PaperOptions& options);

}  // namespace ff::paper

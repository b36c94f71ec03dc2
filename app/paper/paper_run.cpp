// `formflight paper` as a library call (see paper_run.hpp).
#include "app/paper/paper_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>

#include "app/io/atomic_file.hpp"
#include "app/io/checkpoint.hpp"
#include "app/io/interrupt_guard.hpp"
#include "app/paper/paper_checkpoint.hpp"
#include "app/paper/paper_figures.hpp"
#include "app/scenario/scenario_setup.hpp"

namespace ff::paper {
namespace {

// Progress lines on stderr, one writer at a time; each experiment reports every 20 %.
class ProgressLog {
 public:
  explicit ProgressLog(bool quiet) : quiet_(quiet) {}
  void line(const std::string& text) {
    if (quiet_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    std::fprintf(stderr, "paper: %s\n", text.c_str());
    std::fflush(stderr);
  }

 private:
  bool quiet_;
  std::mutex mutex_;
};

void check_output_folder(const PaperOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (o.resume) {
    if (!fs::is_directory(o.out_dir, ec))
      throw PaperInputError(o.out_dir.string() + " is not a folder: nothing to resume");
    return;
  }
  if (fs::exists(o.out_dir, ec)) {
    if (!fs::is_directory(o.out_dir, ec)) throw PaperInputError(o.out_dir.string() + " exists and is not a folder");
    if (!o.force && fs::exists(checkpoint_folder(o.out_dir) / "paper.ffck", ec))
      throw PaperInputError(o.out_dir.string() +
                            " holds an interrupted run (continue with: formflight paper --resume " +
                            o.out_dir.string() + ", or start again with --force)");
    if (!o.force && !fs::is_empty(o.out_dir, ec))
      throw PaperInputError(o.out_dir.string() + " is not empty (use --force to replace its report)");
  }
  fs::create_directories(o.out_dir / "figures", ec);
  if (ec) throw IoError("cannot create " + (o.out_dir / "figures").string() + ": " + ec.message());
}

// Where the experiments' checkpoints go, and which are already done.
struct CheckpointPlan {
  std::filesystem::path out_dir;
  std::uint64_t input_hash = 0;
  std::vector<bool> done;  // per spec: results[k] holds the checkpointed result
};

// Runs the experiments not yet done, checkpointing each as it finishes. Returns false when a
// signal stopped the run (the unfinished experiments are left out).
bool run_all(const std::vector<ExperimentSpec>& specs, int jobs, ProgressLog& log, const CheckpointPlan& plan,
             std::vector<ExperimentResult>& results) {
  std::vector<std::exception_ptr> errors(specs.size());
  std::vector<std::size_t> todo;
  for (std::size_t k = 0; k < specs.size(); ++k)
    if (!plan.done[k]) todo.push_back(k);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> interrupted{false};
  const std::function<bool()> stop = [] { return InterruptGuard::interrupt_signal() != 0; };
  auto worker = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      const std::size_t k = todo[i];
      const ExperimentSpec& spec = specs[k];
      int reported = 0;
      if (stop()) {
        interrupted = true;
        break;
      }
      try {
        log.line("start " + spec.id + " (" + spec.title + ", " +
                 std::to_string(static_cast<long long>(spec.duration_tu)) + " tu)");
        results[k] = run_experiment(
            spec,
            [&](double fraction) {
              const int tenth = static_cast<int>(fraction * 10.0);
              if (tenth >= reported + 2 && tenth < 10) {
                reported = tenth;
                log.line(spec.id + " " + std::to_string(10 * tenth) + " %");
              }
            },
            stop);
        if (results[k].status == "interrupted") {
          interrupted = true;
          break;
        }
        // The "done" line comes after the checkpoint, so whoever sees it may rely on it.
        write_experiment_checkpoint(plan.out_dir, results[k], plan.input_hash);
        char text[200];
        std::snprintf(text, sizeof text, "done %s: %s, %.1f s, %llu force evaluations", spec.id.c_str(),
                      results[k].status.c_str(), results[k].wall_seconds,
                      static_cast<unsigned long long>(results[k].force_evaluations));
        log.line(text);
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return !interrupted;
}

}  // namespace

PaperOutcome run_paper(const PaperOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  try {
    require_plot_drivers();
  } catch (const std::runtime_error& e) {
    throw PaperInputError(e.what());
  }
  check_output_folder(options);
  ProgressLog log(options.quiet);
  InterruptGuard interrupts;
  bool quick = options.quick;
  if (options.resume) {
    quick = read_run_checkpoint(options.out_dir);
    if (options.quick && !quick)
      throw PaperInputError("--quick given, but " + options.out_dir.string() +
                            " holds a full run: resume it without --quick");
  }
  const std::vector<ExperimentSpec> specs = paper_experiments(quick);
  CheckpointPlan plan;
  plan.out_dir = options.out_dir;
  plan.input_hash = paper_input_hash(specs, asset_directory() / "gravity" / "egm96_to36.gfc");
  plan.done.assign(specs.size(), false);
  std::vector<ExperimentResult> results(specs.size());
  if (options.resume) {
    require_run_inputs(options.out_dir, plan.input_hash);
    std::size_t kept = 0;
    for (std::size_t k = 0; k < specs.size(); ++k)
      if (std::optional<ExperimentResult> r = read_experiment_checkpoint(options.out_dir, specs[k], plan.input_hash)) {
        results[k] = std::move(*r);
        plan.done[k] = true;
        ++kept;
      }
    log.line("resuming: " + std::to_string(kept) + " of " + std::to_string(specs.size()) +
             " experiments kept from their checkpoints");
  } else {
    // A fresh run (--force into an old folder) must not pick up another run's checkpoints.
    remove_checkpoints(options.out_dir);
    write_run_checkpoint(options.out_dir, quick, plan.input_hash);
  }
  int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::max(1, std::min(jobs, static_cast<int>(specs.size())));
  log.line(std::string(quick ? "quick run: " : "full run: ") + std::to_string(specs.size()) + " experiments on " +
           std::to_string(jobs) + " thread(s)");

  PaperOutcome outcome;
  outcome.jobs = jobs;
  ReportInput& report = outcome.report;
  report.quick = quick;
  if (!run_all(specs, jobs, log, plan, results)) {
    // Kept and newly finished experiments alike hold their spec; unstarted ones an empty id.
    const auto finished =
        static_cast<std::size_t>(std::count_if(results.begin(), results.end(), [](const ExperimentResult& r) {
          return !r.spec.id.empty() && r.status != "interrupted";
        }));
    throw PaperInterrupted(InterruptGuard::interrupt_signal(), finished, specs.size());
  }
  report.results = std::move(results);
  report.comparisons = paper_comparisons(report.results);
  report.inclinations = inclination_table(report.results);
  report.figures = paper_figures(report.results);
  report.figures_dir = options.out_dir / "figures";
  for (const Figure& f : report.figures) {
    log.line("figure " + f.name);
    render_figure(f, report.figures_dir);
  }
  write_file_atomically(options.out_dir / "report.md", report_markdown(report));
  write_file_atomically(options.out_dir / "report.html", report_html(report));
  outcome.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomically(options.out_dir / "timings.json", timings_json(report, outcome.wall_seconds, jobs));
  remove_checkpoints(options.out_dir);
  log.line("wrote " + (options.out_dir / "report.md").string() + ", report.html, timings.json and figures/ in " +
           std::to_string(static_cast<int>(outcome.wall_seconds + 0.5)) + " s");
  return outcome;
}

}  // namespace ff::paper

// `formflight paper` as a library call (see paper_run.hpp).
#include "app/paper_run.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <mutex>
#include <thread>

#include "app/atomic_file.hpp"
#include "app/paper_figures.hpp"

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
  if (fs::exists(o.out_dir, ec)) {
    if (!fs::is_directory(o.out_dir, ec)) throw PaperInputError(o.out_dir.string() + " exists and is not a folder");
    if (!o.force && !fs::is_empty(o.out_dir, ec))
      throw PaperInputError(o.out_dir.string() + " is not empty (use --force to replace its report)");
  }
  fs::create_directories(o.out_dir / "figures", ec);
  if (ec) throw IoError("cannot create " + (o.out_dir / "figures").string() + ": " + ec.message());
}

std::vector<ExperimentResult> run_all(const std::vector<ExperimentSpec>& specs, int jobs, ProgressLog& log) {
  std::vector<ExperimentResult> results(specs.size());
  std::vector<std::exception_ptr> errors(specs.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k = next++; k < specs.size(); k = next++) {
      const ExperimentSpec& spec = specs[k];
      int reported = 0;
      try {
        log.line("start " + spec.id + " (" + spec.title + ", " + std::to_string(static_cast<long long>(spec.duration_tu)) +
                 " tu)");
        results[k] = run_experiment(spec, [&](double fraction) {
          const int tenth = static_cast<int>(fraction * 10.0);
          if (tenth >= reported + 2 && tenth < 10) {
            reported = tenth;
            log.line(spec.id + " " + std::to_string(10 * tenth) + " %");
          }
        });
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
  return results;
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
  const std::vector<ExperimentSpec> specs = paper_experiments(options.quick);
  int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
  jobs = std::max(1, std::min(jobs, static_cast<int>(specs.size())));
  log.line(std::string(options.quick ? "quick run: " : "full run: ") + std::to_string(specs.size()) +
           " experiments on " + std::to_string(jobs) + " thread(s)");

  PaperOutcome outcome;
  outcome.jobs = jobs;
  ReportInput& report = outcome.report;
  report.quick = options.quick;
  report.results = run_all(specs, jobs, log);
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
  log.line("wrote " + (options.out_dir / "report.md").string() + ", report.html, timings.json and figures/ in " +
           std::to_string(static_cast<int>(outcome.wall_seconds + 0.5)) + " s");
  return outcome;
}

}  // namespace ff::paper

// `formflight run SCENARIO.toml --out DIR`: integrate a scenario, write DIR/timeseries.csv
// and DIR/summary.json (docs/OUTPUTS.md). Checkpoints (docs/RELIABILITY.md): every
// --checkpoint-every wall seconds and on SIGINT/SIGTERM the run writes DIR/checkpoint.ffck (the
// exact integrator and statistics state, and the length of DIR/timeseries.csv.partial);
// `formflight run --resume DIR` continues, and the outputs are byte for byte those of an
// uninterrupted run (summary.json's wall_seconds excepted).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>

#include "app/cli/commands.hpp"
#include "app/cli/long_command.hpp"
#include "app/cli/trajectory_options.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/checkpoint.hpp"
#include "app/io/interrupt_guard.hpp"
#include "app/io/progress.hpp"
#include "app/io/resumable_file.hpp"
#include "app/run/run_check.hpp"
#include "app/run/run_end.hpp"
#include "app/run/run_summary.hpp"
#include "app/run/timeseries_csv.hpp"
#include "app/run/trajectory_output.hpp"
#include "app/run/trajectory_recorder.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/diagnostics/run_statistics.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

struct RunOptions {
  std::string scenario_path;
  std::string out_dir;
  std::string resume_dir;
  double checkpoint_every_s = 60.0;  // wall-clock seconds between checkpoints; 0: only on SIGINT/SIGTERM
  bool quiet = false;
  bool force = false;
  bool check = false;
  TrajectoryOutputOptions trajectory;
};

constexpr const char* kCheckpointName = "checkpoint.ffck";

// Rows are buffered and handed to the file in blocks, so memory stays flat on long runs.
constexpr std::size_t kCsvBlockBytes = 1 << 20;

// Removes temporary files that a killed process left in the output folder (an atomic write cut
// short leaves NAME.tmp-PID; the partial outputs of a checkpointed run are kept for --resume).
void remove_stale_temporaries(const std::filesystem::path& out_dir) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(out_dir, ec)) {
    const std::string name = entry.path().filename().string();
    for (const char* prefix : {"checkpoint.ffck.tmp-", "summary.json.tmp-"})
      if (name.rfind(prefix, 0) == 0) std::filesystem::remove(entry.path(), ec);
  }
}

// What a run checkpoint holds after the header (app/io/checkpoint.hpp): the next sample index,
// the wall time used so far, the scenario path as the user wrote it, the CSV length, the
// simulation and the statistics.
struct RunProgress {
  long long next_sample = 0;
  double wall_s = 0.0;
  std::string scenario_label;
  std::uint64_t csv_bytes = 0;
};

std::string run_payload(const RunProgress& p, const Simulation& sim, const RunStatistics& stats) {
  StateWriter out;
  out.tag("run");
  out.i64(p.next_sample);
  out.f64(p.wall_s);
  out.text(p.scenario_label);
  out.u64(p.csv_bytes);
  sim.save(out);
  stats.save(out);
  return out.bytes();
}

RunProgress load_run_payload(const std::string& payload, Simulation& sim, RunStatistics& stats) {
  StateReader in(payload);
  in.tag("run");
  RunProgress p;
  p.next_sample = in.i64();
  p.wall_s = in.f64();
  p.scenario_label = in.text();
  p.csv_bytes = in.u64();
  sim.load(in);
  stats.load(in);
  if (in.remaining() != 0 || p.next_sample < 1) throw StateFormatError("checkpoint: unexpected run payload");
  return p;
}

const LongCommand kRunCommand("run");

// What a run starts from: its folder, the scenario (and the checkpoint of --resume).
struct RunInputs {
  std::chrono::steady_clock::time_point wall_start = std::chrono::steady_clock::now();  // the run's wall clock
  bool resuming = false;
  std::filesystem::path out_dir, csv_path, summary_path, checkpoint_path;
  std::string scenario_path;
  std::optional<Checkpoint> checkpoint;
  Scenario scenario;
  SimulationSetup setup;
  std::uint64_t input_hash = 0;
};

// Checks the options, reads the checkpoint of --resume and the scenario. Returns an exit code
// when the run cannot start, nothing when it can.
std::optional<int> read_run_inputs(const RunOptions& options, RunInputs& in) {
  in.resuming = !options.resume_dir.empty();
  try {
    in.out_dir =
        kRunCommand.output_folder(options.out_dir, options.resume_dir, "--out DIR (or --resume DIR) is required");
    if (in.resuming && options.trajectory.any()) {
      throw std::invalid_argument(
          "--oem, --czml and --keep-trajectory need the whole run in memory; they cannot be combined with --resume");
    }
    check_trajectory_outputs(options.trajectory);
  } catch (const std::invalid_argument& e) {
    return kRunCommand.bad_input(e.what());
  }
  in.csv_path = in.out_dir / "timeseries.csv";
  in.summary_path = in.out_dir / "summary.json";
  in.checkpoint_path = in.out_dir / kCheckpointName;
  in.scenario_path = options.scenario_path;
  if (in.resuming) {
    try {
      in.checkpoint = read_checkpoint(in.checkpoint_path, "run");
    } catch (const CheckpointError& e) {
      return kRunCommand.bad_input(e.what());
    }
    if (in.scenario_path.empty()) in.scenario_path = in.checkpoint->input_path.string();
  } else if (in.scenario_path.empty()) {
    return kRunCommand.bad_input("a scenario file is required");
  }
  const int read = kRunCommand.read_inputs<ScenarioError>(
      [&] {
        in.scenario = load_scenario(in.scenario_path, asset_directory());
        in.setup = simulation_setup(in.scenario);
        std::vector<std::filesystem::path> inputs{in.scenario_path};
        if (!in.setup.gravity.field_path.empty()) inputs.push_back(in.setup.gravity.field_path);
        in.input_hash = checkpoint_input_hash(inputs);
        if (in.checkpoint) require_same_inputs(*in.checkpoint, in.input_hash, in.checkpoint_path);
        return kExitOk;
      },
      in.scenario_path);
  if (read != kExitOk) return read;
  return std::nullopt;
}

// The outputs-exist rule of `run`, and a resume of a run that had already finished. Returns an
// exit code when the run is not to start.
std::optional<int> check_run_outputs(const RunOptions& options, const RunInputs& in) {
  if (!in.resuming && !options.force &&
      (std::filesystem::exists(in.csv_path) || std::filesystem::exists(in.summary_path) ||
       std::filesystem::exists(in.checkpoint_path))) {
    return kRunCommand.outputs_exist(
        in.out_dir, "use --force to overwrite, or --resume " + in.out_dir.string() + " to continue a checkpointed run");
  }
  if (in.resuming && !std::filesystem::exists(ResumableFile::partial_path(in.csv_path))) {
    // Killed after its last rename, before it removed the checkpoint: the run is complete.
    if (std::filesystem::exists(in.csv_path) && std::filesystem::exists(in.summary_path)) {
      std::error_code ignored;
      std::filesystem::remove(in.checkpoint_path, ignored);
      if (!options.quiet) std::fprintf(stderr, "formflight run: %s is already complete\n", in.out_dir.c_str());
      return kExitOk;
    }
    return kRunCommand.bad_input(ResumableFile::partial_path(in.csv_path).string() + " is missing: cannot resume");
  }
  return std::nullopt;
}

// The outputs of a run in progress: timeseries.csv.partial with the rows not yet handed to it,
// the statistics, the kept trajectory, and the checkpoints.
class RunOutputs {
 public:
  RunOutputs(const RunOptions& options, const RunInputs& in, Simulation& sim)
      : options_(options),
        in_(in),
        sim_(sim),
        n_(in.setup.initial.size()),
        stats_(n_, units::two_pi * std::pow(diagnose(in.setup.initial).satellites[0].a, 1.5), in.setup.thrust) {
    progress_.scenario_label = in.scenario_path;
  }

  // Opens the CSV: resumed from the checkpoint, or new. Throws StateFormatError for a bad payload.
  void open() {
    if (in_.checkpoint) {
      progress_ = load_run_payload(in_.checkpoint->payload, sim_, stats_);
      csv_.emplace(ResumableFile::open_resumed(in_.csv_path, progress_.csv_bytes));
    } else {
      if (options_.force) {
        std::error_code ec;
        std::filesystem::remove(in_.checkpoint_path, ec);
        sync_directory(in_.out_dir);
      }
      csv_.emplace(ResumableFile::create(in_.csv_path));
      block_ = timeseries_header(n_);
    }
    if (options_.trajectory.any()) {
      const auto expected =
          static_cast<std::size_t>(std::min(in_.scenario.run.duration_tu / in_.scenario.run.sample_tu + 2.0, 1e8));
      trajectory_.emplace(options_.trajectory, in_.setup.gravity.epoch, expected, in_.out_dir);
    }
    wall_before_ = progress_.wall_s;
    last_checkpoint_ = std::chrono::steady_clock::now();
  }

  long long next_sample() const { return progress_.next_sample; }
  const std::string& scenario_label() const { return progress_.scenario_label; }
  const RunStatistics& stats() const { return stats_; }
  bool checkpoint_on_disk() const { return checkpoint_on_disk_; }
  double wall_s() const {
    return wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - in_.wall_start).count();
  }

  // Adds the simulation's state as a row, unless it is not after the last one (an event's state is
  // at its own time, before the sample; a failure's last good state may be a sample already
  // written: never a row twice, never one out of order). Throws std::domain_error when a satellite
  // is not on an elliptic orbit.
  void add_sample() {
    if (stats_.samples() != 0 && !(sim_.state().t_tu > stats_.last_time_tu())) return;
    const SampleDiagnostics d = diagnose(sim_.state());
    append_timeseries_row(block_, d);
    stats_.add(d);
    if (trajectory_) trajectory_->add(sim_.state());
    if (block_.size() >= kCsvBlockBytes) flush();
  }

  bool checkpoint_due() const {
    return options_.checkpoint_every_s > 0.0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint_).count() >=
               options_.checkpoint_every_s;
  }

  void save_checkpoint(long long next_sample) {
    flush();
    progress_.next_sample = next_sample;
    progress_.csv_bytes = csv_->sync();  // the rows are durable before the checkpoint counts them
    progress_.wall_s = wall_s();
    write_checkpoint(in_.checkpoint_path,
                     Checkpoint{"run", in_.input_hash, std::filesystem::absolute(in_.scenario_path),
                                run_payload(progress_, sim_, stats_)});
    checkpoint_on_disk_ = true;
    last_checkpoint_ = std::chrono::steady_clock::now();
  }

  // The rows are durable, then the trajectory files and the summary, then the CSV under its final
  // name, and only then the checkpoint goes (a kill in between resumes and writes the same files
  // again). Throws std::invalid_argument for the trajectory files' SOURCE_DATE_EPOCH.
  void finish(const Scenario& scenario, const RunEnd& end) {
    flush();
    csv_->sync();
    if (trajectory_) {
      trajectory_->finish(
          trajectory_comments(scenario.title, sim_.forces().description(), thrust_law(in_.setup.thrust)),
          scenario.title);
    }
    write_file_atomically(in_.summary_path, summary_json(scenario, sim_, end, pair_summaries(stats_, in_.setup),
                                                         wall_s(), stats_.samples(), stats_.last_time_tu()));
    csv_->commit();
    std::error_code ec;
    std::filesystem::remove(in_.checkpoint_path, ec);
  }

 private:
  void flush() {
    csv_->write(block_);
    block_.clear();
  }

  const RunOptions& options_;
  const RunInputs& in_;
  Simulation& sim_;
  std::size_t n_;
  RunStatistics stats_;
  RunProgress progress_;
  std::string block_;
  std::optional<ResumableFile> csv_;
  std::optional<TrajectoryRecorder> trajectory_;
  std::chrono::steady_clock::time_point last_checkpoint_;
  double wall_before_ = 0.0;
  bool checkpoint_on_disk_ = false;
};

// Integrates sample by sample (sample k at exactly k * sample_tu, the last at the duration) into
// the outputs. Returns the run's status, or the exit code 128 + signal of an interruption.
std::variant<std::string, int> integrate(const RunInputs& in, const Scenario& scenario, Simulation& sim,
                                         RunOutputs& outputs, Progress& progress) {
  const double duration = scenario.run.duration_tu;
  std::string status = "ok";
  for (long long k = outputs.next_sample();; ++k) {
    const double t = std::min(static_cast<double>(k) * scenario.run.sample_tu, duration);
    const RunStatus sim_status = sim.advance_to(t);
    if (sim_status != RunStatus::ok) status = to_string(sim_status);
    try {
      outputs.add_sample();
    } catch (const std::domain_error&) {
      return std::string("hyperbolic");  // a satellite left its elliptic orbit: elements are undefined
    }
    progress.update(sim.state().t_tu);
    if (status != "ok" || t >= duration) return status;
    const int signal = InterruptGuard::interrupt_signal();
    if (signal != 0 || outputs.checkpoint_due()) outputs.save_checkpoint(k + 1);
    if (signal != 0) {
      progress.finish("");
      char state[96];
      std::snprintf(state, sizeof state, " at t = %.6f tu; checkpoint written", sim.state().t_tu);
      return kRunCommand.interrupted(signal, state, in.out_dir);
    }
  }
}

// Integrates and writes the outputs; the exception ladder of a long command.
int run_and_write(const RunOptions& options, const RunInputs& in, Scenario& scenario, Simulation& sim) {
  InterruptGuard interrupts;
  std::optional<RunOutputs> outputs;
  const auto remove_partial = [&] {
    std::error_code ignored;
    std::filesystem::remove(ResumableFile::partial_path(in.csv_path), ignored);
  };
  try {
    std::error_code ec;
    std::filesystem::create_directories(in.out_dir, ec);
    if (ec) throw IoError("cannot create " + in.out_dir.string() + ": " + ec.message());
    remove_stale_temporaries(in.out_dir);
    outputs.emplace(options, in, sim);
    try {
      outputs->open();
    } catch (const StateFormatError& e) {
      return kRunCommand.bad_input(in.checkpoint_path.string() + ": " + e.what());
    }
    // The summary names the scenario as the user first wrote it, whatever path the resume used.
    scenario.path = outputs->scenario_label();
    Progress progress("run " + scenario.path.filename().string(), scenario.run.duration_tu, "tu", options.quiet);
    const auto result = integrate(in, scenario, sim, *outputs, progress);
    if (const int* code = std::get_if<int>(&result)) return *code;
    const std::string& status = std::get<std::string>(result);
    const RunEnd end = run_end(sim, status);
    try {
      outputs->finish(scenario, end);
    } catch (const std::invalid_argument& e) {
      return kRunCommand.bad_input(e.what());
    }
    if (status != "ok") {
      progress.stop(end.t_tu, "");
      std::fprintf(stderr, "run stopped at t = %.9f tu: %s (%s)\n", end.t_tu, describe(end).c_str(),
                   end.located ? "outputs end with the state at the event" : "outputs hold the last good state");
      return kExitPhysicalEvent;
    }
    progress.finish(options.quiet ? "" : "wrote " + in.csv_path.string() + " and " + in.summary_path.string());
    return kExitOk;
  } catch (const IoError& e) {
    const bool kept = in.resuming || (outputs && outputs->checkpoint_on_disk());
    if (!kept) remove_partial();
    return kRunCommand.io_failure(e.what(), kept, in.out_dir);
  } catch (const std::exception& e) {
    // An internal failure: no half-written output stays behind (a checkpoint, if any, is kept).
    if (!(in.resuming || (outputs && outputs->checkpoint_on_disk()))) remove_partial();
    return kRunCommand.failure(e.what());
  }
}

int run(const RunOptions& options) {
  RunInputs in;
  if (const auto code = read_run_inputs(options, in)) return *code;
  if (options.check) {
    if (in.resuming) return kRunCommand.bad_input("--check does not resume");
    in.scenario.path = in.scenario_path;
    return run_check(in.scenario, in.out_dir, options.quiet, options.force);
  }
  if (const auto code = check_run_outputs(options, in)) return *code;
  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(in.setup);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", in.scenario_path.c_str(), e.what());
    return kExitBadInput;
  }
  Scenario scenario = in.scenario;
  return run_and_write(options, in, scenario, *sim);
}

}  // namespace

void add_run_command(CLI::App& root, int& exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = root.add_subcommand("run", "integrate a scenario and write timeseries.csv and summary.json");
  cmd->add_option("scenario", options->scenario_path, "scenario file (TOML); with --resume, default: the checkpoint's");
  cmd->add_option("--out", options->out_dir, "output folder");
  cmd->add_option("--resume", options->resume_dir, "continue the interrupted run whose output folder is DIR");
  cmd->add_option("--checkpoint-every", options->checkpoint_every_s,
                  "wall-clock seconds between checkpoints (0: only on SIGINT/SIGTERM)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--quiet", options->quiet, "no progress output");
  cmd->add_flag("--force", options->force, "overwrite existing outputs");
  cmd->add_flag("--check", options->check,
                "rerun at a 100 times tighter tolerance and with the other integrator; report how far theta, "
                "etilde and the events moved (DIR/check.json; exit 4 when not converged)");
  add_trajectory_options(*cmd, options->trajectory, true);
  cmd->callback([options, &exit_code] { exit_code = run(*options); });
}

}  // namespace ff

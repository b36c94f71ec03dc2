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

#include "app/cli/commands.hpp"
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

int bad_input(const std::string& message) {
  std::fprintf(stderr, "formflight run: %s\n", message.c_str());
  return kExitBadInput;
}

int run(const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const bool resuming = !options.resume_dir.empty();
  if (resuming && !options.out_dir.empty() && options.out_dir != options.resume_dir)
    return bad_input("--out and --resume name different folders");
  if (!resuming && options.out_dir.empty()) return bad_input("--out DIR (or --resume DIR) is required");
  if (resuming && options.trajectory.any()) {
    return bad_input(
        "--oem, --czml and --keep-trajectory need the whole run in memory; they cannot be combined "
        "with --resume");
  }
  try {
    check_trajectory_outputs(options.trajectory);
  } catch (const std::invalid_argument& e) {
    return bad_input(e.what());
  }
  const std::filesystem::path out_dir(resuming ? options.resume_dir : options.out_dir);
  const auto csv_path = out_dir / "timeseries.csv";
  const auto summary_path = out_dir / "summary.json";
  const auto checkpoint_path = out_dir / kCheckpointName;

  std::optional<Checkpoint> checkpoint;
  std::string scenario_path = options.scenario_path;
  if (resuming) {
    try {
      checkpoint = read_checkpoint(checkpoint_path, "run");
    } catch (const CheckpointError& e) {
      return bad_input(e.what());
    }
    if (scenario_path.empty()) scenario_path = checkpoint->input_path.string();
  } else if (scenario_path.empty()) {
    return bad_input("a scenario file is required");
  }

  Scenario scenario;
  SimulationSetup setup;
  std::uint64_t input_hash = 0;
  try {
    scenario = load_scenario(scenario_path, asset_directory());
    setup = simulation_setup(scenario);
    std::vector<std::filesystem::path> inputs{scenario_path};
    if (!setup.gravity.field_path.empty()) inputs.push_back(setup.gravity.field_path);
    input_hash = checkpoint_input_hash(inputs);
    if (checkpoint) require_same_inputs(*checkpoint, input_hash, checkpoint_path);
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", scenario_path.c_str(), e.what());
    return kExitBadInput;
  }

  if (options.check) {
    if (resuming) return bad_input("--check does not resume");
    scenario.path = scenario_path;
    return run_check(scenario, out_dir, options.quiet, options.force);
  }
  if (!resuming && !options.force &&
      (std::filesystem::exists(csv_path) || std::filesystem::exists(summary_path) ||
       std::filesystem::exists(checkpoint_path))) {
    std::fprintf(stderr,
                 "%s: output exists (use --force to overwrite, or --resume %s to continue a checkpointed run)\n",
                 out_dir.c_str(), out_dir.c_str());
    return kExitBadInput;
  }
  if (resuming && !std::filesystem::exists(ResumableFile::partial_path(csv_path))) {
    // Killed after its last rename, before it removed the checkpoint: the run is complete.
    if (std::filesystem::exists(csv_path) && std::filesystem::exists(summary_path)) {
      std::error_code ignored;
      std::filesystem::remove(checkpoint_path, ignored);
      if (!options.quiet) std::fprintf(stderr, "formflight run: %s is already complete\n", out_dir.c_str());
      return kExitOk;
    }
    return bad_input(ResumableFile::partial_path(csv_path).string() + " is missing: cannot resume");
  }

  std::unique_ptr<Simulation> sim;
  try {
    sim = std::make_unique<Simulation>(setup);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", scenario_path.c_str(), e.what());
    return kExitBadInput;
  }

  InterruptGuard interrupts;
  bool checkpoint_on_disk = resuming;
  try {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw IoError("cannot create " + out_dir.string() + ": " + ec.message());
    remove_stale_temporaries(out_dir);
    const std::size_t n = setup.initial.size();
    const double window_tu = units::two_pi * std::pow(diagnose(setup.initial).satellites[0].a, 1.5);
    RunStatistics stats(n, window_tu, setup.thrust);
    RunProgress progress_state;
    progress_state.scenario_label = scenario_path;
    std::string block;
    std::optional<ResumableFile> csv;
    if (checkpoint) {
      try {
        progress_state = load_run_payload(checkpoint->payload, *sim, stats);
      } catch (const StateFormatError& e) {
        return bad_input(checkpoint_path.string() + ": " + e.what());
      }
      csv.emplace(ResumableFile::open_resumed(csv_path, progress_state.csv_bytes));
    } else {
      if (options.force) {
        std::filesystem::remove(checkpoint_path, ec);
        sync_directory(out_dir);
      }
      csv.emplace(ResumableFile::create(csv_path));
      block = timeseries_header(n);
    }
    // The summary names the scenario as the user first wrote it, whatever path the resume used.
    scenario.path = progress_state.scenario_label;
    const double wall_before = progress_state.wall_s;
    const auto wall_now = [&] {
      return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    };
    auto last_checkpoint = std::chrono::steady_clock::now();
    const auto save_checkpoint = [&](long long next_sample) {
      csv->write(block);
      block.clear();
      progress_state.next_sample = next_sample;
      progress_state.csv_bytes = csv->sync();  // the rows are durable before the checkpoint counts them
      progress_state.wall_s = wall_now();
      write_checkpoint(checkpoint_path, Checkpoint{"run", input_hash, std::filesystem::absolute(scenario_path),
                                                   run_payload(progress_state, *sim, stats)});
      checkpoint_on_disk = true;
      last_checkpoint = std::chrono::steady_clock::now();
    };

    const double duration = scenario.run.duration_tu;
    const double sample = scenario.run.sample_tu;
    // Sample k is at exactly k * sample (no accumulated sum); the last one at the duration.
    Progress progress("run " + scenario.path.filename().string(), duration, "tu", options.quiet);
    std::string status = "ok";
    std::optional<Trajectory> trajectory;
    if (options.trajectory.any()) {
      trajectory.emplace();
      trajectory->epoch = setup.gravity.epoch;
      const auto expected = static_cast<std::size_t>(std::min(duration / sample + 2.0, 1e8));
      trajectory->t_tu.reserve(expected);
      trajectory->r.reserve(expected * n);
      trajectory->v.reserve(expected * n);
    }
    for (long long k = progress_state.next_sample;; ++k) {
      const double t = std::min(static_cast<double>(k) * sample, duration);
      const RunStatus sim_status = sim->advance_to(t);
      if (sim_status != RunStatus::ok) status = to_string(sim_status);
      // An event's state is at its own time, before t; a failure's last good state may be a
      // sample already written: never a row twice, never one out of order.
      if (stats.samples() == 0 || sim->state().t_tu > stats.last_time_tu()) {
        SampleDiagnostics d;
        try {
          d = diagnose(sim->state());
        } catch (const std::domain_error&) {
          status = "hyperbolic";  // a satellite left its elliptic orbit: elements are undefined
          break;
        }
        append_timeseries_row(block, d);
        stats.add(d);
        if (trajectory) trajectory->add(sim->state());
      }
      if (block.size() >= kCsvBlockBytes) {
        csv->write(block);
        block.clear();
      }
      progress.update(sim->state().t_tu);
      if (status != "ok" || t >= duration) break;
      const int signal = InterruptGuard::interrupt_signal();
      const bool due = options.checkpoint_every_s > 0.0 &&
                       std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count() >=
                           options.checkpoint_every_s;
      if (signal != 0 || due) save_checkpoint(k + 1);
      if (signal != 0) {
        progress.finish("");
        std::fprintf(stderr,
                     "formflight run: interrupted at t = %.6f tu; checkpoint written; continue with: formflight run "
                     "--resume %s\n",
                     sim->state().t_tu, out_dir.c_str());
        return 128 + signal;
      }
    }
    // Finish: the rows are durable, then the summary, then the CSV under its final name, and only
    // then the checkpoint goes (a kill in between resumes and writes the same files again).
    csv->write(block);
    csv->sync();
    if (trajectory) {
      try {
        write_trajectory_files(
            *trajectory, options.trajectory,
            trajectory_comments(scenario.title, sim->forces().description(), thrust_law(setup.thrust)), scenario.title,
            out_dir);
      } catch (const std::invalid_argument& e) {
        return bad_input(e.what());
      }
    }
    const RunEnd end = run_end(*sim, status);
    write_file_atomically(summary_path, summary_json(scenario, *sim, end, pair_summaries(stats, setup), wall_now(),
                                                     stats.samples(), stats.last_time_tu()));
    csv->commit();
    std::filesystem::remove(checkpoint_path, ec);
    if (status != "ok") {
      progress.stop(end.t_tu, "");
      std::fprintf(stderr, "run stopped at t = %.9f tu: %s (%s)\n", end.t_tu, describe(end).c_str(),
                   end.located ? "outputs end with the state at the event" : "outputs hold the last good state");
      return kExitPhysicalEvent;
    }
    progress.finish(options.quiet ? "" : "wrote " + csv_path.string() + " and " + summary_path.string());
    return kExitOk;
  } catch (const IoError& e) {
    if (checkpoint_on_disk) {
      std::fprintf(stderr, "formflight run: %s (the last checkpoint is kept: formflight run --resume %s)\n", e.what(),
                   out_dir.c_str());
    } else {
      std::error_code ignored;
      std::filesystem::remove(ResumableFile::partial_path(csv_path), ignored);
      std::fprintf(stderr, "formflight run: %s\n", e.what());
    }
    return kExitFailure;
  } catch (const std::exception& e) {
    // An internal failure: no half-written output stays behind (a checkpoint, if any, is kept).
    if (!checkpoint_on_disk) {
      std::error_code ignored;
      std::filesystem::remove(ResumableFile::partial_path(csv_path), ignored);
    }
    std::fprintf(stderr, "formflight run: %s\n", e.what());
    return kExitFailure;
  }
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

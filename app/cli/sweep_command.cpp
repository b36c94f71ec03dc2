// `formflight sweep`: campaigns of runs over a sweep file's axes (docs/SWEEPS.md).
//   formflight sweep SWEEP.toml --out DIR [--jobs N] [--engine local|slurm|parallel] [--force]
//                    [--resume DIR] [--quiet] [--no-wait] [--sshloginfile FILE]
//   formflight sweep run-chunk DIR --chunk K      (what a Slurm array element or parallel job runs)
//   formflight sweep status DIR
//   formflight sweep collect DIR
// Exit codes: 0 every run finished (whatever its status column says), 1 some runs failed or are
// not finished (or an I/O error), 2 bad input (a bad sweep file or run, nothing written; a
// campaign whose inputs changed).
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "app/cli/commands.hpp"
#include "app/io/atomic_file.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "app/sweep/sweep_engines.hpp"

namespace ff {

namespace {

struct SweepOptions {
  std::string sweep_file, out_dir, resume_dir, engine = "local", sshloginfile;
  int jobs = 0;  // 0: the core count
  bool force = false, quiet = false, no_wait = false;
  std::string chunk_dir, status_dir, collect_dir;
  long long chunk = -1;
};

int jobs_or_cores(int jobs) {
  if (jobs > 0) return jobs;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

// The shared frame of every sweep command: bad input is exit 2, I/O exit 1.
template <typename F>
int guarded(F&& body) {
  try {
    return body();
  } catch (const SourceError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const sweep::CampaignError& e) {
    std::fprintf(stderr, "formflight sweep: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "formflight sweep: %s\n", e.what());
    return kExitFailure;
  }
}

int finish(const sweep::Campaign& campaign, bool quiet) {
  const long long unfinished = campaign.collect();
  const auto failed = campaign.failed();
  if (!quiet) {
    std::fprintf(stderr, "formflight sweep: %zu runs, %lld unfinished; wrote %s\n", campaign.plan_data().runs.size(),
                 unfinished, campaign.paths().results().c_str());
    if (!failed.empty()) {
      std::string list;
      for (std::size_t k = 0; k < failed.size() && k < 20; ++k) list += (k ? " " : "") + std::to_string(failed[k]);
      std::fprintf(stderr, "formflight sweep: failed runs: %s%s (see runs/NNNNNN/error.txt; rerun with --resume %s)\n",
                   list.c_str(), failed.size() > 20 ? " ..." : "", campaign.paths().dir.c_str());
    }
  }
  return unfinished == 0 ? kExitOk : kExitFailure;
}

int sweep_main(const SweepOptions& o) {
  return guarded([&] {
    if (o.engine != "local" && o.engine != "slurm" && o.engine != "parallel")
      throw sweep::CampaignError("--engine " + o.engine + ": expected local, slurm or parallel");
    const bool resuming = !o.resume_dir.empty();
    if (resuming && !o.out_dir.empty() && o.out_dir != o.resume_dir)
      throw sweep::CampaignError("--out and --resume name different folders");
    if (!resuming && o.out_dir.empty()) throw sweep::CampaignError("--out DIR (or --resume DIR) is required");
    if (!resuming && o.sweep_file.empty()) throw sweep::CampaignError("a sweep file is required");
    std::optional<sweep::Campaign> campaign;
    if (resuming) {
      campaign.emplace(sweep::Campaign::reopen(o.resume_dir, asset_directory()));
      if (!o.sweep_file.empty() && std::filesystem::absolute(o.sweep_file).lexically_normal() !=
                                       std::filesystem::absolute(campaign->spec().file).lexically_normal())
        throw sweep::CampaignError(o.resume_dir + " is a campaign of " + campaign->spec().file.string() + ", not " +
                                   o.sweep_file);
    } else {
      campaign.emplace(sweep::Campaign::plan(o.sweep_file, o.out_dir, asset_directory()));
      campaign->create(o.force);
    }
    if (!o.quiet)
      std::fprintf(stderr, "formflight sweep: %zu runs planned, %zu to run (engine %s)\n",
                   campaign->plan_data().runs.size(), campaign->pending().size(), o.engine.c_str());
    sweep::EngineOptions engine{jobs_or_cores(o.jobs), o.quiet, !o.no_wait, o.sshloginfile};
    if (o.engine == "local") sweep::run_local(*campaign, engine);
    if (o.engine == "parallel") sweep::run_parallel(*campaign, engine);
    if (o.engine == "slurm") {
      sweep::run_slurm(*campaign, engine);
      if (o.no_wait) return kExitOk;
    }
    return finish(*campaign, o.quiet);
  });
}

int chunk_main(const SweepOptions& o) {
  return guarded([&] {
    const sweep::Campaign campaign = sweep::Campaign::reopen(o.chunk_dir, asset_directory());
    const long long failures = sweep::run_chunk(campaign, o.chunk, jobs_or_cores(o.jobs == 0 ? 1 : o.jobs));
    return failures == 0 ? kExitOk : kExitFailure;
  });
}

int status_main(const SweepOptions& o) {
  return guarded([&] {
    const sweep::Campaign campaign = sweep::Campaign::reopen(o.status_dir, asset_directory());
    const auto pending = campaign.pending();
    const auto failed = campaign.failed();
    const auto chunks = campaign.pending_chunks();
    const std::size_t total = campaign.plan_data().runs.size();
    std::printf("runs %zu\nfinished %zu\nfailed %zu\npending %zu\n", total, total - pending.size(), failed.size(),
                pending.size() - failed.size());
    std::string list;
    for (long long i : failed) list += (list.empty() ? "" : " ") + std::to_string(i);
    std::printf("failed_runs %s\n", list.c_str());
    list.clear();
    for (long long c : chunks) list += (list.empty() ? "" : " ") + std::to_string(c);
    std::printf("pending_chunks %s\n", list.c_str());
    return pending.empty() ? kExitOk : kExitFailure;
  });
}

int collect_main(const SweepOptions& o) {
  return guarded([&] {
    const sweep::Campaign campaign = sweep::Campaign::reopen(o.collect_dir, asset_directory());
    return finish(campaign, o.quiet);
  });
}

}  // namespace

void add_sweep_command(CLI::App& root, int& exit_code) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = root.add_subcommand("sweep", "run a campaign: a parameter sweep or Monte Carlo of a scenario");
  cmd->require_subcommand(0, 1);
  cmd->add_option("sweep", o->sweep_file, "sweep file (TOML, docs/SWEEPS.md)");
  cmd->add_option("--out", o->out_dir, "campaign folder");
  cmd->add_option("--resume", o->resume_dir, "finish the campaign in DIR: only missing or failed runs");
  cmd->add_option("--jobs", o->jobs, "worker threads (local) or parallel jobs (default: the core count)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--engine", o->engine, "local, slurm or parallel")->capture_default_str();
  cmd->add_option("--sshloginfile", o->sshloginfile, "parallel: GNU parallel's host file (hosts share DIR)");
  cmd->add_flag("--no-wait", o->no_wait, "slurm: submit and return (then sweep status / sweep collect)");
  cmd->add_flag("--force", o->force, "replace an existing campaign in --out");
  cmd->add_flag("--quiet", o->quiet, "no progress output");

  CLI::App* chunk = cmd->add_subcommand("run-chunk", "run the pending runs of one chunk of a campaign");
  chunk->add_option("dir", o->chunk_dir, "campaign folder")->required();
  chunk->add_option("--chunk", o->chunk, "chunk number K (plan indices K*chunk_size ...)")->required();
  chunk->add_option("--jobs", o->jobs, "threads for this chunk (default 1)");
  chunk->add_flag("--quiet", o->quiet, "no progress output");
  CLI::App* status = cmd->add_subcommand("status", "count finished, failed and pending runs of a campaign");
  status->add_option("dir", o->status_dir, "campaign folder")->required();
  CLI::App* collect = cmd->add_subcommand("collect", "write results.csv, maps and reports of a campaign");
  collect->add_option("dir", o->collect_dir, "campaign folder")->required();
  collect->add_flag("--quiet", o->quiet, "no summary line");

  chunk->callback([o, &exit_code] { exit_code = chunk_main(*o); });
  status->callback([o, &exit_code] { exit_code = status_main(*o); });
  collect->callback([o, &exit_code] { exit_code = collect_main(*o); });
  cmd->callback([o, cmd, &exit_code] {
    if (cmd->get_subcommands().empty()) exit_code = sweep_main(*o);
  });
}

}  // namespace ff

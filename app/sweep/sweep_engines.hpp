#pragma once
// The engines that run a campaign's pending runs (docs/SWEEPS.md, "Engines"):
// - local: worker threads in this process (each run is independent: its own Simulation);
// - slurm: a job array, one element per chunk of chunk_size plan indices, each element running
//   `formflight sweep run-chunk DIR --chunk K`; submitted with sbatch, waited for or not;
// - parallel: the same chunk commands through GNU parallel, locally or on --sshloginfile hosts
//   that share the campaign folder.
// Every engine only produces run files and manifest lines; collect() makes the outputs.
#include <string>

#include "app/sweep/sweep_campaign.hpp"

namespace ff::sweep {

struct EngineOptions {
  int jobs = 1;
  bool quiet = false;
  bool wait = true;          // slurm: sbatch --wait
  std::string sshloginfile;  // parallel: hosts (empty: this machine only)
};

// Each returns the number of pending runs it could not finish (failed or not run).
long long run_local(const Campaign& campaign, const EngineOptions& options);
// Writes DIR/slurm/array.sbatch and submits it. Without wait, returns the pending count at once.
// Throws std::runtime_error when sbatch fails.
long long run_slurm(const Campaign& campaign, const EngineOptions& options);
long long run_parallel(const Campaign& campaign, const EngineOptions& options);

// `formflight sweep run-chunk`: runs the pending runs of chunk K on `jobs` threads. Returns
// the number that failed.
long long run_chunk(const Campaign& campaign, long long chunk, int jobs);

// The path of this executable (/proc/self/exe), for the chunk commands.
std::string self_executable();

}  // namespace ff::sweep

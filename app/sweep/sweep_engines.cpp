#include "app/sweep/sweep_engines.hpp"

#include <cstdio>
#include <stdexcept>

#include "app/io/atomic_file.hpp"
#include "app/io/child_process.hpp"
#include "app/io/progress.hpp"

namespace ff::sweep {

namespace {

// Single-quoted for sh (the job script and GNU parallel's command line).
std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string absolute_dir(const Campaign& campaign) {
  return std::filesystem::absolute(campaign.paths().dir).lexically_normal().string();
}

// "3,7-9,12": the chunk list in Slurm's --array syntax.
std::string array_ranges(const std::vector<long long>& chunks) {
  std::string out;
  for (std::size_t i = 0; i < chunks.size();) {
    std::size_t j = i;
    while (j + 1 < chunks.size() && chunks[j + 1] == chunks[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += std::to_string(chunks[i]);
    if (j > i) out += "-" + std::to_string(chunks[j]);
    i = j + 1;
  }
  return out;
}

}  // namespace

std::string self_executable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("formflight") : path.string();
}

long long run_local(const Campaign& campaign, const EngineOptions& options) {
  const std::vector<long long> pending = campaign.pending();
  Progress progress("sweep " + campaign.spec().file.filename().string(), static_cast<double>(pending.size()), "runs",
                    options.quiet);
  const long long failures =
      campaign.run(pending, options.jobs, [&](long long done) { progress.update(static_cast<double>(done)); });
  progress.finish("");
  return failures;
}

long long run_chunk(const Campaign& campaign, long long chunk, int jobs) {
  if (chunk < 0 || chunk >= campaign.chunk_count())
    throw CampaignError("--chunk " + std::to_string(chunk) + ": the campaign has chunks 0.." +
                        std::to_string(campaign.chunk_count() - 1));
  const long long size = campaign.spec().chunk_size;
  std::vector<long long> mine;
  for (long long index : campaign.pending())
    if (index / size == chunk) mine.push_back(index);
  return campaign.run(mine, jobs, {});
}

long long run_slurm(const Campaign& campaign, const EngineOptions& options) {
  const std::vector<long long> chunks = campaign.pending_chunks();
  if (chunks.empty()) return 0;
  const SlurmOptions& slurm = campaign.spec().slurm;
  const std::string dir = absolute_dir(campaign);
  const std::filesystem::path slurm_dir = campaign.paths().dir / "slurm";
  std::error_code ec;
  std::filesystem::create_directories(slurm_dir, ec);
  if (ec) throw IoError("cannot create " + slurm_dir.string() + ": " + ec.message());
  std::string script = "#!/bin/sh\n#SBATCH --job-name=formflight-sweep\n";
  script += "#SBATCH --array=" + array_ranges(chunks) +
            (slurm.throttle > 0 ? "%" + std::to_string(slurm.throttle) : "") + "\n";
  script += "#SBATCH --output=" + dir + "/slurm/chunk-%a.out\n";
  script += "#SBATCH --time=" + slurm.time_limit + "\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
  if (!slurm.partition.empty()) script += "#SBATCH --partition=" + slurm.partition + "\n";
  for (const auto& line : slurm.extra) script += "#SBATCH " + line + "\n";
  script += "exec " + shell_quoted(self_executable()) + " sweep run-chunk " + shell_quoted(dir) +
            " --chunk \"$SLURM_ARRAY_TASK_ID\"\n";
  const auto script_path = slurm_dir / "array.sbatch";
  write_file_atomically(script_path, script);
  std::vector<std::string> argv{"sbatch", "--parsable"};
  if (options.wait) argv.push_back("--wait");
  argv.push_back(script_path.string());
  if (!options.quiet)
    std::fprintf(stderr, "formflight sweep: submitting %zu chunks to Slurm (%s)\n", chunks.size(), script_path.c_str());
  const ChildRun submitted = run_child(argv);
  std::string job = submitted.stdout_text;
  while (!job.empty() && (job.back() == '\n' || job.back() == '\r')) job.pop_back();
  if (!job.empty()) write_file_atomically(slurm_dir / "job_id", job + "\n");
  // sbatch --wait exits non-zero when an array element failed; the manifest says which.
  if (job.empty()) throw std::runtime_error("sbatch failed (is Slurm reachable? see its message above)");
  if (!options.wait) {
    if (!options.quiet)
      std::fprintf(stderr,
                   "formflight sweep: submitted job %s; follow it with formflight sweep status %s, finish with "
                   "formflight sweep collect %s\n",
                   job.c_str(), dir.c_str(), dir.c_str());
    return static_cast<long long>(campaign.pending().size());
  }
  return static_cast<long long>(campaign.pending().size());
}

long long run_parallel(const Campaign& campaign, const EngineOptions& options) {
  const std::vector<long long> chunks = campaign.pending_chunks();
  if (chunks.empty()) return 0;
  const std::string dir = absolute_dir(campaign);
  const std::filesystem::path parallel_dir = campaign.paths().dir / "parallel";
  std::error_code ec;
  std::filesystem::create_directories(parallel_dir, ec);
  if (ec) throw IoError("cannot create " + parallel_dir.string() + ": " + ec.message());
  std::string list;
  for (long long c : chunks) list += std::to_string(c) + "\n";
  const auto chunk_file = parallel_dir / "chunks.txt";
  write_file_atomically(chunk_file, list);
  std::vector<std::string> argv{"parallel", "--no-notice", "--joblog", (parallel_dir / "joblog.txt").string()};
  if (options.sshloginfile.empty()) {
    argv.insert(argv.end(), {"--jobs", std::to_string(options.jobs)});
  } else {
    argv.insert(argv.end(), {"--sshloginfile", options.sshloginfile});
  }
  argv.insert(argv.end(), {"--arg-file", chunk_file.string(), shell_quoted(self_executable()), "sweep", "run-chunk",
                           shell_quoted(dir), "--quiet", "--chunk", "{}"});
  if (!options.quiet) std::fprintf(stderr, "formflight sweep: %zu chunks through GNU parallel\n", chunks.size());
  run_child(argv);  // failures show in the manifest
  return static_cast<long long>(campaign.pending().size());
}

}  // namespace ff::sweep

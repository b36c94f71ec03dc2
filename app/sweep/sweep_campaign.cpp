#include "app/sweep/sweep_campaign.hpp"

#include <atomic>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "app/io/atomic_file.hpp"
#include "app/io/state_hash.hpp"
#include "app/sweep/sweep_report.hpp"
#include "app/sweep/sweep_run.hpp"

namespace ff::sweep {

namespace {

bool finished(const Manifest& m, const CampaignPaths& paths, long long index) {
  const auto it = m.entries.find(index);
  if (it == m.entries.end() || it->second.status == "failed") return false;
  std::error_code ec;
  return std::filesystem::is_regular_file(paths.row(index), ec);
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::filesystem::path CampaignPaths::run_dir(long long index) const {
  char name[32];
  std::snprintf(name, sizeof name, "%06lld", index);
  return dir / "runs" / name;
}

Campaign::Campaign(std::unique_ptr<PlanContext> context, Plan plan, CampaignPaths paths)
    : context_(std::move(context)), plan_(std::move(plan)), paths_(std::move(paths)) {}

Campaign Campaign::plan(const std::filesystem::path& sweep_file, const std::filesystem::path& out_dir,
                        const std::filesystem::path& asset_dir) {
  auto context = std::make_unique<PlanContext>(load_sweep(sweep_file), asset_dir);
  Plan plan = build_plan(*context);
  return Campaign(std::move(context), std::move(plan), CampaignPaths(out_dir));
}

Campaign Campaign::reopen(const std::filesystem::path& dir, const std::filesystem::path& asset_dir) {
  const CampaignPaths paths(dir);
  Manifest m;
  try {
    m = read_manifest(paths.manifest());
  } catch (const IoError& e) {
    throw CampaignError(e.what());
  }
  if (m.header.binary_version != binary_version())
    throw CampaignError(paths.manifest().string() + ": made by formflight " + m.header.binary_version +
                        ", this is formflight " + binary_version() + ": start a new campaign");
  Campaign c = Campaign::plan(m.header.sweep_file, dir, asset_dir);
  const auto refuse = [&](const char* what) {
    throw CampaignError(paths.manifest().string() + ": the " + std::string(what) +
                        " changed since the campaign started: start a new campaign (--force) instead of resuming");
  };
  if (hash_hex(c.plan_.sweep_hash) != m.header.sweep_hash) refuse("sweep file");
  if (hash_hex(c.plan_.base_hash) != m.header.base_hash) refuse("base scenario");
  if (hash_hex(c.plan_.hash) != m.header.plan_hash) refuse("plan");
  return c;
}

ManifestHeader Campaign::header() const {
  ManifestHeader h;
  h.sweep_file = std::filesystem::absolute(spec().file).lexically_normal().string();
  h.sweep_hash = hash_hex(plan_.sweep_hash);
  h.base_hash = hash_hex(plan_.base_hash);
  h.plan_hash = hash_hex(plan_.hash);
  h.binary_version = binary_version();
  h.runs_total = static_cast<long long>(plan_.runs.size());
  h.chunk_size = spec().chunk_size;
  return h;
}

void Campaign::create(bool force) {
  std::error_code ec;
  if (std::filesystem::exists(paths_.manifest(), ec) || std::filesystem::exists(paths_.dir / "runs", ec)) {
    if (!force)
      throw CampaignError(paths_.dir.string() + ": a campaign exists there (use --force to replace it, or --resume " +
                          paths_.dir.string() + " to finish it)");
    for (const char* name : {"runs", "maps", "slurm", "parallel"}) std::filesystem::remove_all(paths_.dir / name, ec);
    for (const char* name : {"manifest.jsonl", "plan.json", "results.csv", "report.md", "report.html"})
      std::filesystem::remove(paths_.dir / name, ec);
  }
  std::filesystem::create_directories(paths_.dir / "runs", ec);
  if (ec) throw IoError("cannot create " + (paths_.dir / "runs").string() + ": " + ec.message());
  write_file_atomically(paths_.plan(), plan_json(spec(), plan_));
  write_manifest_header(paths_.manifest(), header());
}

std::vector<long long> Campaign::pending() const {
  const Manifest m = read_manifest(paths_.manifest());
  std::vector<long long> out;
  for (const PlannedRun& run : plan_.runs)
    if (!finished(m, paths_, run.index)) out.push_back(run.index);
  return out;
}

std::vector<long long> Campaign::failed() const {
  const Manifest m = read_manifest(paths_.manifest());
  std::vector<long long> out;
  for (const auto& [index, entry] : m.entries)
    if (entry.status == "failed" && !finished(m, paths_, index)) out.push_back(index);
  return out;
}

long long Campaign::chunk_count() const {
  const long long n = static_cast<long long>(plan_.runs.size());
  return (n + spec().chunk_size - 1) / spec().chunk_size;
}

std::vector<long long> Campaign::pending_chunks() const {
  std::set<long long> chunks;
  for (long long index : pending()) chunks.insert(index / spec().chunk_size);
  return {chunks.begin(), chunks.end()};
}

void Campaign::run_one(long long index) const {
  const PlannedRun& run = plan_.runs.at(static_cast<std::size_t>(index));
  const auto dir = paths_.run_dir(index);
  std::string status;
  try {
    const RunMetrics m = execute_run(context_->scenario(run, plan_.keys), spec(), dir);
    write_file_atomically(paths_.row(index), metrics_cells(m) + "\n");
    status = m.status;
  } catch (const IoError&) {
    throw;  // the campaign folder is unusable: stop
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    write_file_atomically(dir / "error.txt", std::string(e.what()) + "\n");
    std::filesystem::remove(paths_.row(index), ec);
    status = "failed";
  }
  append_manifest_entry(paths_.manifest(), ManifestEntry{index, status, hash_hex(run.scenario_hash)});
  if (status == "failed") throw std::runtime_error("run " + std::to_string(index) + " failed");
}

long long Campaign::run(const std::vector<long long>& indices, int jobs,
                        const std::function<void(long long)>& on_done) const {
  std::atomic<std::size_t> next{0};
  std::atomic<long long> done{0}, failures{0};
  std::mutex report_mutex;
  std::exception_ptr io_error;
  const auto worker = [&] {
    while (true) {
      const std::size_t k = next.fetch_add(1);
      if (k >= indices.size()) return;
      try {
        run_one(indices[k]);
      } catch (const IoError&) {
        const std::lock_guard lock(report_mutex);
        if (!io_error) io_error = std::current_exception();
        next.store(indices.size());
        return;
      } catch (const std::exception&) {
        ++failures;
      }
      const long long finished_count = ++done;
      const std::lock_guard lock(report_mutex);
      if (on_done) on_done(finished_count);
    }
  };
  const int threads = std::max(1, std::min<int>(jobs, static_cast<int>(indices.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (io_error) std::rethrow_exception(io_error);
  return failures.load();
}

long long Campaign::collect() const {
  const Manifest m = read_manifest(paths_.manifest());
  CampaignResults results;
  results.keys = plan_.keys;
  long long unfinished = 0;
  for (const PlannedRun& run : plan_.runs) {
    ResultRow row;
    row.index = run.index;
    row.seed = run.seed;
    row.values = run.values;
    if (finished(m, paths_, run.index)) {
      row.metrics = read_file(paths_.row(run.index));
      while (!row.metrics.empty() && row.metrics.back() == '\n') row.metrics.pop_back();
    } else {
      const auto it = m.entries.find(run.index);
      row.metrics = empty_metrics_cells(it != m.entries.end() ? "failed" : "missing");
      ++unfinished;
    }
    results.rows.push_back(std::move(row));
  }
  write_file_atomically(paths_.results(), results_csv(results));
  const std::vector<std::string> maps = write_maps(spec(), results, paths_.maps());
  write_reports(spec(), results, maps, paths_.dir);
  return unfinished;
}

}  // namespace ff::sweep

#pragma once
// A campaign folder (docs/SWEEPS.md, "Outputs") and the steps every engine shares: open a new
// or resumed campaign, run a set of plan indices in this process, and collect the results.
//
// Durability: a run's files (runs/NNNNNN/summary.json, row.csv) are written atomically, then its
// manifest line is appended and fsynced. A run counts as finished when it has a manifest line
// and its row file; anything else is rerun by --resume. results.csv, the maps and the reports
// are written from the row files in index order, so they do not depend on the engine, the
// number of jobs, the order of completion or interruptions.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/sweep/sweep_manifest.hpp"
#include "app/sweep/sweep_plan.hpp"

namespace ff::sweep {

struct CampaignPaths {
  explicit CampaignPaths(std::filesystem::path dir_) : dir(std::move(dir_)) {}
  std::filesystem::path dir;
  std::filesystem::path plan() const { return dir / "plan.json"; }
  std::filesystem::path manifest() const { return dir / "manifest.jsonl"; }
  std::filesystem::path results() const { return dir / "results.csv"; }
  std::filesystem::path maps() const { return dir / "maps"; }
  std::filesystem::path run_dir(long long index) const;
  std::filesystem::path row(long long index) const { return run_dir(index) / "row.csv"; }
};

// A user error in opening a campaign (exit 2): changed inputs, an existing folder.
class CampaignError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Campaign {
 public:
  // Reads the sweep and builds the whole plan. Throws SourceError for a bad sweep or run.
  static Campaign plan(const std::filesystem::path& sweep_file, const std::filesystem::path& out_dir,
                       const std::filesystem::path& asset_dir);
  // A campaign folder made before: its manifest names the sweep file. Throws CampaignError when
  // the sweep file, the base scenario, the plan or the binary version changed since.
  static Campaign reopen(const std::filesystem::path& dir, const std::filesystem::path& asset_dir);

  // Starts the folder: plan.json and the manifest header. An existing campaign folder is an
  // error unless force (which removes its runs and outputs first). Throws CampaignError, IoError.
  void create(bool force);

  const SweepSpec& spec() const { return context_->spec(); }
  const Plan& plan_data() const { return plan_; }
  const CampaignPaths& paths() const { return paths_; }
  // Plan indices with no finished result (missing, or failed), in index order.
  std::vector<long long> pending() const;
  // The indices of failed runs (a manifest line with status failed).
  std::vector<long long> failed() const;
  // The chunks (of spec().chunk_size indices each) that hold a pending run.
  std::vector<long long> pending_chunks() const;
  long long chunk_count() const;

  // Runs these plan indices in this process on `jobs` threads; on_done(finished count) after
  // each. Returns the number of runs that failed (exceptions, recorded as status failed).
  long long run(const std::vector<long long>& indices, int jobs, const std::function<void(long long)>& on_done) const;
  // Writes results.csv, maps/ and report.md / report.html. Returns the number of runs without a
  // finished result (missing or failed).
  long long collect() const;

 private:
  Campaign(std::unique_ptr<PlanContext> context, Plan plan, CampaignPaths paths);
  ManifestHeader header() const;
  void run_one(long long index) const;
  std::unique_ptr<PlanContext> context_;
  Plan plan_;
  CampaignPaths paths_;
};

}  // namespace ff::sweep

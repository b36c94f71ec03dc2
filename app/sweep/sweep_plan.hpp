#pragma once
// The plan of a campaign: every run's index, parameter values, derived seed and scenario,
// built from the sweep file and checked before anything runs. A run's scenario is the base
// scenario's parsed TOML document with the run's values written into it, read by the normal
// scenario reader (read_scenario), so a run is exactly what `formflight run` would accept.
//
// Indices: grid points in row-major order of the axes (the last axis varies fastest), each
// repeated `samples` times: index = point * samples + sample. Run seeds depend on the index
// alone: run_seed = SplitMix64(sweep seed XOR index).next(), and a run's Monte Carlo values are
// the draws of SplitMix64(run_seed), one (two for normal) per Monte Carlo axis in file order,
// so any run can be recomputed by itself, whatever else the plan holds.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "app/scenario/scenario.hpp"
#include "app/sweep/sweep_spec.hpp"

namespace ff::sweep {

struct PlannedRun {
  long long index = 0;
  std::uint64_t seed = 0;           // the derived run seed
  toml::array values;               // one per plan column (Plan::keys)
  std::uint64_t scenario_hash = 0;  // FNV-1a 64 of the run's scenario document as toml++ writes it
};

struct Plan {
  std::vector<std::string> keys;  // the columns: axis keys in file order, or the table's header
  std::vector<PlannedRun> runs;
  std::uint64_t sweep_hash = 0;  // FNV-1a 64 of the sweep file's bytes
  std::uint64_t base_hash = 0;   // ... of the base scenario's bytes (and the run table's, if any)
  std::uint64_t hash = 0;        // ... of every run's index, seed and scenario hash
};

// The base scenario's document and what reading a run needs.
class PlanContext {
 public:
  PlanContext(const SweepSpec& spec, std::filesystem::path asset_dir);
  const SweepSpec& spec() const { return spec_; }
  // The run's scenario (read and validated). Throws SourceError: at the sweep file's axis (or the
  // table's cell) for a value the scenario reader rejects, at the base file otherwise.
  Scenario scenario(const PlannedRun& run, const std::vector<std::string>& keys) const;
  // The run's scenario document as TOML text.
  std::string scenario_text(const PlannedRun& run, const std::vector<std::string>& keys) const;

 private:
  toml::table edited(const PlannedRun& run, const std::vector<std::string>& keys) const;
  SweepSpec spec_;
  std::filesystem::path asset_dir_;
  toml::table base_;
};

// Builds and checks every run. Throws SourceError (FILE:LINE:COL), e.g. for more runs than
// max_runs, an axis over an unknown key (the reader's message lists the valid keys) or a value
// out of range.
Plan build_plan(const PlanContext& context);

// The run seed of `index` (see above).
std::uint64_t run_seed(std::uint64_t sweep_seed, long long index);
// A value as it appears in results.csv and messages: numbers in shortest round-trip form,
// strings bare, arrays as TOML ("[1, 2]").
std::string value_text(const toml::node& value);
// plan.json (docs/SWEEPS.md).
std::string plan_json(const SweepSpec& spec, const Plan& plan);

}  // namespace ff::sweep

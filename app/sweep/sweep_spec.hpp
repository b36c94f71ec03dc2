#pragma once
// A campaign's sweep file (TOML, docs/SWEEPS.md): a base scenario and the axes over its keys.
// Reading checks types and ranges only; whether each run is a valid scenario is checked when the
// plan is built (sweep_plan.hpp). Errors are SweepError, "FILE:LINE:COL: message".
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "sim/source_error.hpp"

namespace ff::sweep {

class SweepError : public SourceError {
 public:
  using SourceError::SourceError;
};

enum class AxisKind {
  values,       // grid: the listed values
  linspace,     // grid: count values evenly spaced from start to stop (both included)
  logspace,     // grid: count values evenly spaced in log10 from start to stop (both > 0)
  uniform,      // Monte Carlo: uniform on [low, high)
  log_uniform,  // Monte Carlo: log10 uniform on [low, high), both > 0
  normal,       // Monte Carlo: mean, standard deviation
  run_seed,     // each run's derived seed (an integer), e.g. for thrust.seed
};

bool is_grid(AxisKind kind);
const char* to_string(AxisKind kind);

struct SourcePosition {
  int line = 1;
  int column = 1;
};

struct Axis {
  std::string key;  // a dotted scenario key: "thrust.epsilon", "satellite.2.e" ([[satellite]] index 2)
  AxisKind kind = AxisKind::values;
  toml::array values;            // kind values: the values as written (any TOML type)
  double first = 0, second = 0;  // start/stop, low/high or mean/sigma
  long long count = 0;           // linspace, logspace
  bool integer = false;          // round each number to the nearest integer (integer keys)
  SourcePosition at;             // the axis's `key` in the sweep file
};

// A run of an explicit table: one CSV row, each cell a TOML value.
struct TableRow {
  toml::array values;  // one per table column
  int line = 0;        // line in the CSV file
};

struct RunTable {
  std::filesystem::path path;
  std::vector<std::string> keys;       // the header's scenario keys
  std::vector<SourcePosition> key_at;  // where each header key is, in the CSV file
  std::vector<TableRow> rows;
};

struct MapSpec {
  std::string x, y;  // axis keys; y empty: line plots over x
};

struct SlurmOptions {
  std::string partition;  // empty: the cluster's default
  std::string time_limit = "1:00:00";
  int throttle = 0;                // the array's % limit; 0: none
  std::vector<std::string> extra;  // more #SBATCH lines, as written
};

struct SweepSpec {
  std::filesystem::path file;  // the sweep file as named
  std::filesystem::path base;  // the base scenario, resolved against the sweep file's folder
  SourcePosition base_at;
  std::uint64_t seed = 1;
  long long samples = 1;  // Monte Carlo runs per grid point
  long long max_runs = 10000;
  long long chunk_size = 10;  // runs per slurm / parallel chunk
  bool timeseries = false;    // write runs/NNNNNN/timeseries.csv
  double escape_km = 1000.0;  // a run whose separation exceeds this is "escaped"
  double collide_km = 0.01;   // a run whose separation falls below this is "collided"
  std::vector<Axis> axes;
  std::optional<RunTable> table;
  std::vector<MapSpec> maps;
  SlurmOptions slurm;
};

// The most runs a sweep may declare with max_runs.
inline constexpr long long kMaxRunsLimit = 1000000;

SweepSpec load_sweep(const std::filesystem::path& file);
SweepSpec parse_sweep(const std::string& text, const std::filesystem::path& file);

}  // namespace ff::sweep

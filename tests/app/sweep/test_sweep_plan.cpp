// Plans of campaigns: index order, grid values, derived seeds, run tables, and the checks that
// refuse a bad run before anything starts.
#include <gtest/gtest.h>

#include <map>

#include "app/sweep/sweep_manifest.hpp"
#include "app/sweep/sweep_plan.hpp"
#include "support/sweep_test_support.hpp"
#include "support/temp_files.hpp"

namespace ff::sweep {
namespace {

using test::TempDir;
using test::write_text;

Plan plan_of(const TempDir& dir, const std::string& sweep_text) {
  write_text(dir / "sweep.toml", sweep_text);
  const PlanContext context(load_sweep(dir / "sweep.toml"), FORMFLIGHT_ASSET_DIR);
  return build_plan(context);
}

std::string base_line() { return "base = \"" + test::tandem_path() + "\"\n"; }

double number(const PlannedRun& run, std::size_t column) { return run.values.get(column)->value<double>().value(); }

TEST(SweepPlan, GridIsRowMajorWithTheLastAxisFastestAndExactEndpoints) {
  TempDir dir;
  const Plan plan = plan_of(dir, base_line() +
                                     "[[axis]]\nkey = \"thrust.epsilon\"\nlogspace = [1e-7, 1e-5, 3]\n"
                                     "[[axis]]\nkey = \"formation.delta_a_km\"\nlinspace = [0.5, 1.5, 2]\n");
  ASSERT_EQ(plan.runs.size(), 6u);
  ASSERT_EQ(plan.keys, (std::vector<std::string>{"thrust.epsilon", "formation.delta_a_km"}));
  const double eps[] = {1e-7, 1e-6, 1e-5};
  const double da[] = {0.5, 1.5};
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(plan.runs[k].index, static_cast<long long>(k));
    EXPECT_EQ(number(plan.runs[k], 1), da[k % 2]);  // endpoints exact: written, not computed
    // 1e-6 is 10^-6 computed: within 4 ulp of the decimal.
    EXPECT_NEAR(number(plan.runs[k], 0), eps[k / 2], 4e-16 * eps[k / 2]);
  }
  EXPECT_EQ(number(plan.runs[0], 0), 1e-7);
  EXPECT_EQ(number(plan.runs[5], 0), 1e-5);
}

TEST(SweepPlan, RunSeedsAndMonteCarloValuesDependOnTheIndexAlone) {
  TempDir small, large;
  const std::string axes =
      "[[axis]]\nkey = \"thrust.direction_noise\"\nuniform = [0.0, 0.2]\n"
      "[[axis]]\nkey = \"thrust.seed\"\nrun_seed = true\n";
  const Plan a = plan_of(small, base_line() + "seed = 11\nsamples = 3\n" + axes);
  const Plan b = plan_of(large, base_line() + "seed = 11\nsamples = 40\n" + axes);
  ASSERT_EQ(a.runs.size(), 3u);
  ASSERT_EQ(b.runs.size(), 40u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a.runs[k].seed, b.runs[k].seed);
    EXPECT_EQ(a.runs[k].seed, run_seed(11, static_cast<long long>(k)));
    EXPECT_EQ(number(a.runs[k], 0), number(b.runs[k], 0));
    EXPECT_EQ(a.runs[k].scenario_hash, b.runs[k].scenario_hash);
    EXPECT_EQ(a.runs[k].values.get(1)->value<std::int64_t>().value(), static_cast<std::int64_t>(a.runs[k].seed >> 1));
  }
  // The draws differ between runs and stay in the range.
  for (const PlannedRun& r : b.runs) {
    EXPECT_GE(number(r, 0), 0.0);
    EXPECT_LT(number(r, 0), 0.2);
  }
  EXPECT_NE(number(b.runs[0], 0), number(b.runs[1], 0));
  // Another sweep seed gives other runs (the seed is live).
  TempDir other;
  const Plan c = plan_of(other, base_line() + "seed = 12\nsamples = 3\n" + axes);
  EXPECT_NE(c.runs[0].seed, a.runs[0].seed);
  EXPECT_NE(c.hash, a.hash);
}

TEST(SweepPlan, NormalDrawsHaveTheRequestedMeanAndSpread) {
  TempDir dir;
  const Plan plan =
      plan_of(dir, base_line() + "samples = 4000\n[[axis]]\nkey = \"formation.i_deg\"\nnormal = [30.0, 2.0]\n");
  double sum = 0, sum2 = 0;
  for (const PlannedRun& r : plan.runs) {
    sum += number(r, 0);
    sum2 += number(r, 0) * number(r, 0);
  }
  const double n = static_cast<double>(plan.runs.size());
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  // Standard errors: sigma / sqrt(n) = 0.032 for the mean, sigma / sqrt(2n) = 0.022 for sigma; 4 of each.
  EXPECT_NEAR(mean, 30.0, 0.13);
  EXPECT_NEAR(sigma, 2.0, 0.09);
}

TEST(SweepPlan, TableRunsTakeEachRowAsWrittenAndAnyTomlValue) {
  TempDir dir;
  write_text(
      dir / "runs.csv",
      "thrust.epsilon,model.gravity,thrust.thrusters\n1e-6,\"\"\"j2\"\"\",\"[1]\"\n2e-6,\"\"\"point\"\"\",\"all\"\n");
  // A bare `all` is not TOML: the cell is reported at its line and column.
  EXPECT_THROW(plan_of(dir, base_line() + "table = \"runs.csv\"\n"), SourceError);
  write_text(dir / "runs.csv",
             "thrust.epsilon,model.gravity,thrust.thrusters\n1e-6,\"\"\"j2\"\"\",\"[1]\"\n2e-6,\"\"\"point\"\"\","
             "\"\"\"all\"\"\"\n");
  const Plan plan = plan_of(dir, base_line() + "table = \"runs.csv\"\n");
  ASSERT_EQ(plan.runs.size(), 2u);
  EXPECT_EQ(value_text(*plan.runs[0].values.get(1)), "j2");
  EXPECT_EQ(value_text(*plan.runs[0].values.get(2)), "[ 1 ]");
  EXPECT_EQ(value_text(*plan.runs[1].values.get(2)), "all");
}

std::string error_of(const std::string& sweep_text) {
  TempDir dir;
  try {
    plan_of(dir, sweep_text);
  } catch (const SourceError& e) {
    const std::string what = e.what();
    return what.substr(what.find("sweep.toml"));
  }
  return "no error";
}

TEST(SweepPlan, BadRunsAreReportedAtTheirAxisBeforeAnythingRuns) {
  EXPECT_EQ(error_of(base_line() + "[[axis]]\nkey = \"formation.e\"\nvalues = [0.01, 1.5]\n"),
            "sweep.toml:3:7: run 1 (formation.e = 1.5): formation.e: eccentricity must be in [0, 1), got 1.5");
  const std::string unknown = error_of(base_line() + "[[axis]]\nkey = \"thrust.zzz\"\nvalues = [1]\n");
  EXPECT_NE(unknown.find("sweep.toml:3:7: run 0 (thrust.zzz = 1): unknown key 'zzz' in [thrust]"), std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("epsilon"), std::string::npos) << "the valid keys are listed: " << unknown;
  EXPECT_EQ(error_of(base_line() + "max_runs = 10\n[[axis]]\nkey = \"formation.e\"\nlinspace = [0.0, 0.1, 11]\n"),
            "sweep.toml:4:7: the sweep has 11 runs, more than max_runs = 10 (set max_runs, at most 1000000, or use "
            "fewer values)");
  EXPECT_EQ(error_of(base_line() + "[[axis]]\nkey = \"formation.e\"\nuniform = [0.2, 0.1]\n"),
            "sweep.toml:4:11: axis[1].uniform: needs low < high");
  // A valid sweep passes (the checks above are not always failing).
  EXPECT_EQ(error_of(base_line() + "[[axis]]\nkey = \"formation.e\"\nvalues = [0.01, 0.02]\n"), "no error");
}

TEST(ShippedSweeps, EveryFilePlansWithTheRunCountsOfDocsSweeps) {
  const std::filesystem::path dir = std::filesystem::path(FORMFLIGHT_ASSET_DIR) / "sweeps";
  const std::map<std::string, std::size_t> expected = {{"inclination_table.toml", 5},
                                                       {"epsilon_delta_a_map.toml", 20},
                                                       {"direction_noise_monte_carlo.toml", 50},
                                                       {"triangle_failure_monte_carlo.toml", 30}};
  std::map<std::string, std::size_t> found;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const PlanContext context(load_sweep(entry.path()), FORMFLIGHT_ASSET_DIR);
    found[entry.path().filename().string()] = build_plan(context).runs.size();
  }
  EXPECT_EQ(found, expected);
}

TEST(SweepManifest, AppendedLinesParseAndALastLineCutShortIsIgnored) {
  TempDir dir;
  const auto file = dir / "manifest.jsonl";
  ManifestHeader h;
  h.sweep_file = "/a/b \"c\".toml";
  h.sweep_hash = "0123";
  h.plan_hash = "4567";
  h.binary_version = binary_version();
  h.runs_total = 3;
  write_manifest_header(file, h);
  append_manifest_entry(file, {0, "bounded", "aa"});
  append_manifest_entry(file, {2, "failed", "bb"});
  append_manifest_entry(file, {2, "escaped", "bb"});
  std::ofstream(file, std::ios::app) << "{\"index\":1,\"sta";  // a kill in the middle of a write
  const Manifest m = read_manifest(file);
  EXPECT_EQ(m.header.sweep_file, h.sweep_file);
  EXPECT_EQ(m.header.plan_hash, "4567");
  EXPECT_EQ(m.header.runs_total, 3);
  ASSERT_EQ(m.entries.size(), 2u);
  EXPECT_EQ(m.entries.at(0).status, "bounded");
  EXPECT_EQ(m.entries.at(2).status, "escaped");  // the last line of a run wins
}

}  // namespace
}  // namespace ff::sweep

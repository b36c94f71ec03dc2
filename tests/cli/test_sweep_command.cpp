// `formflight sweep` end to end: outputs, the same bytes whatever the number of jobs, a campaign
// killed with SIGKILL and resumed, and the refusals (bad input, a changed sweep file).
#include <gtest/gtest.h>

#include <csignal>

#include "support/reliability_support.hpp"
#include "support/sweep_test_support.hpp"

namespace ff::test {
namespace {

std::size_t manifest_lines(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(SweepCommand, WritesEveryOutputAndTheSameBytesWithOneOrTwoJobs) {
  TempDir dir;
  write_text(dir / "sweep.toml", dozen_runs_sweep());
  const auto one =
      run_formflight("sweep " + quoted(dir / "sweep.toml") + " --out " + quoted(dir / "one") + " --jobs 1 --quiet");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto two =
      run_formflight("sweep " + quoted(dir / "sweep.toml") + " --out " + quoted(dir / "two") + " --jobs 2 --quiet");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  for (const char* name : {"plan.json", "manifest.jsonl", "results.csv", "report.md", "report.html"})
    EXPECT_TRUE(std::filesystem::exists(dir / "one" / name)) << name;
  EXPECT_TRUE(std::filesystem::exists(dir / "one/runs/000011/summary.json"));
  const auto outputs = campaign_outputs(dir / "one");
  EXPECT_GT(outputs.size(), 10u) << "maps are drawn";
  EXPECT_EQ(outputs, campaign_outputs(dir / "two"));
  EXPECT_EQ(read_text(dir / "one/report.md"), read_text(dir / "two/report.md"));
  EXPECT_EQ(manifest_lines(dir / "one/manifest.jsonl"), 13u);  // the header and one line per run

  const std::string csv = outputs.at("results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "index,seed,thrust.epsilon,formation.delta_a_km,thrust.direction_noise,run.duration_tu,status,sim_status,"
            "t_end_tu,theta_amplitude_rad,theta_period_tu,theta_period_analytic_tu,distance_min_km,distance_max_km,"
            "delta_v_mps_per_year,steps");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 13);
  EXPECT_EQ(csv.find("failed"), std::string::npos);
  EXPECT_NE(csv.find(",bounded,ok,400,"), std::string::npos);
}

// Delta-v of two constant thrusters: 2 epsilon g_unit per second of flight, an exact reference
// (the magnitude does not depend on the direction noise); a perturbed epsilon must miss it.
TEST(SweepCommand, DeltaVPerYearIsTwiceEpsilonTimesAYearForTwoConstantThrusters) {
  TempDir dir;
  write_text(dir / "sweep.toml", "base = \"" + tandem_path() +
                                     "\"\n[[axis]]\nkey = \"thrust.epsilon\"\nvalues = [1e-6]\n"
                                     "[[axis]]\nkey = \"run.duration_tu\"\nvalues = [200.0]\n");
  const auto r = run_formflight("sweep " + quoted(dir / "sweep.toml") + " --out " + quoted(dir / "out") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = read_text(dir / "out/results.csv");
  const std::string row = csv.substr(csv.find('\n') + 1);
  std::vector<std::string> cells;
  std::stringstream in(row);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  ASSERT_EQ(cells.size(), 14u);
  const double dv = std::stod(cells[12]);
  const double g_unit_mps2 = 6378137.0 / (806.811064922699 * 806.811064922699);
  const auto expected = [&](double epsilon) { return 2 * epsilon * g_unit_mps2 * 365.25 * 86400.0; };
  // The trapezoid of a constant is exact; the sum of 400 samples rounds at 1e-13 relative.
  EXPECT_NEAR(dv, expected(1e-6), 1e-10 * expected(1e-6));
  EXPECT_GT(std::abs(dv - expected(1.0001e-6)), 1e-10 * expected(1e-6)) << "the check is live";
}

TEST(SweepCommand, KilledAndResumedGivesTheSameResultsAndMaps) {
  TempDir dir;
  write_text(dir / "sweep.toml", dozen_runs_sweep());
  const auto whole =
      run_formflight("sweep " + quoted(dir / "sweep.toml") + " --out " + quoted(dir / "whole") + " --jobs 1 --quiet");
  ASSERT_EQ(whole.exit_code, 0) << whole.err;

  const auto killed = dir / "killed";
  const pid_t pid = spawn_formflight(
      {"sweep", (dir / "sweep.toml").string(), "--out", killed.string(), "--jobs", "1", "--quiet"}, dir / "log.txt");
  bool hit = false;
  signal_when(
      pid, [&] { return manifest_lines(killed / "manifest.jsonl") >= 5; }, std::chrono::milliseconds(0), SIGKILL, hit);
  ASSERT_TRUE(hit) << "the campaign ended before the kill; make its runs longer";
  EXPECT_FALSE(std::filesystem::exists(killed / "results.csv"));
  const auto status = run_formflight("sweep status " + quoted(killed));
  EXPECT_EQ(status.exit_code, 1) << "runs are pending";
  const auto resumed = run_formflight("sweep --resume " + quoted(killed) + " --jobs 2 --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(campaign_outputs(killed), campaign_outputs(dir / "whole"));
  // Resuming a finished campaign runs nothing and writes the same bytes.
  const std::size_t lines = manifest_lines(killed / "manifest.jsonl");
  const auto again = run_formflight("sweep --resume " + quoted(killed) + " --quiet");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(manifest_lines(killed / "manifest.jsonl"), lines);
  EXPECT_EQ(campaign_outputs(killed), campaign_outputs(dir / "whole"));
}

TEST(SweepCommand, ResumeRerunsAFailedRunAndRefusesAChangedSweepFile) {
  TempDir dir;
  write_text(dir / "sweep.toml", dozen_runs_sweep());
  const auto first = run_formflight("sweep " + quoted(dir / "sweep.toml") + " --out " + quoted(dir / "c") + " --quiet");
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string results = read_text(dir / "c/results.csv");
  // A run recorded as failed (its row gone) is rerun, and only it.
  std::filesystem::remove(dir / "c/runs/000004/row.csv");
  {
    std::ofstream(dir / "c/manifest.jsonl", std::ios::app)
        << "{\"index\":4,\"status\":\"failed\",\"scenario_hash\":\"0\"}\n";
  }
  const auto status = run_formflight("sweep status " + quoted(dir / "c"));
  EXPECT_EQ(status.exit_code, 1);
  EXPECT_NE(status.out.find("failed_runs 4\n"), std::string::npos) << status.out;
  const auto resumed = run_formflight("sweep --resume " + quoted(dir / "c") + " --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(read_text(dir / "c/results.csv"), results);
  EXPECT_EQ(manifest_lines(dir / "c/manifest.jsonl"), 15u);

  write_text(dir / "sweep.toml", dozen_runs_sweep() + "# changed\n");
  const auto refused = run_formflight("sweep --resume " + quoted(dir / "c") + " --quiet");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("the sweep file changed since the campaign started"), std::string::npos) << refused.err;
}

TEST(SweepCommand, BadInputIsExitTwoWithFileLineColumnAndNothingWritten) {
  TempDir dir;
  write_text(dir / "sweep.toml",
             "base = \"" + tandem_path() + "\"\n[[axis]]\nkey = \"formation.e\"\nvalues = [0.5, 0.99]\n");
  const auto r = run_formflight("sweep " + quoted(dir / "sweep.toml") + " --out " + quoted(dir / "out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("sweep.toml:3:7: run 0 (formation.e = 0.5): "), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // An existing campaign is not overwritten without --force.
  write_text(dir / "sweep.toml", dozen_runs_sweep());
  ASSERT_EQ(
      run_formflight("sweep " + quoted(dir / "sweep.toml") + " --out " + quoted(dir / "out") + " --quiet").exit_code,
      0);
  const auto again =
      run_formflight("sweep " + quoted(dir / "sweep.toml") + " --out " + quoted(dir / "out") + " --quiet");
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("a campaign exists there"), std::string::npos) << again.err;
}

}  // namespace
}  // namespace ff::test

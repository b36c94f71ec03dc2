// `formflight run` killed and resumed: a run killed with SIGKILL at several moments (each resumed
// session killed again) and finally completed writes timeseries.csv and summary.json byte for byte
// like an uninterrupted run (summary.json's wall_seconds excepted), for both integrators; SIGINT and
// SIGTERM write a checkpoint and say how to resume; a changed scenario or a damaged checkpoint is
// refused with exit code 2.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "support/reliability_support.hpp"

namespace ff::test {
namespace {

using namespace std::chrono_literals;

// Three satellites (close passes: gauss_jackson8 bridges through DOP853), 12000 tu sampled every
// 0.5 tu (24001 rows, 14 MB): long enough to be killed at many points.
std::string triangle(const std::string& method) {
  return "title = \"kill and resume\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\nthrusters = \"all\"\n"
         "coupling = \"mean_direction\"\n[formation]\nsatellites = 3\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\n"
         "i_deg = 30.0\n[integrator]\nmethod = \"" +
         method + "\"\n[run]\nduration_tu = 12000.0\nsample_tu = 0.5\n";
}

struct Chain {
  int kills = 0;    // SIGKILLs that hit a running process
  int resumes = 0;  // sessions that started from a checkpoint
};

// A kill point: once the partial CSV holds `fraction` of the final size (0: at once), wait
// `extra` more, then SIGKILL.
struct KillPoint {
  double fraction;
  std::chrono::milliseconds extra;
};

// Runs until complete, killing session i at points[i] (a fresh start when no checkpoint exists).
Chain run_with_kills(const std::filesystem::path& scenario, const std::filesystem::path& out,
                     std::uintmax_t final_bytes, const std::vector<KillPoint>& points,
                     const std::filesystem::path& log) {
  Chain chain;
  const auto partial = out / "timeseries.csv.partial";
  for (std::size_t session = 0;; ++session) {
    const bool resume = std::filesystem::exists(out / "checkpoint.ffck");
    std::vector<std::string> args =
        resume ? std::vector<std::string>{"run", "--resume", out.string()}
               : std::vector<std::string>{"run", scenario.string(), "--out", out.string(), "--force"};
    for (const char* a : {"--quiet", "--checkpoint-every", "0.01"}) args.push_back(a);
    chain.resumes += resume;
    const pid_t pid = spawn_formflight(args, log);
    if (session < points.size()) {
      const auto threshold = static_cast<std::uintmax_t>(points[session].fraction * static_cast<double>(final_bytes));
      bool hit = false;
      const int rc = signal_when(
          pid, [&] { return size_or_zero(partial) >= threshold; }, points[session].extra, SIGKILL, hit);
      if (hit) {
        ++chain.kills;
        continue;
      }
      EXPECT_EQ(rc, 0) << read_text(log);
      return chain;
    }
    EXPECT_EQ(wait_for(pid), 0) << read_text(log);
    return chain;
  }
}

void expect_same_outputs(const std::filesystem::path& reference, const std::filesystem::path& out) {
  EXPECT_EQ(file_names(out), (std::set<std::string>{"summary.json", "timeseries.csv"}));
  const std::string a = read_text(reference / "timeseries.csv"), b = read_text(out / "timeseries.csv");
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "timeseries.csv differs";
  EXPECT_EQ(summary_without_wall_time(reference / "summary.json"), summary_without_wall_time(out / "summary.json"));
}

void kill_and_resume(const std::string& method) {
  TempDir dir;
  const auto scenario = dir / "triangle.toml";
  write_text(scenario, triangle(method));
  const auto log = dir / "log";
  ASSERT_EQ(
      run_formflight("run '" + scenario.string() + "' --out '" + (dir / "reference").string() + "' --quiet").exit_code,
      0);
  // Kill points: at start-up (before any checkpoint), then spread over the run by progress, each
  // a few milliseconds after the threshold so that kills fall at arbitrary instructions (inside a
  // step, a CSV write, a checkpoint's rename...).
  const std::uintmax_t final_bytes = size_or_zero(dir / "reference" / "timeseries.csv");
  const Chain chain =
      run_with_kills(scenario, dir / "out", final_bytes,
                     {{0.0, 5ms}, {0.12, 3ms}, {0.3, 17ms}, {0.45, 1ms}, {0.6, 29ms}, {0.8, 8ms}, {0.95, 0ms}}, log);
  expect_same_outputs(dir / "reference", dir / "out");
  EXPECT_GE(chain.kills, 5) << "the run ended before most kills: the kill points test nothing";
  EXPECT_GE(chain.resumes, 4);
  std::printf("%s: %d kills, %d resumes from a checkpoint\n", method.c_str(), chain.kills, chain.resumes);
}

TEST(CheckpointResume, KilledGaussJacksonRunResumesByteIdentical) { kill_and_resume("gauss_jackson8"); }
TEST(CheckpointResume, KilledDop853RunResumesByteIdentical) { kill_and_resume("dop853"); }

TEST(CheckpointResume, ComparisonRejectsADifferentRun) {
  // Designed to fail: a run with another tolerance is not "the same outputs".
  TempDir dir;
  std::string one = triangle("dop853");
  one.replace(one.find("12000.0"), 7, "1000.0");
  write_text(dir / "a.toml", one);
  std::string other = one;
  other.replace(other.find("[run]"), 5, "tolerance = 1e-11\n[run]");
  write_text(dir / "b.toml", other);
  ASSERT_EQ(
      run_formflight("run '" + (dir / "a.toml").string() + "' --out '" + (dir / "a").string() + "' --quiet").exit_code,
      0);
  ASSERT_EQ(
      run_formflight("run '" + (dir / "b.toml").string() + "' --out '" + (dir / "b").string() + "' --quiet").exit_code,
      0);
  EXPECT_NE(read_text(dir / "a" / "timeseries.csv"), read_text(dir / "b" / "timeseries.csv"));
}

// compare: also check the resumed outputs against an uninterrupted run (once is enough: the
// SIGKILL tests above do it at many more points).
void interrupt_then_resume(int signal, int expected_exit, bool compare) {
  TempDir dir;
  const auto scenario = dir / "triangle.toml";
  write_text(scenario, triangle("dop853"));
  const auto log = dir / "log";
  if (compare) {
    ASSERT_EQ(run_formflight("run '" + scenario.string() + "' --out '" + (dir / "reference").string() + "' --quiet")
                  .exit_code,
              0);
  }
  // --checkpoint-every 0: the only checkpoint is the one the signal asks for.
  // The signal comes once the first 1 MiB block of rows is on disk (the handlers are installed
  // before the partial file exists), whatever the machine's load.
  bool hit = false;
  const auto partial = dir / "out" / "timeseries.csv.partial";
  const int rc = signal_when(
      spawn_formflight(
          {"run", scenario.string(), "--out", (dir / "out").string(), "--quiet", "--checkpoint-every", "0"}, log),
      [&] { return size_or_zero(partial) >= (1u << 20); }, 0ms, signal, hit);
  ASSERT_TRUE(hit);
  EXPECT_EQ(rc, expected_exit) << read_text(log);
  EXPECT_NE(read_text(log).find("formflight run --resume " + (dir / "out").string()), std::string::npos)
      << read_text(log);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "checkpoint.ffck"));
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "timeseries.csv"));  // nothing under a final name yet

  // A changed scenario (even a comment) is refused, and nothing is touched.
  write_text(scenario, triangle("dop853") + "# edited\n");
  const auto refused = run_formflight("run --resume '" + (dir / "out").string() + "' --quiet");
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("changed since the checkpoint"), std::string::npos) << refused.err;
  write_text(scenario, triangle("dop853"));

  const auto resumed = run_formflight("run --resume '" + (dir / "out").string() + "' --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  if (compare) expect_same_outputs(dir / "reference", dir / "out");
}

TEST(CheckpointResume, SigtermCheckpointsAndTellsHowToResume) { interrupt_then_resume(SIGTERM, 128 + SIGTERM, true); }
TEST(CheckpointResume, SigintCheckpointsAndTellsHowToResume) { interrupt_then_resume(SIGINT, 128 + SIGINT, false); }

TEST(CheckpointResume, DamagedOrMissingCheckpointIsRefused) {
  TempDir dir;
  const auto scenario = dir / "triangle.toml";
  write_text(scenario, triangle("dop853"));
  bool hit = false;
  const auto partial = dir / "out" / "timeseries.csv.partial";
  signal_when(
      spawn_formflight(
          {"run", scenario.string(), "--out", (dir / "out").string(), "--quiet", "--checkpoint-every", "0"},
          dir / "log"),
      [&] { return size_or_zero(partial) >= (1u << 20); }, 0ms, SIGTERM, hit);
  ASSERT_TRUE(hit);
  const auto file = dir / "out" / "checkpoint.ffck";
  std::string bytes = read_text(file);
  ASSERT_GT(bytes.size(), 200u);
  bytes[bytes.size() / 2] ^= 0x01;  // one bit of the payload
  write_text(file, bytes);
  const auto damaged = run_formflight("run --resume '" + (dir / "out").string() + "' --quiet");
  EXPECT_EQ(damaged.exit_code, 2);
  EXPECT_NE(damaged.err.find("damaged"), std::string::npos) << damaged.err;
  write_text(file, bytes.substr(0, 100));
  const auto truncated = run_formflight("run --resume '" + (dir / "out").string() + "' --quiet");
  EXPECT_EQ(truncated.exit_code, 2);
  EXPECT_NE(truncated.err.find(file.string()), std::string::npos) << truncated.err;
  const auto missing = run_formflight("run --resume '" + (dir / "nowhere").string() + "' --quiet");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no checkpoint"), std::string::npos) << missing.err;
  // A fresh run into a folder holding a checkpoint needs --force.
  const auto fresh = run_formflight("run '" + scenario.string() + "' --out '" + (dir / "out").string() + "' --quiet");
  EXPECT_EQ(fresh.exit_code, 2);
  EXPECT_NE(fresh.err.find("--resume"), std::string::npos) << fresh.err;
}

}  // namespace
}  // namespace ff::test

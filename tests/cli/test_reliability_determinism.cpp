// The determinism contract (docs/RELIABILITY.md, "Determinism"), on one machine and build: the
// same inputs give the same bytes across runs, with and without checkpoints (many of them), with
// the render pipeline's threads or the sequential loop, and with or without rendering
// (render --timeseries against run). The neighbouring tests cover the rest: test_render_pipeline
// (MP4 of the pipeline = MP4 of the sequential loop), test_state_hash (replay hashes).
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <string>

#include "support/reliability_support.hpp"

namespace ff::test {
namespace {

std::string scenario(const std::string& method, double duration_tu, double sample_tu) {
  return "title = \"determinism\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\nthrusters = \"all\"\n"
         "coupling = \"mean_direction\"\n[formation]\nsatellites = 3\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\ni_deg "
         "= 30.0\n"
         "[integrator]\nmethod = \"" +
         method + "\"\n[run]\nduration_tu = " + std::to_string(duration_tu) +
         "\nsample_tu = " + std::to_string(sample_tu) + "\n";
}

// The bytes of every file of a folder, by name.
std::map<std::string, std::string> folder_bytes(const std::filesystem::path& folder) {
  std::map<std::string, std::string> bytes;
  for (const auto& name : file_names(folder)) bytes[name] = read_text(folder / name);
  return bytes;
}

void run_is_reproducible(const std::string& method) {
  TempDir dir;
  write_text(dir / "s.toml", scenario(method, 1000.0, 0.5));
  const std::string s = quoted(dir / "s.toml");
  ASSERT_EQ(run_formflight("run " + s + " --out '" + (dir / "a").string() + "' --quiet").exit_code, 0);
  ASSERT_EQ(run_formflight("run " + s + " --out '" + (dir / "b").string() + "' --quiet").exit_code, 0);
  // A checkpoint every millisecond (hundreds of them): saving must not perturb a bit.
  ASSERT_EQ(
      run_formflight("run " + s + " --out '" + (dir / "c").string() + "' --quiet --checkpoint-every 1e-3").exit_code,
      0);
  const std::string csv = read_text(dir / "a" / "timeseries.csv");
  EXPECT_GT(csv.size(), 50000u);
  EXPECT_TRUE(csv == read_text(dir / "b" / "timeseries.csv"));
  EXPECT_TRUE(csv == read_text(dir / "c" / "timeseries.csv"));
  const std::string summary = summary_without_wall_time(dir / "a" / "summary.json");
  EXPECT_EQ(summary, summary_without_wall_time(dir / "b" / "summary.json"));
  EXPECT_EQ(summary, summary_without_wall_time(dir / "c" / "summary.json"));
}

TEST(Determinism, RunGivesTheSameBytesWithAndWithoutCheckpointsGaussJackson) { run_is_reproducible("gauss_jackson8"); }
TEST(Determinism, RunGivesTheSameBytesWithAndWithoutCheckpointsDop853) { run_is_reproducible("dop853"); }

// The paper's full model (36x36 field turning with the Earth, Sun, Moon) for 300 tu.
std::string full_model_scenario(const std::string& epsilon) {
  return "title = \"libm variants\"\n[model]\ngravity = \"harmonics\"\nfield = \"egm96_to36\"\ndegree = 36\n"
         "order = 36\nearth_rotation = true\nthird_bodies = [\"sun\", \"moon\"]\nepoch = \"2015-01-01T00:00:00\"\n"
         "[thrust]\nepsilon = " +
         epsilon +
         "\nthrusters = \"all\"\n[formation]\nsatellites = 2\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\n"
         "i_deg = 30.0\n[run]\nduration_tu = 300\nsample_tu = 0.5\n";
}

std::string run_timeseries(const TempDir& dir, const std::string& name, const std::string& scenario_text,
                           const char* glibc_tunables) {
  write_text(dir / (name + ".toml"), scenario_text);
  if (glibc_tunables != nullptr) setenv("GLIBC_TUNABLES", glibc_tunables, 1);
  const ProcessResult r =
      run_formflight("run " + quoted(dir / (name + ".toml")) + " --out '" + (dir / name).string() + "' --quiet");
  unsetenv("GLIBC_TUNABLES");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_text(dir / name / "timeseries.csv");
}

// glibc picks FMA/AVX2 variants of sin, cos, exp, log, pow, atan2 by CPU feature; the tunable
// below makes this process pick the generic ones, as a CPU without those features would. The
// simulation uses none of them (sim/det_math.hpp), so the bytes must not move (with glibc's
// functions in the simulation this run differs from line 59 of timeseries.csv on an AMD EPYC
// with AVX-512 and glibc 2.36). On a CPU without
// FMA and AVX2 both runs take the same variants and the test shows nothing (it still passes).
TEST(Determinism, RunGivesTheSameBytesWhicheverLibmVariantsTheCpuSelects) {
  TempDir dir;
  const std::string reference = run_timeseries(dir, "native", full_model_scenario("1e-6"), nullptr);
  EXPECT_GT(reference.size(), 50000u);
  EXPECT_TRUE(reference == run_timeseries(dir, "generic", full_model_scenario("1e-6"),
                                          "glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX512F"));
  // Designed to fail: epsilon 1e-10 larger must give other bytes (one ulp, 2e-16, moves no printed
  // digit in 300 tu).
  EXPECT_FALSE(reference == run_timeseries(dir, "nudged", full_model_scenario("1.0000000001e-6"), nullptr));
}

TEST(Determinism, RenderGivesTheSameBytesWithAnyThreadingAndMatchesRun) {
  TempDir dir;
  // 16 frames 0.5 tu apart: the run samples exactly the frame times (0 .. 7.5 tu).
  write_text(dir / "s.toml", scenario("gauss_jackson8", 7.5, 0.5));
  const std::string s = quoted(dir / "s.toml");
  const std::string options = " --frames 16 --time-per-frame 0.5 --size 160x90 --quiet";
  const auto render = [&](const std::string& name, const std::string& extra) {
    const auto r = run_formflight("render " + s + " --out '" + (dir / name).string() + "'" + options + extra);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  render("png_pipeline", " --timeseries '" + (dir / "render.csv").string() + "'");
  render("png_sequential", " --sequential");
  render("png_again", "");
  render("a.mp4", "");
  render("b.mp4", "");
  const auto frames = folder_bytes(dir / "png_pipeline");
  EXPECT_EQ(frames.size(), 16u);
  EXPECT_TRUE(frames == folder_bytes(dir / "png_sequential"));
  EXPECT_TRUE(frames == folder_bytes(dir / "png_again"));
  EXPECT_TRUE(read_text(dir / "a.mp4") == read_text(dir / "b.mp4"));
  ASSERT_EQ(run_formflight("run " + s + " --out '" + (dir / "run").string() + "' --quiet").exit_code, 0);
  EXPECT_TRUE(read_text(dir / "render.csv") == read_text(dir / "run" / "timeseries.csv"));
}

TEST(Determinism, ComparisonSeesAnotherScenario) {
  // Designed to fail: another sampling gives other bytes, so the equalities above can fail.
  TempDir dir;
  write_text(dir / "a.toml", scenario("dop853", 100.0, 0.5));
  write_text(dir / "b.toml", scenario("dop853", 100.0, 0.25));
  ASSERT_EQ(
      run_formflight("run '" + (dir / "a.toml").string() + "' --out '" + (dir / "a").string() + "' --quiet").exit_code,
      0);
  ASSERT_EQ(
      run_formflight("run '" + (dir / "b.toml").string() + "' --out '" + (dir / "b").string() + "' --quiet").exit_code,
      0);
  EXPECT_NE(summary_without_wall_time(dir / "a" / "summary.json"),
            summary_without_wall_time(dir / "b" / "summary.json"));
}

}  // namespace
}  // namespace ff::test

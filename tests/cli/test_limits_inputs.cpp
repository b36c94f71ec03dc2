// Limits with clear errors, through the command line: every absurd value of a scenario, a gravity
// field file or a render option ends with exit code 2, a message naming the value (FILE:LINE:COL
// for files), and no output. The parser-level details (each key, each defect of a .gfc file) are
// in test_scenario_errors and test_gravity_field; missing shaders, textures and fonts in
// test_render_errors (a missing shader is an error naming the file; a missing Earth texture falls
// back to a procedural globe and a missing font to no labels, each with a warning).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/reliability_support.hpp"

namespace ff::test {
namespace {

std::string tandem() {
  return "title = \"limits\"\n[model]\ngravity = \"j2\"\n[thrust]\nepsilon = 1e-6\nthrusters = \"all\"\n"
         "[formation]\nsatellites = 2\na_km = 7000.0\ne = 0.01\ni_deg = 30.0\n[run]\nduration_tu = 10.0\nsample_tu = "
         "0.5\n";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "no '" << from << "' in the scenario";
  else text.replace(at, from.size(), to);
  return text;
}

struct BadCase {
  std::string what, text, message;
};

// Runs each case, expecting exit 2, the message, and an output folder that was never created.
void expect_refused(const std::string& command, const std::vector<BadCase>& cases, const std::string& extra = "") {
  for (const BadCase& c : cases) {
    TempDir dir;
    write_text(dir / "s.toml", c.text);
    const auto out = dir / (command == "render" ? "out.mp4" : "out");
    const auto r =
        run_formflight(command + " '" + (dir / "s.toml").string() + "' --out '" + out.string() + "' --quiet" + extra);
    EXPECT_EQ(r.exit_code, 2) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.what << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.what;
  }
}

TEST(LimitsInputs, AbsurdScenarioValuesExitTwo) {
  const std::string s = tandem();
  expect_refused(
      "run",
      {
          {"duration NaN", replaced(s, "duration_tu = 10.0", "duration_tu = nan"),
           "s.toml:13:15: run.duration_tu: must be finite"},
          {"duration inf", replaced(s, "duration_tu = 10.0", "duration_tu = inf"), "must be finite"},
          {"duration 1e300", replaced(s, "duration_tu = 10.0", "duration_tu = 1e300"),
           "run.duration_tu: at most 1e7 tu"},
          {"duration 1e300 days", replaced(s, "duration_tu = 10.0", "duration_days = 1e300"),
           "run.duration_days: at most 1e7 tu"},
          {"duration negative", replaced(s, "duration_tu = 10.0", "duration_tu = -1"), "must be positive"},
          {"duration below one step", replaced(s, "duration_tu = 10.0", "duration_tu = 1e-300"),
           "s.toml:13:15: run.duration_tu: 1e-300 tu is shorter than the integrators' smallest step"},
          {"metres typed as km", replaced(s, "a_km = 7000.0", "a_km = 7000000"),
           "s.toml:9:8: formation.a_km: semi-major axis 7e+06 km is beyond the Moon's distance"},
          {"sample zero", replaced(s, "sample_tu = 0.5", "sample_tu = 0"), "run.sample_tu: must be positive"},
          {"sample tiny", replaced(s, "sample_tu = 0.5", "sample_tu = 1e-300"), "samples; at most 1e8"},
          {"sample NaN", replaced(s, "sample_tu = 0.5", "sample_tu = nan"), "run.sample_tu: must be finite"},
          {"satellites zero", replaced(s, "satellites = 2", "satellites = 0"),
           "formation.satellites: must be in [1, 1000]"},
          {"satellites huge", replaced(s, "satellites = 2", "satellites = 100000000"), "must be in [1, 1000]"},
          {"satellites 2^63", replaced(s, "satellites = 2", "satellites = 9223372036854775807"),
           "must be in [1, 1000]"},
          {"epsilon NaN", replaced(s, "epsilon = 1e-6", "epsilon = nan"), "thrust.epsilon: must be finite"},
          {"epsilon inf", replaced(s, "epsilon = 1e-6", "epsilon = -inf"), "thrust.epsilon: must be finite"},
          {"epsilon absurd", replaced(s, "epsilon = 1e-6", "epsilon = 1e10"),
           "thrust.epsilon: coefficient 1e+10 is outside [-10, 10]"},
          {"term absurd", replaced(s, "epsilon = 1e-6", "terms = [[1, 1e-6], [2, 1e30]]"),
           "thrust.terms[1]: coefficient"},
          {"power absurd", replaced(s, "epsilon = 1e-6", "epsilon = 1e-6\npower = 1e300"),
           "thrust.power: power n = 1e+300 is outside"},
          {"tolerance NaN", s + "[integrator]\ntolerance = nan\n", "integrator.tolerance: must be finite"},
          {"tolerance zero", s + "[integrator]\ntolerance = 0.0\n", "integrator.tolerance: must be in (0, 1e-3]"},
          {"tolerance absurd", s + "[integrator]\ntolerance = 1e300\n", "integrator.tolerance: must be in (0, 1e-3]"},
          {"tolerance negative", s + "[integrator]\ntolerance = -1e-12\n", "must be in (0, 1e-3]"},
      });
}

TEST(LimitsInputs, BrokenGravityFilesExitTwo) {
  const std::string field = read_text(std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc");
  const std::string s =
      replaced(tandem(), "gravity = \"j2\"", "gravity = \"harmonics\"\nfield = \"f.gfc\"\ndegree = 8");
  struct FieldCase {
    std::string what, gfc, message;
  };
  const std::vector<FieldCase> cases = {
      {"truncated", field.substr(0, 20000), "f.gfc:336:42: file truncated inside a coefficient line"},
      {"empty", "", "f.gfc:1:1: missing end_of_head"},
      {"malformed number", replaced(field, "-4.84165371736e-04", "-4.84.165e-04"), "f.gfc:25:19: malformed number"},
      {"huge max_degree", replaced(field, "max_degree                36", "max_degree 2000000000"),
       "f.gfc:15:12: max_degree 2000000000 out of range"},
      {"missing row", replaced(field, "gfc    7    3", "gfc    7    9"), "f.gfc"},
  };
  for (const FieldCase& c : cases) {
    TempDir dir;
    write_text(dir / "s.toml", s);
    write_text(dir / "f.gfc", c.gfc);
    const auto r =
        run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet");
    EXPECT_EQ(r.exit_code, 2) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.what << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out")) << c.what;
  }
  // A degree above the file's: the scenario's position is named.
  TempDir dir;
  write_text(dir / "s.toml", replaced(s, "degree = 8", "degree = 40"));
  write_text(dir / "f.gfc", field);
  const auto r =
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("s.toml:5:10: model.degree: 40 exceeds the field file's maximum degree 36"), std::string::npos)
      << r.err;
}

TEST(LimitsInputs, AbsurdRenderOptionsExitTwo) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {" --size 0x0", "--size 0x0: need even sides from 2 to 16384"},
      {" --size -2x4", "need even sides"},
      {" --size 3x3", "need even sides"},
      {" --size 65536x65536", "need even sides"},  // the RGBA bytes (2^34) overflow 32 bits
      {" --size 16384x16384 --frames 1", "pixels per frame exceed H.264's largest frame"},
      {" --size 64x64 --fps 0", "--fps must be 1..240"},
      {" --size 64x64 --fps 100000", "--fps must be 1..240"},
      {" --size 64x64 --frames 100000000", "the video needs 1 to 1e7 frames"},
      {" --size 64x64 --duration nan", "--duration must be positive"},
      {" --size 64x64 --duration 1e300", "--duration must be positive"},
      {" --size 64x64 --frames 2 --time-per-frame nan", "--time-per-frame must be a positive number"},
      {" --size 64x64 --frames 2 --time-per-frame -1", "--time-per-frame must be a positive number"},
      {" --size 64x64 --frames 2 --time-per-frame 1e300", "the frames span 2e+300 tu"},
      {" --size 64x64 --frames 2 --speed inf", "--speed must be a positive number"},
      {" --size 64x64 --frames 2 --crf 99", "crf 99 is outside 0..51"},
      {" --size 64x64 --frames 2 --preset bogus", "unknown x264 preset"},
  };
  for (const auto& [options, message] : cases) expect_refused("render", {{options, tandem(), message}}, options);
}

TEST(LimitsInputs, RenderOutputTypeAndOptionPairs) {
  TempDir dir;
  write_text(dir / "s.toml", tandem());
  const std::string base = "render " + quoted(dir / "s.toml") + " --size 64x64 --quiet";
  // An unknown extension would otherwise become a folder of PNG frames.
  const auto avi = run_formflight(base + " --frames 2 --out " + quoted(dir / "x.avi"));
  EXPECT_EQ(avi.exit_code, 2);
  EXPECT_NE(avi.err.find("x.avi: unknown output type '.avi'"), std::string::npos) << avi.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.avi"));
  // Two options that set the same thing.
  for (const std::string pair : {" --frames 2 --duration 1", " --frames 2 --speed 100 --time-per-frame 1"}) {
    const auto r = run_formflight(base + pair + " --out " + quoted(dir / "v.mp4"));
    EXPECT_EQ(r.exit_code, 2) << pair;
    EXPECT_NE(r.err.find("excludes"), std::string::npos) << pair << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "v.mp4"));
  }
  // ".MP4" is an MP4 in any case.
  const auto upper = run_formflight(base + " --frames 2 --out " + quoted(dir / "v.MP4"));
  EXPECT_EQ(upper.exit_code, 0) << upper.err;
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "v.MP4"));
}

TEST(LimitsInputs, EveryRenderOutputNeedsForceToBeReplaced) {
  // --out, --frames-dir and --timeseries alike: an existing output is never overwritten silently.
  TempDir dir;
  write_text(dir / "s.toml", tandem());
  write_text(dir / "old.csv", "previous\n");
  std::filesystem::create_directories(dir / "frames");
  write_text(dir / "frames" / "keep.txt", "previous\n");
  const std::string base =
      "render " + quoted(dir / "s.toml") + " --out " + quoted(dir / "v.mp4") + " --size 64x64 --frames 2 --quiet";
  const auto a = run_formflight(base + " --timeseries " + quoted(dir / "old.csv"));
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_NE(a.err.find("old.csv: output exists (use --force to overwrite)"), std::string::npos) << a.err;
  const auto b = run_formflight(base + " --frames-dir " + quoted(dir / "frames"));
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find("output exists"), std::string::npos) << b.err;
  EXPECT_EQ(read_text(dir / "old.csv"), "previous\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "v.mp4"));
  const auto forced = run_formflight(base + " --timeseries " + quoted(dir / "old.csv") + " --force");
  EXPECT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(read_text(dir / "old.csv"), "previous\n");
}

TEST(LimitsInputs, CheckRejectsAnAcceptedValue) {
  // Designed to fail: a sane scenario is not refused, so expect_refused's checks can fail.
  TempDir dir;
  write_text(dir / "s.toml", tandem());
  const auto r =
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "timeseries.csv"));
}

}  // namespace
}  // namespace ff::test

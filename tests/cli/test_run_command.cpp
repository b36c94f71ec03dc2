// `formflight run` end to end: the output contract (CSV columns, summary fields), determinism,
// exit codes, and that bad input writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/process_runner.hpp"

namespace ff::test {
namespace {

std::string scenario_text(const std::string& gravity, double duration_tu, const std::string& extra_thrust = "",
                          int satellites = 2) {
  std::ostringstream s;
  s << "title = \"test\"\n[model]\ngravity = \"" << gravity << "\"\n"
    << "[thrust]\nepsilon = 1e-6\n"
    << extra_thrust << "\n"
    << "[formation]\nsatellites = " << satellites << "\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\ni_deg = 30.0\n"
    << "[run]\nduration_tu = " << duration_tu << "\nsample_tu = 0.5\n";
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// summary.json without its one run-dependent field.
std::string without_wall_time(const std::string& json) {
  std::string out;
  for (const auto& line : lines_of(json))
    if (line.find("\"wall_seconds\"") == std::string::npos) out += line + "\n";
  return out;
}

TEST(RunCommand, WritesTheDocumentedColumnsAndFields) {
  TempDir dir;
  write_text(dir / "s.toml", scenario_text("j2", 20.0, "", 3));
  const auto r =
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto csv = lines_of(read_text(dir / "out" / "timeseries.csv"));
  ASSERT_EQ(csv.size(), 1u + 41u);  // header + t = 0, 0.5, ..., 20
  EXPECT_EQ(csv[0],
            "t_tu,theta_12_rad,etilde_12,dist_12_km,hill_x_12_km,hill_y_12_km,hill_z_12_km,"
            "theta_13_rad,etilde_13,dist_13_km,hill_x_13_km,hill_y_13_km,hill_z_13_km,"
            "a_1_km,e_1,a_2_km,e_2,a_3_km,e_3");
  EXPECT_EQ(csv[1].substr(0, 2), "0,");
  EXPECT_EQ(csv.back().substr(0, 3), "20,");
  const std::string summary = read_text(dir / "out" / "summary.json");
  for (const char* key : {"\"satellites\": 3", "\"duration_tu\": 20", "\"status\": \"ok\"", "\"force_evaluations\"",
                          "\"wall_seconds\"", "\"theta_period_tu\"", "\"theta_period_analytic_tu\"",
                          "\"theta_amplitude_rad\"", "\"etilde_mean\"", "\"etilde_min\"", "\"etilde_max\"",
                          "\"distance_min_km\"", "\"distance_max_km\"", "\"pairs\": [", "\"k\": 2", "\"k\": 3"})
    EXPECT_NE(summary.find(key), std::string::npos) << key << " missing in\n" << summary;
  // Three satellites: neither the harmonic period nor the prediction applies (null, flag, reason).
  for (const char* key : {"\"theta_period_analytic_tu\": null", "\"theta_period_analytic_valid\": false",
                          "\"theta_period_predicted_tu\": null", "\"theta_prediction_valid\": false",
                          "\"theta_prediction_reason\": \"more than two satellites", "\"theta_half_range_rad\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key << " missing in\n" << summary;
}

// A pair: the prediction sits beside the measurement; the harmonic period keeps its value.
TEST(RunCommand, SummaryCarriesThePredictionForAPair) {
  TempDir dir;
  write_text(dir / "s.toml", scenario_text("j2", 20.0));
  const auto r =
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string summary = read_text(dir / "out" / "summary.json");
  for (const char* key : {"\"theta_prediction_valid\": true", "\"theta_period_predicted_tu\": 6",
                          "\"theta_amplitude_predicted_rad\": 0.0"})
    EXPECT_NE(summary.find(key), std::string::npos) << key << " missing in\n" << summary;
  EXPECT_EQ(summary.find("\"theta_period_analytic_tu\": null"), std::string::npos) << summary;
}

TEST(RunCommand, SameInputsGiveTheSameBytes) {
  TempDir dir;
  write_text(dir / "s.toml", scenario_text("j2", 50.0));
  for (const char* out : {"a", "b"}) {
    const auto r =
        run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / out).string() + "' --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(read_text(dir / "a" / "timeseries.csv"), read_text(dir / "b" / "timeseries.csv"));
  EXPECT_EQ(without_wall_time(read_text(dir / "a" / "summary.json")),
            without_wall_time(read_text(dir / "b" / "summary.json")));
}

TEST(RunCommand, BadScenarioExitsTwoWithPositionAndWritesNothing) {
  TempDir dir;
  std::string text = scenario_text("j2", 50.0);
  text.replace(text.find("e = 0.01"), 8, "e = 1.5");
  write_text(dir / "bad.toml", text);
  const auto out = dir / "out";
  const auto r = run_formflight("run '" + (dir / "bad.toml").string() + "' --out '" + out.string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.toml:11:5: "), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

struct BadScenario {
  const char* what;
  std::string text;
  std::string position;  // "LINE:COL"
};

// Each error of the scenario contract, through the command: exit 2, FILE:LINE:COL, no output.
TEST(RunCommand, EveryKindOfBadScenarioExitsTwoAndWritesNothing) {
  const std::string good = scenario_text("j2", 50.0);
  auto with = [&good](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::vector<BadScenario> cases = {
      {"unknown key", with("i_deg = 30.0", "i_degs = 30.0"), "12:1"},
      {"wrong type", with("satellites = 2", "satellites = \"two\""), "8:14"},
      {"NaN", with("a_km = 7000.0", "a_km = nan"), "9:8"},
      {"negative duration", with("duration_tu = 50", "duration_tu = -50"), "14:15"},
      {"no satellites", with("satellites = 2", "satellites = 0"), "8:14"},
      {"below the surface", with("a_km = 7000.0", "a_km = 6000.0"), "9:8"},
      {"unknown gravity", with("gravity = \"j2\"", "gravity = \"j3\""), "3:11"},
      {"syntax", with("[run]", "[run"), "13:5"},
  };
  for (const auto& c : cases) {
    TempDir dir;
    write_text(dir / "bad.toml", c.text);
    const auto out = dir / "out";
    const auto r = run_formflight("run '" + (dir / "bad.toml").string() + "' --out '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 2) << c.what << ": " << r.err;
    EXPECT_NE(r.err.find("bad.toml:" + c.position + ": "), std::string::npos) << c.what << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.what;
  }
}

TEST(RunCommand, ExistingOutputNeedsForce) {
  TempDir dir;
  write_text(dir / "s.toml", scenario_text("point", 5.0));
  const std::string args = "run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet";
  ASSERT_EQ(run_formflight(args).exit_code, 0);
  const std::string before = read_text(dir / "out" / "timeseries.csv");
  const auto again = run_formflight(args);
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos);
  EXPECT_EQ(read_text(dir / "out" / "timeseries.csv"), before);
  EXPECT_EQ(run_formflight(args + " --force").exit_code, 0);
}

TEST(RunCommand, UnwritableOutputExitsOne) {
  TempDir dir;
  write_text(dir / "s.toml", scenario_text("point", 5.0));
  write_text(dir / "a_file", "x");
  const auto r = run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "a_file" / "out").string() +
                                "' --quiet");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot create"), std::string::npos) << r.err;
}

TEST(RunCommand, ImpactStopsWithExitThreeAndTheLastGoodState) {
  // A thrust of 0.3 g along the line between the satellites brakes the trailing one so hard
  // that it falls into the Earth within an orbit.
  TempDir dir;
  std::string text = scenario_text("point", 50.0);
  text.replace(text.find("epsilon = 1e-6"), 14, "epsilon = 0.3");
  write_text(dir / "s.toml", text);
  const auto r =
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("impact"), std::string::npos) << r.err;
  const std::string summary = read_text(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"impact\""), std::string::npos) << summary;
  const auto csv = lines_of(read_text(dir / "out" / "timeseries.csv"));
  EXPECT_GT(csv.size(), 2u);
  EXPECT_LT(csv.size(), 101u);  // stopped before the end
}

TEST(RunCommand, EscapeStopsWithExitThreeAsHyperbolic) {
  // Two satellites on opposite sides of the Earth (satellite 2 keeps the recipe's omega + 180 deg
  // but not its M - 180 deg) repel each other at 3 g along the line through the Earth: both are pushed outward and
  // leave on open orbits within 0.3 tu. Their elements stop existing; the run ends there.
  TempDir dir;
  write_text(dir / "s.toml",
             "title = \"escape\"\n[model]\ngravity = \"point\"\n[thrust]\nepsilon = 3.0\n"
             "[formation]\nsatellites = 2\na_km = 7000.0\ndelta_a_km = 0.0\ne = 0.0\ni_deg = 30.0\n"
             "[[satellite]]\nindex = 2\nmean_anomaly_deg = 0.0\n"
             "[run]\nduration_tu = 5.0\nsample_tu = 0.05\n");
  const auto r =
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("hyperbolic"), std::string::npos) << r.err;
  const std::string summary = read_text(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"hyperbolic\""), std::string::npos) << summary;
  EXPECT_EQ(summary.find("nan"), std::string::npos) << summary;  // never garbage numbers
  EXPECT_EQ(read_text(dir / "out" / "timeseries.csv").find("nan"), std::string::npos);
}

TEST(RunCommand, UsageErrorsExitTwo) {
  EXPECT_EQ(run_formflight("run").exit_code, 2);
  EXPECT_EQ(run_formflight("run x.toml --no-such-flag").exit_code, 2);
  TempDir dir;
  const auto r = run_formflight("run '" + (dir / "missing.toml").string() + "' --out '" + (dir / "o").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.toml: cannot open the scenario file: no such file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ff::test

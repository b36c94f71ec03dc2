// `formflight run` when a run ends on an event: the outputs end exactly at the event (a last row at
// its time, never a row after it or twice, no stray .partial), summary.json and the message name
// it, exit 3; a duration too short for any step is bad input; `run --check` reports convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "support/process_runner.hpp"

namespace ff::test {
namespace {

// The first case: a tandem with epsilon = 1e-2 (defaults otherwise), 500 tu.
std::string strong_thrust_tandem(const std::string& integrator_table) {
  return "title = \"strong thrust\"\n[thrust]\nepsilon = 1e-2\n" + integrator_table + "[run]\nduration_tu = 500\n";
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<double> times_of(const std::filesystem::path& csv) {
  std::vector<double> times;
  const auto lines = lines_of(read_text(csv));
  for (std::size_t i = 1; i < lines.size(); ++i) times.push_back(std::stod(lines[i].substr(0, lines[i].find(','))));
  return times;
}

// The number after `"key": ` in a JSON text (the first occurrence).
double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return NAN;
  return std::stod(json.substr(at + key.size() + 4));
}

class ImpactRun : public testing::TestWithParam<std::string> {};

// Before the change the default integrator crashed here ("samples must have increasing times",
// exit 1, an empty timeseries.csv.partial left behind).
TEST_P(ImpactRun, EndsAtTheImpactNamingTheSatellite) {
  TempDir dir;
  const std::string method = GetParam();
  write_text(dir / "s.toml", strong_thrust_tandem(method.empty() ? "" : "[integrator]\nmethod = \"" + method + "\"\n"));
  const auto r = run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 3) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "timeseries.csv.partial"));
  const std::string summary = read_text(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"impact\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"type\": \"impact\""), std::string::npos) << summary;
  const double t_event = json_number(summary, "t_tu");
  // dop853 at 1e-13 puts the impact at 4.0257735335 tu (both integrators to 1e-10 of it).
  EXPECT_NEAR(t_event, 4.0257735335, 1e-9);
  EXPECT_EQ(json_number(summary, "t_end_tu"), t_event);
  const std::vector<double> times = times_of(dir / "out" / "timeseries.csv");
  ASSERT_GE(times.size(), 2u);
  EXPECT_EQ(times.back(), t_event);  // the last row is the event's
  for (std::size_t i = 1; i < times.size(); ++i) EXPECT_LT(times[i - 1], times[i]);
  EXPECT_NE(r.err.find("impact of satellite 2"), std::string::npos) << r.err;
  // The progress line shows where the run stopped, not 100 %.
  EXPECT_NE(r.err.find("4.02577/500 tu"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("100.0%"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Integrators, ImpactRun, testing::Values("", "gauss_jackson8", "dop853"));

TEST(RunEvents, CollisionNamesBothSatellitesAndTheDistance) {
  TempDir dir;
  // The tandem comes within 84 km (docs: distance_min_km); 100 km is crossed on the way.
  write_text(dir / "s.toml",
             "title = \"near\"\n[formation]\nsatellites = 2\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\n"
             "[run]\nduration_tu = 3000\nmin_separation_km = 100\n");
  const auto r = run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 3) << r.err;
  const std::string summary = read_text(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"type\": \"collision\""), std::string::npos) << summary;
  EXPECT_NEAR(json_number(summary, "distance_km"), 100.0, 1e-6);
  EXPECT_NE(r.err.find("collision of satellites 1 and 2 (100 km apart)"), std::string::npos) << r.err;
  EXPECT_EQ(times_of(dir / "out" / "timeseries.csv").back(), json_number(summary, "t_tu"));
  // Designed to fail: switched off (0), the same run is no event.
  std::string off = read_text(dir / "s.toml");
  off.replace(off.find("min_separation_km = 100"), 23, "min_separation_km = 0");
  write_text(dir / "off.toml", off);
  const auto clear =
      run_formflight("run '" + (dir / "off.toml").string() + "' --out '" + (dir / "off").string() + "' --quiet");
  EXPECT_EQ(clear.exit_code, 0) << clear.err;
}

TEST(RunEvents, SatellitesAtOnePointCollideAtTheStart) {
  TempDir dir;
  write_text(dir / "s.toml",
             "title = \"same point\"\n[formation]\nsatellites = 2\na_km = 7000.0\n"
             "[[satellite]]\nindex = 1\nr_km = [7000.0, 0.0, 0.0]\nv_kmps = [0.0, 7.5, 0.0]\n"
             "[[satellite]]\nindex = 2\nr_km = [7000.0, 0.0, 0.0]\nv_kmps = [0.0, 7.5, 0.0]\n"
             "[run]\nduration_tu = 10\n");
  const auto r =
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  ASSERT_EQ(r.exit_code, 3) << r.err;
  const std::string summary = read_text(dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"type\": \"collision\""), std::string::npos) << summary;
  EXPECT_EQ(json_number(summary, "t_tu"), 0.0);
}

TEST(RunEvents, ADurationNoStepFitsIsBadInput) {
  TempDir dir;
  write_text(dir / "s.toml", "title = \"short\"\n[run]\nduration_tu = 1e-300\n");
  const auto r =
      run_formflight("run '" + (dir / "s.toml").string() + "' --out '" + (dir / "out").string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("s.toml:3:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("smallest step"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(RunCheck, ConvergedTandemAndALooseToleranceThatIsNot) {
  TempDir dir;
  const std::string tandem =
      "title = \"tandem\"\n[formation]\nsatellites = 2\na_km = 7000.0\ndelta_a_km = 1.0\ne = 0.01\n"
      "[run]\nduration_tu = 1500\n";
  write_text(dir / "s.toml", tandem);
  const auto r =
      run_formflight("run '" + (dir / "s.toml").string() + "' --check --out '" + (dir / "ok").string() + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("converged"), std::string::npos) << r.out;
  const std::string check = read_text(dir / "ok" / "check.json");
  EXPECT_NE(check.find("\"converged\": true"), std::string::npos) << check;
  EXPECT_NE(check.find("\"theta_period_relative\""), std::string::npos) << check;
  // Designed to fail: at the loosest tolerance the reruns move the answer beyond the bounds.
  std::string loose = tandem;
  loose.insert(loose.find("[run]"), "[integrator]\ntolerance = 1e-3\n");
  write_text(dir / "loose.toml", loose);
  const auto bad = run_formflight("run '" + (dir / "loose.toml").string() + "' --check --out '" +
                                  (dir / "loose").string() + "' --quiet");
  EXPECT_EQ(bad.exit_code, 4) << bad.out << bad.err;
  EXPECT_NE(read_text(dir / "loose" / "check.json").find("\"converged\": false"), std::string::npos);
}

}  // namespace
}  // namespace ff::test

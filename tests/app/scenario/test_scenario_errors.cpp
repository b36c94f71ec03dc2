// Every user error of a scenario file is a ScenarioError at the offending value's line:column.
// Each test marks the expected position with '@' (fails_at_marker removes it and checks the
// exact line and column) and names a fragment the message must contain.
#include <unistd.h>

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "app/scenario/scenario_sections.hpp"
#include "support/scenario_support.hpp"

namespace ff::test {
namespace {

// `body` between a title line and a valid [run] table.
std::string with_title_and_run(std::string_view body) {
  return "title = \"t\"\n" + std::string(body) + "\n[run]\nduration_tu = 100\n";
}

testing::AssertionResult body_fails(std::string_view body, std::string_view fragment) {
  return fails_at_marker(with_title_and_run(body), fragment);
}

// ---- The checking function itself must be able to fail ----

TEST(ScenarioErrorCheck, RejectsWrongPositionWrongMessageAndNoError) {
  const std::string text = with_title_and_run("[formation]\ne = 1.5");
  // The error is at line 3, column 5.
  EXPECT_TRUE(fails_at(text, 3, 5, "eccentricity"));
  EXPECT_FALSE(fails_at(text, 4, 5, "eccentricity"));                                           // wrong line
  EXPECT_FALSE(fails_at(text, 3, 4, "eccentricity"));                                           // wrong column
  EXPECT_FALSE(fails_at(text, 3, 5, "inclination"));                                            // wrong message
  EXPECT_FALSE(fails_at(with_title_and_run("[formation]\ne = 0.5"), 1, 1, ""));                 // no error at all
  EXPECT_FALSE(fails_at_marker(with_title_and_run("[formation]\ne = @1.5@"), "eccentricity"));  // two markers
  EXPECT_FALSE(fails_at_marker(with_title_and_run("[formation]\n@e = 1.5"), "eccentricity"));   // marker misplaced
}

// ---- TOML syntax and structure ----

TEST(ScenarioErrors, TomlSyntaxErrorAtToml_ppPosition) {
  EXPECT_TRUE(fails_at(lines({"title = \"t\"", "[run]", "duration_tu = "}), 3, 15, "expected value"));
  EXPECT_TRUE(fails_at(lines({"title = \"t\"", "title = \"u\""}), 2, 9, "redefine"));
}

TEST(ScenarioErrors, UnknownKeysWithSuggestionOrList) {
  EXPECT_TRUE(fails_at_marker("@titel = \"t\"\n", "did you mean 'title'?"));
  EXPECT_TRUE(body_fails("[formation]\n@a_kn = 7000", "unknown key 'a_kn' in [formation]; did you mean 'a_km'?"));
  EXPECT_TRUE(body_fails("[formation]\n@colour = 1", "valid keys: satellites, a_km, delta_a_km, e, i_deg"));
  EXPECT_TRUE(body_fails("[model]\n@gravity_model = \"j2\"", "did you mean 'gravity'?"));
  EXPECT_TRUE(body_fails("[thrust]\n@eps = 1e-6", "did you mean 'epsilon'?"));
  EXPECT_TRUE(body_fails("[integrator]\n@tol = 1e-9", "did you mean 'tolerance'?"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 1\n@r = [1, 2, 3]", "unknown key 'r' in [satellite]"));
  EXPECT_TRUE(body_fails("[model.@sub]\nx = 1", "unknown key 'sub' in [model]"));
  EXPECT_TRUE(fails_at_marker("title = \"t\"\n[run]\n@duration = 5\n", "did you mean 'duration_tu'?"));
  // Of several unknown keys the first in the file is reported (toml++ iterates alphabetically).
  EXPECT_TRUE(body_fails("[formation]\n@zeta = 1\nalpha = 2", "unknown key 'zeta'"));
}

TEST(ScenarioErrors, WrongTypes) {
  EXPECT_TRUE(body_fails("[formation]\na_km = @\"7000\"", "formation.a_km: expected a number, got a string"));
  EXPECT_TRUE(body_fails("[formation]\nsatellites = @2.0", "expected an integer, got a float"));
  EXPECT_TRUE(body_fails("[model]\nearth_rotation = @1", "expected a boolean"));
  EXPECT_TRUE(body_fails("[model]\ngravity = @2", "expected a string"));
  EXPECT_TRUE(body_fails("model = @3", "model: expected a table, got an integer"));
  EXPECT_TRUE(body_fails("satellite = @1", "expected an array"));
  EXPECT_TRUE(body_fails("satellite = [@1]", "expected a table"));
  EXPECT_TRUE(fails_at_marker("title = @5\n[run]\nduration_tu = 1\n", "title: expected a string"));
  EXPECT_TRUE(body_fails("[model]\nthird_bodies = @\"sun\"", "expected an array"));
}

TEST(ScenarioErrors, NonFiniteNumbersAnywhere) {
  EXPECT_TRUE(body_fails("[formation]\na_km = @nan", "must be finite, got nan"));
  EXPECT_TRUE(body_fails("[formation]\nraan_deg = @-inf", "must be finite, got -inf"));
  EXPECT_TRUE(body_fails("[thrust]\nepsilon = @inf", "thrust.epsilon: must be finite"));
  EXPECT_TRUE(body_fails("[thrust]\nepsilon = @nan", "must be finite"));
  EXPECT_TRUE(body_fails("[thrust]\nterms = [[1, @nan]]", "coefficient c_n: must be finite"));
  EXPECT_TRUE(body_fails("[integrator]\ntolerance = @nan", "must be finite"));
  EXPECT_TRUE(
      body_fails("[[satellite]]\nindex = 1\nr_km = [7000, @inf, 0]\nv_kmps = [0, 7.5, 0]", "r_km[1]: must be finite"));
  EXPECT_TRUE(fails_at_marker("title = \"t\"\n[run]\nduration_tu = @nan\n", "must be finite"));
  EXPECT_TRUE(fails_at_marker("title = \"t\"\n[run]\nduration_tu = 10\nsample_tu = @inf\n", "must be finite"));
}

// ---- [formation] ----

TEST(ScenarioErrors, FormationRanges) {
  EXPECT_TRUE(body_fails("[formation]\nsatellites = @0", "must be in [1, 1000], got 0"));
  EXPECT_TRUE(body_fails("[formation]\nsatellites = @-3", "got -3"));
  EXPECT_TRUE(body_fails("[formation]\ne = @1.0", "eccentricity must be in [0, 1), got 1"));
  EXPECT_TRUE(body_fails("[formation]\ne = @-0.01", "eccentricity must be in [0, 1)"));
  EXPECT_TRUE(body_fails("[formation]\ni_deg = @180.5", "inclination must be in [0, 180] deg"));
  EXPECT_TRUE(body_fails("[formation]\na_km = @6000", "semi-major axis 6000 km is not above the Earth's surface"));
  // The perigee is blamed on e when e is written, else on a_km.
  EXPECT_TRUE(body_fails("[formation]\na_km = 6500\ne = @0.05", "perigee a (1 - e) = 6175 km is below"));
  EXPECT_TRUE(body_fails("[formation]\na_km = @6400", "perigee a (1 - e) = 6336 km is below"));
  // The recipe's later satellites differ by delta_a.
  EXPECT_TRUE(body_fails("[formation]\na_km = 6500\ne = 0\ndelta_a_km = @-150", "satellite 2 gets a = 6350 km"));
  EXPECT_TRUE(
      body_fails("[formation]\nsatellites = 3\na_km = 6500\ne = 0\ndelta_a_km = @-70", "satellite 3 gets a = 6360 km"));
}

// ---- [[satellite]] ----

TEST(ScenarioErrors, SatelliteOverrides) {
  EXPECT_TRUE(body_fails("@[[satellite]]\ne = 0.02", "missing satellite.index"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = @3\ne = 0.02", "must be in [1, 2] (formation.satellites), got 3"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = @0\ne = 0.02", "got 0"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 2\ne = 0.02\n[[satellite]]\nindex = @2\ne = 0.03",
                         "satellite 2 is given twice"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = @1.0", "expected an integer"));
  EXPECT_TRUE(body_fails("@[[satellite]]\nindex = 1", "gives neither orbital elements nor r_km and v_kmps"));
  // Elements and a state exclude each other: reported at the later of the two.
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 1\ne = 0.02\nr_km = @[7000, 0, 0]\nv_kmps = [0, 7.5, 0]",
                         "satellite.e and satellite.r_km exclude each other"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 1\nv_kmps = [0, 7.5, 0]\nr_km = [7000, 0, 0]\ni_deg = @10",
                         "satellite.i_deg and satellite.r_km exclude each other"));
  EXPECT_TRUE(body_fails("@[[satellite]]\nindex = 1\nr_km = [7000, 0, 0]", "missing satellite.v_kmps"));
  EXPECT_TRUE(body_fails("@[[satellite]]\nindex = 1\nv_kmps = [0, 7.5, 0]", "missing satellite.r_km"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 1\nr_km = @[7000, 0]\nv_kmps = [0, 7.5, 0]", "expected 3 numbers"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 1\nr_km = [7000, @\"0\", 0]\nv_kmps = [0, 7.5, 0]",
                         "satellite.r_km[1]: expected a number"));
  EXPECT_TRUE(
      body_fails("[[satellite]]\nindex = 1\nr_km = @[6000, 0, 0]\nv_kmps = [0, 8, 0]", "|r| = 6000 km is not above"));
  // Escape speed at 7000 km is 10.67 km/s.
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 1\nr_km = [7000, 0, 0]\nv_kmps = @[0, 11, 0]", "not a bound orbit"));
  // 7000 km with 6 km/s is an apogee state with a perigee far inside the Earth.
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 1\nr_km = [7000, 0, 0]\nv_kmps = @[0, 6, 0]", "perigee"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 2\ne = @1.2", "eccentricity must be in [0, 1)"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 2\na_km = @6300", "semi-major axis 6300 km is not above"));
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 2\ni_deg = @-1", "inclination"));
  // Satellite 2 inherits a = 7001 km from the recipe; e = 0.1 brings its perigee to 6301 km.
  EXPECT_TRUE(body_fails("[[satellite]]\nindex = 2\ne = @0.1", "perigee a (1 - e) = 6300.9 km"));
}

// ---- [model] ----

TEST(ScenarioErrors, ModelKindsBodiesAndField) {
  EXPECT_TRUE(body_fails("[model]\ngravity = @\"egm\"",
                         "unknown gravity model \"egm\"; valid: \"point\", \"j2\", \"harmonics\""));
  EXPECT_TRUE(
      body_fails("[model]\nthird_bodies = [\"sun\", @\"mars\"]", "unknown body \"mars\"; valid: \"sun\", \"moon\""));
  EXPECT_TRUE(body_fails("[model]\nthird_bodies = [\"sun\", \"moon\", @\"sun\"]", "\"sun\" is listed twice"));
  EXPECT_TRUE(body_fails("[model]\nthird_bodies = [@1]", "third_bodies[0]: expected a string"));
  // A field named with J2 or the point mass is checked like one for harmonics.
  EXPECT_TRUE(body_fails("[model]\ngravity = \"j2\"\ndegree = @1", "model.degree: must be at least 2"));
  EXPECT_TRUE(body_fails("[model]\ngravity = \"point\"\nfield = @\"nosuch\"", "gravity field file not found"));
  EXPECT_TRUE(body_fails("[model]\ngravity = \"harmonics\"\nfield = @\"nosuch\"", "gravity field file not found"));
  EXPECT_TRUE(body_fails("[model]\ngravity = \"harmonics\"\nfield = @\"missing/x.gfc\"", "missing/x.gfc"));
  EXPECT_TRUE(body_fails("[model]\ngravity = \"harmonics\"\nfield = @\"\"", "must name a gravity field"));
  EXPECT_TRUE(body_fails("[model]\ngravity = \"harmonics\"\ndegree = @1", "must be at least 2"));
  EXPECT_TRUE(body_fails("[model]\ngravity = \"harmonics\"\ndegree = @-1", "must be in [0, 100000]"));
  EXPECT_TRUE(body_fails("[model]\ngravity = \"harmonics\"\ndegree = 10\norder = @11", "order 11 exceeds degree 10"));
  // order defaults to the degree, so degree alone never trips it.
  EXPECT_NO_THROW(parse(with_title_and_run("[model]\ngravity = \"harmonics\"\ndegree = 10")));
}

TEST(ScenarioErrors, DefaultFieldMissingIsReportedAtGravity) {
  // An asset folder without gravity/egm96_to36.gfc.
  const std::string text = with_title_and_run("[model]\ngravity = \"harmonics\"");
  try {
    parse_scenario(text, kSourceName, scratch().base_dir, scratch().root / "empty_assets");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.column(), 11);
    EXPECT_NE(e.message().find("(the default field; set model.field)"), std::string::npos) << e.what();
  }
}

// The hook for the field file's own degree (fed by sim/gravity_field once it reads .gfc headers).
TEST(ScenarioErrors, DegreeAboveTheFieldFilesDegreeViaHook) {
  const toml::table table = toml::parse("degree = 40\norder = 40\n");
  const scenario_toml::Source source(kSourceName);
  const scenario_toml::TableReader model(source, table, "model", {}, {"degree", "order"});
  try {
    scenario_toml::check_degree_and_order(model, 40, 40, 36);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 10);
    EXPECT_NE(e.message().find("40 exceeds the field file's maximum degree 36"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(scenario_toml::check_degree_and_order(model, 36, 36, 36));
  EXPECT_NO_THROW(scenario_toml::check_degree_and_order(model, 40, 40, std::nullopt));
}

TEST(ScenarioErrors, Epoch) {
  EXPECT_TRUE(
      body_fails("[model]\nepoch = @\"2015-01-01 00:00:00\"", "expected YYYY-MM-DD or YYYY-MM-DDThh:mm:ss[.fff] (TT)"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @\"2015-01-01T00:00:00.\"", "expected YYYY-MM-DD"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @\"2015-01-01T00:00:00Z\"", "a trailing 'Z' marks UTC, but epochs are TT"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @\"2015-13-01T00:00:00\"", "month 13 is out of range 01..12"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @\"2015-02-29T00:00:00\"", "day 29 does not exist in 2015-02"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @\"2015-01-00T00:00:00\"", "day 00 does not exist"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @\"2015-01-01T24:00:00\"", "hour 24 is out of range 00..23"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @\"2015-01-01T00:60:00\"", "minute 60 is out of range 00..59"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @\"2015-01-01T00:00:60\"", "TT has no leap seconds"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @\"1850-01-01T00:00:00\"", "year 1850 is outside 1900..2100"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @2015-01-01T00:00:00Z", "TT has no time-zone offset"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @2015-01-01", "expected a date-time string"));
  EXPECT_TRUE(body_fails("[model]\nepoch = @2015", "expected a date-time string"));
}

// ---- [thrust] ----

TEST(ScenarioErrors, ThrustLaw) {
  EXPECT_TRUE(
      body_fails("[thrust]\nepsilon = 1e-6\nepsilon_mps2 = @1e-5", "thrust.epsilon and thrust.epsilon_mps2 exclude"));
  EXPECT_TRUE(body_fails("[thrust]\nepsilon_mps2 = 1e-5\nepsilon = @1e-6", "exclude each other"));
  EXPECT_TRUE(body_fails("[thrust]\nterms = [[1, 1e-6]]\npower = @2", "thrust.power and thrust.terms exclude"));
  EXPECT_TRUE(body_fails("[thrust]\nepsilon = 1e-6\nterms = @[[1, 1e-6]]", "thrust.epsilon and thrust.terms exclude"));
  EXPECT_TRUE(body_fails("[thrust]\nepsilon_mps2 = 1e-5\nterms = @[[1, 1e-6]]", "exclude"));
  EXPECT_TRUE(body_fails("[thrust]\npower = @0", "must not be 0"));
  EXPECT_TRUE(
      body_fails("[thrust]\nepsilon_mps2 = 1e-5\npower = @2", "epsilon_mps2 is an acceleration and needs power = 1"));
  EXPECT_TRUE(body_fails("[thrust]\nterms = [[1, 1e-6], [@0, 1e-6]]", "thrust.terms[1]: power n = 0"));
  EXPECT_TRUE(body_fails("[thrust]\nterms = [[1, 1e-6], [@1, 2e-6]]", "power n = 1 is given twice"));
  EXPECT_TRUE(body_fails("[thrust]\nterms = [@[1, 1e-6, 3]]", "expected [n, c_n], got 3 values"));
  EXPECT_TRUE(body_fails("[thrust]\nterms = [@1]", "thrust.terms[0]: expected an array"));
  EXPECT_TRUE(body_fails("[thrust]\nterms = @1", "expected an array"));
}

TEST(ScenarioErrors, ThrustersCouplingNoiseSeed) {
  EXPECT_TRUE(
      body_fails("[thrust]\nthrusters = [@3]", "satellite index must be in [1, 2] (formation.satellites), got 3"));
  EXPECT_TRUE(body_fails("[thrust]\nthrusters = [@0]", "got 0"));
  EXPECT_TRUE(body_fails("[thrust]\nthrusters = [2, @2]", "satellite 2 is listed twice"));
  EXPECT_TRUE(body_fails("[thrust]\nthrusters = [@1.0]", "thrust.thrusters[0]: expected an integer"));
  EXPECT_TRUE(body_fails("[thrust]\nthrusters = @\"some\"", "expected \"all\" or a list"));
  EXPECT_TRUE(body_fails("[thrust]\nthrusters = @2", "expected \"all\" or a list of 1-based satellite indices"));
  // The index range follows formation.satellites.
  EXPECT_TRUE(body_fails("[formation]\nsatellites = 3\n[thrust]\nthrusters = [3, @4]", "must be in [1, 3]"));
  EXPECT_TRUE(body_fails("[thrust]\ncoupling = @\"nearest\"",
                         "unknown coupling \"nearest\"; valid: \"mean_direction\", \"pairwise\""));
  EXPECT_TRUE(body_fails("[thrust]\ndirection_noise = @1.0", "must be a fraction in [0, 1), got 1"));
  EXPECT_TRUE(body_fails("[thrust]\ndirection_noise = @-0.1", "must be a fraction in [0, 1)"));
  EXPECT_TRUE(body_fails("[thrust]\nseed = @-1", "must be a non-negative integer"));
  EXPECT_TRUE(body_fails("[thrust]\nseed = @1.5", "expected an integer"));
}

// ---- [integrator] and [run] ----

TEST(ScenarioErrors, Integrator) {
  EXPECT_TRUE(body_fails("[integrator]\nmethod = @\"rk4\"", "unknown integrator \"rk4\"; valid: "));
  EXPECT_TRUE(body_fails("[integrator]\ntolerance = @0", "must be in (0, 1e-3], got 0"));
  EXPECT_TRUE(body_fails("[integrator]\ntolerance = @-1e-12", "must be in (0, 1e-3]"));
  EXPECT_TRUE(body_fails("[integrator]\ntolerance = @0.01", "got 0.01"));
  EXPECT_NO_THROW(parse(with_title_and_run("[integrator]\ntolerance = 1e-3")));
}

TEST(ScenarioErrors, RunDurationAndSampling) {
  const std::string t = "title = \"t\"\n";
  EXPECT_TRUE(fails_at_marker(t + "[run]\nduration_tu = @0\n", "run.duration_tu: must be positive, got 0"));
  EXPECT_TRUE(fails_at_marker(t + "[run]\nduration_tu = @-5\n", "must be positive"));
  EXPECT_TRUE(fails_at_marker(t + "[run]\nduration_days = @-2\n", "run.duration_days: must be positive, got -2"));
  EXPECT_TRUE(fails_at_marker(t + "[run]\nduration_tu = 10\nduration_days = @1\n", "exclude each other"));
  EXPECT_TRUE(fails_at_marker(t + "[run]\nduration_tu = 10\nsample_tu = @0\n", "run.sample_tu: must be positive"));
  EXPECT_TRUE(fails_at_marker(t + "[run]\nduration_tu = 10\nsample_tu = @-0.5\n", "must be positive"));
  EXPECT_TRUE(
      fails_at_marker(t + "[run]\nduration_tu = 10\nsample_tu = @11\n", "11 tu exceeds the run's duration 10 tu"));
  EXPECT_NO_THROW(parse(t + "[run]\nduration_tu = 10\nsample_tu = 10\n"));
}

TEST(ScenarioErrors, MissingRequiredKeys) {
  // A missing key is reported at its table's header, or at 1:1 for the top level.
  EXPECT_TRUE(fails_at("[run]\nduration_tu = 1\n", 1, 1, "missing required key 'title'"));
  EXPECT_TRUE(fails_at_marker("title = @\"\"\n[run]\nduration_tu = 1\n", "title: must not be empty"));
  EXPECT_TRUE(fails_at("title = \"t\"\n[formation]\ne = 0.01\n", 1, 1, "missing [run] table"));
  EXPECT_TRUE(
      fails_at_marker("title = \"t\"\n\n@[run]\nsample_tu = 0.5\n", "[run]: missing required key run.duration_tu"));
  EXPECT_TRUE(fails_at_marker("title = \"t\"\nrun = @{ sample_tu = 0.5 }\n", "missing required key run.duration_tu"));
}

TEST(ScenarioErrors, UnreadableFile) {
  const auto missing = scratch().root / "no_such.toml";
  try {
    load_scenario(missing, scratch().asset_dir);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), missing.string() + ": cannot open the scenario file: no such file");
  }
  // A folder is not a scenario file either, and the message says why.
  try {
    load_scenario(scratch().base_dir, scratch().asset_dir);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              scratch().base_dir.string() + ": cannot open the scenario file: it is a directory");
  }
  // No permission (root reads any file, so this part needs an ordinary user).
  const auto locked = scratch().root / "locked.toml";
  std::ofstream(locked) << "title = \"t\"\n[run]\nduration_tu = 1\n";
  std::filesystem::permissions(locked, std::filesystem::perms::none);
  if (geteuid() != 0) {
    try {
      load_scenario(locked, scratch().asset_dir);
      FAIL() << "no error";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(std::string(e.what()), locked.string() + ": cannot open the scenario file: permission denied");
    }
  }
}

TEST(ScenarioErrors, ErrorsInLoadedFilesNameTheFile) {
  const auto file = scratch().base_dir / "broken.toml";
  std::ofstream(file) << "title = \"t\"\n[formation]\ne = 2\n[run]\nduration_tu = 1\n";
  try {
    load_scenario(file, scratch().asset_dir);
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ":3:5: formation.e: eccentricity", 0), 0u) << e.what();
  }
}

// docs/SCENARIOS.md: its first example parses, so does its [[satellite]] example (for three
// satellites), and the
// three errors it shows are reported exactly as printed there.
std::vector<std::string> toml_blocks_of_the_docs() {
  std::ifstream in(std::filesystem::path(FORMFLIGHT_ASSET_DIR).parent_path() / "docs" / "SCENARIOS.md");
  std::vector<std::string> blocks;
  std::string line, block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside && line == "```toml") {
      inside = true;
      block.clear();
    } else if (inside && line == "```") {
      inside = false;
      blocks.push_back(block);
    } else if (inside) {
      block += line + "\n";
    }
  }
  return blocks;
}

std::string replaced(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(ScenarioErrors, DocumentedExamplesHold) {
  const std::vector<std::string> blocks = toml_blocks_of_the_docs();
  ASSERT_EQ(blocks.size(), 3u);
  const std::string& example = blocks[0];
  EXPECT_NO_THROW(parse(example));
  // The [[schedule]] example, in a run long enough for it.
  EXPECT_EQ(parse(example.substr(0, example.find("[model]")) +
                  "[formation]\nsatellites = 3\n[run]\nduration_tu = 6000\n" + blocks[2])
                .schedule.size(),
            1u);
  EXPECT_EQ(parse(example.substr(0, example.find("[model]")) + "[formation]\nsatellites = 3\n[run]\nduration_tu = 1\n" +
                  blocks[1])
                .overrides.size(),
            2u);
  EXPECT_TRUE(
      fails_at(replaced(example, "a_km", "a_kn"), 11, 1, "unknown key 'a_kn' in [formation]; did you mean 'a_km'?"));
  EXPECT_TRUE(fails_at(replaced(example, "e = 0.01", "e = 1.2"), 13, 5,
                       "formation.e: eccentricity must be in [0, 1), got 1.2"));
  EXPECT_TRUE(fails_at(replaced(example, "duration_tu = 3000.0", ""), 16, 1,
                       "[run]: missing required key run.duration_tu (or run.duration_days)"));
}

}  // namespace
}  // namespace ff::test

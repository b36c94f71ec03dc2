// Scenario inputs that parse but cannot describe a run of this program (an orbit beyond the
// Moon, a run leaving the ephemerides' dates, a run shorter than one step), and the reporting
// of every error of a file at once, in file order (docs/SCENARIOS.md, "Errors").
#include <string>
#include <vector>

#include "sim/ephemeris/ephemeris.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "support/scenario_support.hpp"

namespace ff::test {
namespace {

std::string with_title_and_run(std::string_view body, std::string_view run = "duration_tu = 100") {
  return "title = \"t\"\n" + std::string(body) + "\n[run]\n" + std::string(run) + "\n";
}

// Every error of parsing `text`, as "LINE:COL: message".
std::vector<std::string> all_errors(std::string_view text) {
  try {
    parse(text);
  } catch (const ScenarioError& e) {
    std::vector<std::string> out;
    for (const LocatedError& x : e.errors())
      out.push_back(std::to_string(x.line) + ":" + std::to_string(x.column) + ": " + x.message);
    return out;
  }
  return {};
}

TEST(ScenarioPlausibility, SemiMajorAxisBeyondTheMoonIsRefused) {
  // Metres typed as kilometres.
  EXPECT_TRUE(fails_at_marker(with_title_and_run("[formation]\na_km = @7000000"), "beyond the Moon's distance"));
  EXPECT_TRUE(fails_at_marker(with_title_and_run("[formation]\ndelta_a_km = @400000"), "beyond the Moon's distance"));
  EXPECT_TRUE(fails_at_marker(with_title_and_run("[[satellite]]\nindex = 2\na_km = @5e5"), "beyond the Moon"));
  // A state vector just below escape speed at 7000 km has a huge a.
  EXPECT_TRUE(fails_at_marker(
      with_title_and_run("[[satellite]]\nindex = 1\nr_km = [7000, 0, 0]\nv_kmps = @[0, 10.67, 0]"), "beyond the Moon"));
  // The designed-to-pass side: a geostationary orbit and the Moon's distance itself are accepted.
  EXPECT_NO_THROW(parse(with_title_and_run("[formation]\na_km = 42164\ne = 0")));
  EXPECT_NO_THROW(parse(with_title_and_run("[formation]\na_km = 384400\ndelta_a_km = 0")));
}

TEST(ScenarioPlausibility, RunsWithSunOrMoonMustEndWithinTheEphemerides) {
  const std::string model = "[model]\nthird_bodies = [\"sun\"]\nepoch = \"2100-06-01T00:00:00\"";
  // Ten years from mid-2100 leave the ephemerides (2100-12-31).
  EXPECT_TRUE(
      fails_at_marker(with_title_and_run(model, "duration_days = @3652.5"), "outside 1900-01-01 to 2100-12-31"));
  EXPECT_TRUE(fails_at_marker(with_title_and_run(model, "duration_tu = @1e5"), "range of the Sun and Moon"));
  // 200 days stay inside; without third bodies the end date does not matter.
  EXPECT_NO_THROW(parse(with_title_and_run(model, "duration_days = 200")));
  EXPECT_NO_THROW(parse(with_title_and_run("[model]\nepoch = \"2100-06-01T00:00:00\"", "duration_days = 3652.5")));
  // The range is the one sim/ephemeris/ephemeris.hpp states.
  EXPECT_TRUE(within_ephemeris_range(parse_epoch("2100-12-31T23:59:59")));
  EXPECT_FALSE(within_ephemeris_range(parse_epoch("2101-01-01")));
  EXPECT_TRUE(within_ephemeris_range(parse_epoch("1900-01-01")));
  EXPECT_FALSE(within_ephemeris_range(parse_epoch("1899-12-31T23:59:59")));
}

TEST(ScenarioPlausibility, ADurationShorterThanOneStepIsAnInputError) {
  EXPECT_TRUE(fails_at_marker(with_title_and_run("", "duration_tu = @1e-300"), "no step fits"));
  EXPECT_TRUE(fails_at_marker(with_title_and_run("", "duration_days = @1e-15"), "1e-15 days is shorter"));
  EXPECT_NO_THROW(parse(with_title_and_run("", "duration_tu = 1e-6")));
}

TEST(ScenarioPlausibility, DurationMessagesKeepTheUnitWritten) {
  // The value is quoted in days when written in days (not a days value labelled tu).
  EXPECT_TRUE(fails_at_marker(with_title_and_run("", "duration_days = @1e6"), "got 1000000 days"));
  EXPECT_TRUE(fails_at_marker(with_title_and_run("", "duration_tu = @2e7"), "got 20000000 tu"));
}

// A J2 or point-mass scenario may name a field, so that a replay or the overlay can switch to
// harmonics; the run itself keeps its gravity.
TEST(ScenarioModelField, AFieldMayBeNamedWithAnyGravity) {
  for (const char* gravity : {"point", "j2"}) {
    const Scenario s = parse(
        with_title_and_run("[model]\ngravity = \"" + std::string(gravity) + "\"\nfield = \"egm96_to36\"\ndegree = 8"));
    EXPECT_EQ(s.gravity.kind, std::string(gravity) == "j2" ? GravityKind::j2 : GravityKind::point);
    EXPECT_NE(s.gravity.field_path.find("egm96_to36.gfc"), std::string::npos);
    EXPECT_EQ(s.gravity.degree, 8);
  }
  // Without a field named, a J2 scenario has none (the overlay greys harmonics out).
  EXPECT_TRUE(parse(with_title_and_run("[model]\ngravity = \"j2\"")).gravity.field_path.empty());
}

TEST(ScenarioAllErrors, EveryMistakeOfTheFileInFileOrder) {
  const std::string text = lines({
      "title = \"t\"",          // 1
      "[model]",                // 2
      "gravity = \"j3\"",       // 3
      "[formation]",            // 4
      "e = 1.5",                // 5
      "i_deg = 200",            // 6
      "a_kn = 7000",            // 7
      "[thrust]",               // 8
      "direction_noise = 2",    // 9
      "seed = -1",              // 10
      "[integrator]",           // 11
      "tolerance = \"tight\"",  // 12
      "[run]",                  // 13
      "duration_tu = -5",       // 14
  });
  const std::vector<std::string> expected = {
      "3:11: model.gravity: unknown gravity model \"j3\"; valid: \"point\", \"j2\", \"harmonics\"",
      "5:5: formation.e: eccentricity must be in [0, 1), got 1.5",
      "6:9: formation.i_deg: inclination must be in [0, 180] deg, got 200",
      "7:1: unknown key 'a_kn' in [formation]; did you mean 'a_km'?",
      "9:19: thrust.direction_noise: must be a fraction in [0, 1), got 2",
      "10:8: thrust.seed: must be a non-negative integer, got -1",
      "12:13: integrator.tolerance: expected a number, got a string",
      "14:15: run.duration_tu: must be positive, got -5 tu",
  };
  EXPECT_EQ(all_errors(text), expected);
  // what() lists them one per line, each with the file name.
  try {
    parse(text);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("test.toml:3:11: model.gravity", 0), 0u);
    EXPECT_NE(std::string(e.what()).find("\ntest.toml:14:15: run.duration_tu"), std::string::npos);
  }
}

TEST(ScenarioAllErrors, AValueReportedOnceGivesNoFollowOnErrors) {
  // A wrong type is not also a "missing key"; a bad satellites count does not invent more.
  EXPECT_EQ(all_errors("title = \"t\"\n[run]\nduration_tu = \"long\"\n"),
            std::vector<std::string>{"3:15: run.duration_tu: expected a number, got a string"});
  EXPECT_EQ(all_errors(with_title_and_run("[formation]\na_km = \"far\"")),
            std::vector<std::string>{"3:8: formation.a_km: expected a number, got a string"});
}

TEST(ScenarioAllErrors, AtMostTwentyAreListedAndTheRestCounted) {
  std::string body = "[formation]\n";
  for (int k = 0; k < 25; ++k) body += "unknown_" + std::to_string(k) + " = 1\n";
  try {
    parse(with_title_and_run(body));
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.errors().size(), SourceErrorList::kMaxReported);
    EXPECT_NE(std::string(e.what()).find("test.toml: 5 more errors not shown"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 3);  // the first in the file
  }
}

}  // namespace
}  // namespace ff::test

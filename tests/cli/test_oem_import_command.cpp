// `formflight run` with trajectory files: a [[satellite]] started from an OEM (errors inside the
// OEM give exit 2 with the OEM's FILE:LINE:COL and the scenario key, and nothing is written),
// --oem/--czml/--keep-trajectory outputs, `formflight export`, and same inputs giving the same bytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/process_runner.hpp"

namespace ff::test {
namespace {

const std::string kRun = R"(title = "source"
[model]
gravity = "j2"
epoch = "2015-01-01T00:00:00"
[thrust]
epsilon = 1e-6
[formation]
satellites = 2
a_km = 7000.0
delta_a_km = 1.0
e = 0.01
i_deg = 30.0
[run]
duration_tu = 20
sample_tu = 0.5
)";

std::string importing(const std::string& oem, const std::string& object, const std::string& epoch) {
  return "title = \"imported\"\n[model]\ngravity = \"j2\"\nepoch = \"" + epoch +
         "\"\n[formation]\nsatellites = 2\na_km = 7000.0\n[[satellite]]\nindex = 2\noem = \"" + oem +
         "\"\noem_object = \"" + object + "\"\n[run]\nduration_tu = 2\nsample_tu = 0.5\n";
}

TEST(OemImportCommand, RunWritesTrajectoryFilesDeterministicallyAndImportsThem) {
  TempDir dir;
  write_text(dir / "run.toml", kRun);
  const std::string common = "run '" + (dir / "run.toml").string() + "' --quiet --keep-trajectory --oem ";
  ASSERT_EQ(run_formflight(common + "'" + (dir / "a.oem").string() + "' --czml '" + (dir / "a.czml").string() +
                           "' --out '" + (dir / "a").string() + "'")
                .exit_code,
            0);
  ASSERT_EQ(run_formflight(common + "'" + (dir / "b.oem").string() + "' --czml '" + (dir / "b.czml").string() +
                           "' --out '" + (dir / "b").string() + "'")
                .exit_code,
            0);
  EXPECT_EQ(read_text(dir / "a.oem"), read_text(dir / "b.oem"));
  EXPECT_EQ(read_text(dir / "a.czml"), read_text(dir / "b.czml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "a" / "trajectory.oem"));
  // Export from the kept trajectory, then start satellite 2 from SAT1 at a later epoch.
  const ProcessResult exported =
      run_formflight("export '" + (dir / "a").string() + "' --oem '" + (dir / "e.oem").string() + "' --oem-frame ITRF");
  ASSERT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_NE(read_text(dir / "e.oem").find("REF_FRAME = ITRF2000"), std::string::npos);
  write_text(dir / "import.toml", importing("e.oem", "SAT1", "2015-01-01T01:00:00"));
  const ProcessResult imported =
      run_formflight("run '" + (dir / "import.toml").string() + "' --quiet --out '" + (dir / "i").string() + "'");
  EXPECT_EQ(imported.exit_code, 0) << imported.err;
}

TEST(OemImportCommand, BadOemInputsExitTwoWithThePositionAndWriteNothing) {
  TempDir dir;
  write_text(dir / "run.toml", kRun);
  ASSERT_EQ(run_formflight("run '" + (dir / "run.toml").string() + "' --quiet --oem '" + (dir / "good.oem").string() +
                           "' --out '" + (dir / "src").string() + "'")
                .exit_code,
            0);
  std::string good = read_text(dir / "good.oem");
  std::string bad_frame = good;
  bad_frame.replace(bad_frame.find("REF_FRAME = GCRF"), 16, "REF_FRAME = TOD");
  write_text(dir / "frame.oem", bad_frame);
  struct Case {
    std::string oem, object, epoch, expected;
  };
  const std::vector<Case> cases = {
      {"frame.oem", "SAT1", "2015-01-01T00:01:00", "frame.oem:"},
      {"good.oem", "SAT9", "2015-01-01T00:01:00", "no segment has OBJECT_NAME SAT9"},
      {"good.oem", "SAT1", "2015-02-01T00:00:00", "is outside the samples of SAT1"},
      {"missing.oem", "SAT1", "2015-01-01T00:01:00", "cannot open the OEM file"},
  };
  for (const Case& c : cases) {
    write_text(dir / "import.toml", importing(c.oem, c.object, c.epoch));
    const auto out = dir / "out";
    const ProcessResult r = run_formflight("run '" + (dir / "import.toml").string() + "' --quiet --out '" +
                                           out.string() + "' --oem '" + (dir / "never.oem").string() + "'");
    EXPECT_EQ(r.exit_code, 2) << c.expected;
    // The scenario key (line 10: oem = ...) and the OEM's own message.
    EXPECT_NE(r.err.find("import.toml:10:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out / "timeseries.csv"));
    EXPECT_FALSE(std::filesystem::exists(dir / "never.oem"));
  }
  // export without a kept trajectory, and bad option values.
  EXPECT_EQ(
      run_formflight("export '" + (dir / "src").string() + "' --oem '" + (dir / "x.oem").string() + "'").exit_code, 2);
  EXPECT_EQ(run_formflight("run '" + (dir / "run.toml").string() + "' --out '" + (dir / "y").string() +
                           "' --oem x.oem --oem-frame TOD")
                .exit_code,
            2);
  EXPECT_EQ(run_formflight("run '" + (dir / "run.toml").string() + "' --out '" + (dir / "y").string() + "' --oem '" +
                           (dir / "no" / "such" / "x.oem").string() + "'")
                .exit_code,
            2);
  EXPECT_FALSE(std::filesystem::exists(dir / "y" / "timeseries.csv"));
}

}  // namespace
}  // namespace ff::test

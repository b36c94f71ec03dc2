// The trajectory files a run makes as it goes (TrajectoryRecorder: OEM lines formatted on a worker
// and spilled, the CZML made at the end) against those made from the whole trajectory at once
// (write_trajectory_files, which `formflight export` uses): the same bytes, for every frame and
// version, for an OEM kept and one asked for in the same frame, and over several batches with a
// last partial one. Without finish nothing is written; a failed OEM leaves no CZML and no spill.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "app/io/io_error.hpp"
#include "app/run/trajectory_output.hpp"
#include "app/run/trajectory_recorder.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/units.hpp"
#include "support/integrator_test_support.hpp"
#include "support/temp_files.hpp"

namespace ff {
namespace {

const std::vector<std::string> kComments = {"title: recorder test", "model: two-body", "thrust law: none"};

// Two satellites on Kepler orbits near 7000 km sampled every 0.5 tu, with each state given twice
// (a run hands over an event's state and then the sample at the same time): 6001 samples, two full
// batches of the worker and a partial one.
std::vector<FormationState> kepler_states(std::size_t samples) {
  const double a = units::km_to_re(7000.0);
  const KeplerElements first{a, 0.01, 30.0 * units::deg, 0.0, 0.0, 0.0};
  const KeplerElements second{a + units::km_to_re(1.0), 0.01, 30.0 * units::deg, 0.0, units::pi, -units::pi};
  std::vector<FormationState> states;
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = 0.5 * static_cast<double>(i);
    const CartesianState s1 = test::kepler_after(first, t), s2 = test::kepler_after(second, t);
    states.push_back(FormationState{t, {s1.r, s2.r}, {s1.v, s2.v}});
    states.push_back(states.back());
  }
  return states;
}

Epoch scenario_epoch() { return parse_epoch("2020-03-01T06:00:00"); }

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

void expect_same_files(const TrajectoryOutputOptions& asked, const std::vector<FormationState>& states) {
  test::TempDir whole_dir, recorded_dir;
  const auto in = [](const test::TempDir& dir, TrajectoryOutputOptions o) {
    if (!o.oem_path.empty()) o.oem_path = (dir / "run.oem").string();
    if (!o.czml_path.empty()) o.czml_path = (dir / "run.czml").string();
    return o;
  };
  Trajectory whole;
  whole.epoch = scenario_epoch();
  for (const FormationState& s : states) whole.add(s);
  write_trajectory_files(whole, in(whole_dir, asked), kComments, "recorder test", whole_dir.path());

  TrajectoryRecorder recorder(in(recorded_dir, asked), scenario_epoch(), 100, recorded_dir.path());
  for (const FormationState& s : states) recorder.add(s);
  const auto written = recorder.finish(kComments, "recorder test");

  ASSERT_EQ(files_in(recorded_dir.path()), files_in(whole_dir.path()));
  EXPECT_EQ(written.size(), files_in(whole_dir.path()).size());
  for (const std::string& name : files_in(whole_dir.path())) {
    EXPECT_EQ(test::read_text(recorded_dir / name), test::read_text(whole_dir / name)) << name;
  }
}

TEST(TrajectoryRecorder, WritesTheBytesOfTheWholeTrajectoryWriter) {
  const auto states = kepler_states(6001);
  TrajectoryOutputOptions o;
  o.keep = true;
  o.oem_path = "run.oem";
  o.oem_frame = "ITRF";
  o.oem_version = "1.0";
  o.czml_path = "run.czml";
  expect_same_files(o, states);
}

TEST(TrajectoryRecorder, AKeptAndAnAskedOemInOneFrameShareTheirLines) {
  const auto states = kepler_states(3000);
  TrajectoryOutputOptions o;
  o.keep = true;
  o.oem_path = "run.oem";
  o.oem_frame = "GCRF";
  expect_same_files(o, states);
  o.keep = false;
  o.oem_frame = "EME2000";
  expect_same_files(o, states);
}

TEST(TrajectoryRecorder, AShortRunInOneBatch) {
  TrajectoryOutputOptions o;
  o.oem_path = "run.oem";
  o.czml_path = "run.czml";
  expect_same_files(o, kepler_states(3));
}

TEST(TrajectoryRecorder, WithoutFinishNothingIsWritten) {
  test::TempDir dir;
  TrajectoryOutputOptions o;
  o.keep = true;
  o.oem_path = (dir / "run.oem").string();
  o.czml_path = (dir / "run.czml").string();
  {
    TrajectoryRecorder recorder(o, scenario_epoch(), 100, dir.path());
    for (const FormationState& s : kepler_states(6001)) recorder.add(s);
  }
  EXPECT_TRUE(files_in(dir.path()).empty());
}

TEST(TrajectoryRecorder, AFailedOemLeavesNoCzmlAndNoSpill) {
  test::TempDir dir;
  TrajectoryOutputOptions o;
  o.oem_path = (dir / "missing" / "run.oem").string();  // a folder that does not exist
  o.czml_path = (dir / "run.czml").string();
  TrajectoryRecorder recorder(o, scenario_epoch(), 100, dir.path());
  for (const FormationState& s : kepler_states(6001)) recorder.add(s);
  EXPECT_THROW(recorder.finish(kComments, "recorder test"), IoError);
  EXPECT_TRUE(files_in(dir.path()).empty());
}

TEST(TrajectoryRecorder, NoSamplesIsAnError) {
  test::TempDir dir;
  TrajectoryOutputOptions o;
  o.oem_path = (dir / "run.oem").string();
  TrajectoryRecorder recorder(o, scenario_epoch(), 100, dir.path());
  EXPECT_THROW(recorder.finish(kComments, "recorder test"), std::invalid_argument);
  EXPECT_TRUE(files_in(dir.path()).empty());
}

}  // namespace
}  // namespace ff

// The replay timeline: frame times under time-scale changes and pauses, @t rounded up to a
// frame, ramps one set per frame, the checks that need the scenario, and the frame gate of the
// snapshot producer that makes overlay changes land at the next frame whatever the timing.
#include <gtest/gtest.h>

#include <cmath>

#include "app/frames/snapshot_producer.hpp"
#include "app/io/state_hash.hpp"
#include "app/replay/replay_parameters.hpp"
#include "sim/units.hpp"
#include "support/replay_support.hpp"

namespace ff::test {
namespace {

using Kind = ReplayStatement::Kind;

std::string error_of(const std::string& text) {
  try {
    timeline_of(text, "t.replay");
  } catch (const ReplayError& e) {
    return e.what();
  }
  return "";
}

TEST(ReplayTimeline, FrameTimesFollowTimeScaleAndPause) {
  // 20 tu per frame; from frame 2 a time-scale of 10 tu per frame; paused from 4 to 6.
  const double scale_10tu = 10.0 * 30.0 * units::time_unit_s;  // simulated s per video s at 30 fps
  const ReplayTimeline tl = timeline_of(tandem_header(9) + "@frame 2\nset time-scale " + shortest_number(scale_10tu) +
                                        "\n@frame 4\npause\n@frame 6\nresume\n");
  const std::vector<double> expected = {0, 20, 40, 50, 60, 60, 60, 70, 80};
  ASSERT_EQ(tl.frame_times_tu.size(), expected.size());
  for (std::size_t q = 0; q < expected.size(); ++q)
    EXPECT_NEAR(tl.frame_times_tu[q], expected[q], 1e-12 * expected[q]) << "frame " << q;  // one rounding of the rate
  EXPECT_NEAR(tl.time_scale[1], 20.0 * 30.0 * units::time_unit_s, 1e-6);
  EXPECT_NEAR(tl.time_scale[3], scale_10tu, 1e-6);
}

TEST(ReplayTimeline, TimeStampsRoundUpToTheFirstFrameAtOrAfter) {
  const ReplayTimeline tl =
      timeline_of(tandem_header(10) + "@t 40tu\nchapter \"a\"\n@t 41tu\nchapter \"b\"\n@t 0.5d\nchapter \"c\"\n");
  // 40 tu is frame 2 exactly; 41 tu rounds up to frame 3 (60 tu); 0.5 d = 53.55 tu -> frame 3 too.
  ASSERT_EQ(tl.at.size(), 2u);
  EXPECT_EQ(tl.at.at(2).statements[0].text, "a");
  EXPECT_EQ(tl.at.at(3).statements.size(), 2u);
  EXPECT_NE(error_of(tandem_header(10) + "@t 181tu\npause\n")
                .find("t.replay:7:1: @t 181 tu is never reached: the last frame is at 180 tu"),
            std::string::npos);
  // 10 tu is frame 1, before the earlier stamp's frame 3.
  EXPECT_NE(error_of(tandem_header(10) + "@frame 3\npause\n@t 10tu\nresume\n")
                .find("t.replay:9:1: this time stamp is frame 1, before frame 3"),
            std::string::npos);
  // Paused from frame 3 (at 60 tu) to the end: 100 tu is never reached.
  EXPECT_NE(error_of(tandem_header(10) + "@frame 3\npause\n@t 100tu\nresume\n")
                .find("t.replay:9:1: @t 100 tu is never reached: the last frame is at 60 tu"),
            std::string::npos);
  EXPECT_NE(error_of(tandem_header(10) + "@frame 5\nresume\n@t 1tu\nset camera.zoom 2\n").find("before frame 5"),
            std::string::npos);
  EXPECT_NE(error_of(tandem_header(10) + "@frame 10\npause\n").find("t.replay:7:1: frame 10 is past the end"),
            std::string::npos);
}

TEST(ReplayTimeline, RampsAreOneSetPerFrame) {
  const ReplayTimeline tl = timeline_of(tandem_header(10) + "@frame 2\nramp thrust.epsilon 1e-6 3e-6 over 4 frames\n");
  for (long long q = 2; q <= 6; ++q) {
    const ReplayStatement& s = tl.at.at(q).statements.at(0);
    EXPECT_EQ(s.kind, Kind::set);
    EXPECT_EQ(s.number, q == 6 ? 3e-6 : 1e-6 + (3e-6 - 1e-6) * (static_cast<double>(q - 2) / 4.0));
    EXPECT_EQ(s.at.line, 8);  // each step points at the ramp
  }
  EXPECT_FALSE(tl.at.count(7));
  EXPECT_NE(
      error_of(tandem_header(10) + "@frame 8\nramp camera.zoom 1 2 over 2 frames\n").find("past the last frame 9"),
      std::string::npos);
}

TEST(ReplayTimeline, ChecksThatNeedTheScenario) {
  EXPECT_NE(error_of(tandem_header(5) + "set thruster.3 off\n")
                .find("t.replay:7:1: thruster.3: the formation has 2 satellites"),
            std::string::npos);
  EXPECT_NE(error_of(tandem_header(5) + "set gravity harmonics\n").find("needs a gravity field file"),
            std::string::npos);
  EXPECT_NE(error_of(tandem_header(5, "320x180", false) + "@frame 1\nmouse press left\n").find("need the overlay"),
            std::string::npos);
  EXPECT_NE(error_of(tandem_header(5) + "click \"Epsilon\"\n").find("target them from frame 1 on"), std::string::npos);
  // The triangle's mean_direction coupling admits the power-1 law only.
  const std::string triangle = "scenario \"" + scenario_asset("triangle.toml").string() + "\"\nframes 5\n";
  EXPECT_NE(error_of(triangle + "set thrust.power 2\n").find("t.replay:3:1: parameter change:"), std::string::npos)
      << error_of(triangle + "set thrust.power 2\n");
  EXPECT_EQ(error_of(triangle + "set thrust.power 1\n"), "");
}

TEST(ReplayTimeline, FramesOverrideKeepsTheFirstFrames) {
  const std::string text = tandem_header(10) + "@frame 3\npause\n@frame 8\nresume\n";
  const ReplayTimeline tl =
      resolve_replay(parse_replay_text(text, "t.replay", "."), asset_directory(), std::nullopt, 5);
  EXPECT_EQ(tl.frames, 5);
  EXPECT_EQ(tl.frame_times_tu.size(), 5u);
  EXPECT_FALSE(tl.at.count(8));
  EXPECT_EQ(tl.frame_times_tu[4], 60.0);
}

// A J2 scenario that names a field can be switched to harmonics; without one it cannot.
TEST(ReplayTimeline, GravityHarmonicsNeedsAFieldNamedInTheScenario) {
  TempDir dir;
  const std::string field = (std::filesystem::path(FORMFLIGHT_ASSET_DIR) / "gravity" / "egm96_to36.gfc").string();
  write_text(dir / "j2_field.toml", "title = \"t\"\n[model]\ngravity = \"j2\"\nfield = \"" + field +
                                        "\"\ndegree = 4\n[run]\nduration_tu = 100\n");
  const std::string text = "scenario \"" + (dir / "j2_field.toml").string() +
                           "\"\nsize 320x180\nframes 5\n@frame 2\nset gravity harmonics\n";
  EXPECT_EQ(error_of(text), "");
  EXPECT_NE(error_of(tandem_header(5) + "set gravity harmonics\n").find("needs a gravity field file"),
            std::string::npos);
}

TEST(ReplayTimeline, FramesOverrideBeyondTheReplayIsAnError) {
  const std::string text = tandem_header(10);
  try {
    resolve_replay(parse_replay_text(text, "t.replay", "."), asset_directory(), std::nullopt, 1000);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "--frames 1000 exceeds the replay's 10 frames (--frames renders only the first N)");
  }
  EXPECT_NO_THROW(resolve_replay(parse_replay_text(text, "t.replay", "."), asset_directory(), std::nullopt, 10));
}

TEST(ReplayTimeline, AMissingScenarioIsReportedAtTheReplayLine) {
  const std::string text = "fps 30\nscenario \"no_such_scenario.toml\"\nframes 5\n";
  const std::string e = error_of(text);
  EXPECT_EQ(e.rfind("t.replay:2:10: ", 0), 0u) << e;
  EXPECT_NE(e.find("no_such_scenario.toml: cannot open the scenario file: no such file"), std::string::npos) << e;
}

// The gate: with it, a change scheduled at frame q + 1 after frame q's snapshot was taken is
// always in time, however slow the consumer; the trajectory is that of the change known ahead.
TEST(ReplayTimeline, GatedProducerTakesNextFrameChangesAfterTheFrameIsSeen) {
  const ReplayTimeline tl = timeline_of(tandem_header(6));
  ParameterChange change;
  change.thrusters.push_back({0, false});
  SnapshotProducer ahead(tl.setup, tl.frame_times_tu, std::vector<long long>(tl.frame_times_tu.size(), 3), 256,
                         {{9, change}}, false);
  SnapshotProducer gated(tl.setup, tl.frame_times_tu, std::vector<long long>(tl.frame_times_tu.size(), 3), 256, {},
                         true);
  gated.open_frame(0);
  std::vector<Snapshot> a, b;
  while (auto s = ahead.next()) a.push_back(*s);
  for (long long k = 0;; ++k) {
    auto s = gated.next();
    if (!s) break;
    b.push_back(*s);
    if (k % 3 == 0) {
      const long long q = k / 3;
      if (q == 2) gated.schedule(gated.frame_index(3), change);  // made while "drawing" frame 2
      gated.open_frame(q + 1);
    }
  }
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), 16u);  // 5 frames of 3 snapshots and the last frame
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(state_hash(a[k]), state_hash(b[k])) << "snapshot " << k;
  EXPECT_TRUE(b[9].has_thruster.size() == 2 && !b[9].has_thruster[0]);
  EXPECT_TRUE(b[8].has_thruster.empty() || b[8].has_thruster[0]);
}

}  // namespace
}  // namespace ff::test

// Replays run in-process (OSMesa, 320x180): scripted overlay input changes the simulation by
// the predicted amount at the predicted frame, runs are deterministic (twice, at two sizes, with
// and without the overlay), and recordings replay to the same hashes and the same file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "app/replay/replay_parameters.hpp"
#include "support/replay_support.hpp"

namespace ff::test {
namespace {

// The epsilon the overlay's log slider applies for a pointer at x (overlay_panels.cpp: range
// 1e-9..1e-3 over the track, four significant digits, as ImGui 1.86 computes the fraction).
double predicted_epsilon(const render::WidgetRect& rect, float x) {
  const double log10_value = -9.0 + 6.0 * static_cast<double>(rect.slider_fraction(x));
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", std::pow(10.0, log10_value));
  return std::strtod(text, nullptr);
}

// "frame N: applied NAME VALUE" -> N, VALUE for NAME; -1 when absent.
std::pair<long long, std::string> applied(const ReplayResult& r, const std::string& name) {
  for (const std::string& line : r.overlay_applied) {
    long long q = 0;
    char n[64], v[64];
    if (std::sscanf(line.c_str(), "frame %lld: applied %63s %63s", &q, n, v) == 3 && name == n) return {q, v};
  }
  return {-1, ""};
}

std::vector<std::uint64_t> sim_hashes(const ReplayResult& r) {
  std::vector<std::uint64_t> out;
  for (const auto& f : r.frames) out.push_back(f.sim);
  return out;
}

class ReplayRun : public ::testing::Test {
 protected:
  ReplayResult run(const std::string& text, const std::string& folder = "out") {
    return run_in_process(timeline_of(text), dir_ / folder);
  }
  TempDir dir_;
};

// A drag on "Epsilon" from 0.5 to 0.62 of its track: the slider's value when released is the
// applied epsilon, and it acts from the next frame on exactly as a scripted `set` there would.
TEST_F(ReplayRun, DragOnEpsilonChangesEpsilonByThePredictedAmount) {
  const ReplayResult r = run(tandem_header(16) + "@frame 2\ndrag \"Epsilon\" 0.5 0.62 over 6 frames\n");
  ASSERT_EQ(r.targets.size(), 1u);
  const render::WidgetRect& rect = r.targets[0].rect;
  const double expected = predicted_epsilon(rect, rect.slider_x(0.62));
  const auto [q, value] = applied(r, "thrust.epsilon");
  ASSERT_GE(q, 0) << "the drag changed nothing";
  std::printf("drag 0.5 -> 0.62 over a %.0f px track: epsilon 1e-6 -> %s (predicted %.4g), applied after frame %lld\n",
              rect.track_x_max - rect.track_x_min, value.c_str(), expected, q);
  // The value shown is the value applied: exactly the predicted four-digit number.
  EXPECT_EQ(std::strtod(value.c_str(), nullptr), expected);
  // The pointer lands within a pixel of 0.62 of the track (whole pixels).
  EXPECT_LE(std::fabs(rect.slider_fraction(rect.slider_x(0.62)) - 0.62), 1.0 / (rect.track_x_max - rect.track_x_min));
  // Events fed at frame 2 (move, press), moves at 3..8, the release at 8: InputQueue separates a
  // move and a button change into frames, so the release reaches ImGui at frame 9.
  EXPECT_EQ(q, 9);
  const ReplayResult same =
      run(tandem_header(16) + "@frame " + std::to_string(q + 1) + "\nset thrust.epsilon " + value + "\n", "set");
  EXPECT_EQ(sim_hashes(r), sim_hashes(same));
  const ReplayResult none = run(tandem_header(16), "none");
  // The change is applied at frame q + 1's lattice index, after its state: the states part after it.
  EXPECT_EQ(r.frames[q + 1].sim, none.frames[q + 1].sim);
  EXPECT_NE(r.frames[q + 2].sim, none.frames[q + 2].sim);
}

// The Time-scale slider is a parameter: every frame q it moves in acts as `set time-scale` at q + 1
// (the step from frame q + 1 on), as in live mode. The scripted equivalent gives the same frames' times
// and states; the run without the drag does not (the check is live).
TEST_F(ReplayRun, DragOnTimeScaleActsAsASetAtTheNextFrame) {
  const ReplayResult r = run(tandem_header(16) + "@frame 2\ndrag \"Time-scale\" 0.5 0.45 over 3 frames\n");
  std::string sets;
  for (const std::string& line : r.overlay_applied) {
    long long q = 0;
    char v[64];
    if (std::sscanf(line.c_str(), "frame %lld: applied time-scale %63s", &q, v) == 2)
      sets += "@frame " + std::to_string(q + 1) + "\nset time-scale " + v + "\n";
  }
  ASSERT_FALSE(sets.empty()) << "the drag changed nothing";
  std::printf("time-scale drag as sets:\n%s", sets.c_str());
  const ReplayResult same = run(tandem_header(16) + sets, "set");
  EXPECT_EQ(sim_hashes(r), sim_hashes(same));
  const ReplayResult none = run(tandem_header(16), "none");
  EXPECT_NE(sim_hashes(r), sim_hashes(none));
}

TEST_F(ReplayRun, ClickTogglesAThruster) {
  const ReplayResult r =
      run(tandem_header(10) + "@frame 1\nclick \"Thrusters/Satellite 1\"\n@frame 5\nclick \"Thrusters/Satellite 1\"\n");
  ASSERT_EQ(r.overlay_applied.size(), 2u);
  // move at 1, press at 2, release at 3: the checkbox toggles on the release.
  EXPECT_EQ(r.overlay_applied[0], "frame 3: applied thruster.1 off");
  EXPECT_EQ(r.overlay_applied[1], "frame 7: applied thruster.1 on");
  const ReplayResult same =
      run(tandem_header(10) + "@frame 4\nset thruster.1 off\n@frame 8\nset thruster.1 on\n", "set");
  EXPECT_EQ(sim_hashes(r), sim_hashes(same));
}

// The overlay's "View" checkboxes: a click acts from the next frame as a `set view.*` there would
// (the same pictures from then on, checkboxes included), and a recording replays it. The variant
// that must fail: the set one frame later leaves frame 7 different.
TEST_F(ReplayRun, ViewCheckboxesActAsASetAtTheNextFrame) {
  // The header opens on the release in frame 3, so its checkboxes are on screen from frame 4
  // (at 480x270: at 320x180 the open window is taller than the frame, which the next test sees).
  // The pointer then moves off the overlay, so that no hovered widget tells the runs apart.
  const std::string open_view = tandem_header(14, "480x270") + "@frame 1\nclick \"View\"\n";
  const std::string away = "@frame 10\nmouse move 1 1\n";
  const ReplayResult clicked = run(open_view + "@frame 4\nclick \"View/Stars\"\nclick \"View/Ground tracks\"\n" + away);
  // move 4, press 5, release 6; move 7, press 8, release 9.
  EXPECT_EQ(applied(clicked, "view.stars"), (std::pair<long long, std::string>{6, "off"}));
  EXPECT_EQ(applied(clicked, "view.ground-tracks"), (std::pair<long long, std::string>{9, "on"}));
  const auto images_from = [](const ReplayResult& r, std::size_t q) {
    std::vector<std::uint64_t> out;
    for (std::size_t k = q; k < r.frames.size(); ++k) out.push_back(r.frames[k].image);
    return out;
  };
  const ReplayResult set =
      run(open_view + "@frame 7\nset view.stars off\n" + away + "set view.ground-tracks on\n", "set");
  EXPECT_EQ(images_from(clicked, 10), images_from(set, 10));
  const ReplayResult late =
      run(open_view + "@frame 7\nset view.stars off\n" + away + "@frame 11\nset view.ground-tracks on\n", "late");
  EXPECT_NE(clicked.frames[10].image, late.frames[10].image);
  EXPECT_EQ(sim_hashes(clicked), sim_hashes(set));  // drawing changes no trajectory
}

TEST_F(ReplayRun, AClickOutsideTheFrameIsAnError) {
  try {
    run(tandem_header(12) + "@frame 1\nclick \"View\"\n@frame 4\nclick \"View/Cross-track\"\n");
    ADD_FAILURE() << "no error";
  } catch (const ReplayError& e) {
    EXPECT_NE(
        std::string(e.what()).find("test.replay:10:1: widget \"View/Cross-track\" reaches outside the 320x180 frame"),
        std::string::npos)
        << e.what();
  }
}

// Twice: the same sim and image hashes. At two sizes: the same sim hashes, with a click that
// finds its checkbox wherever the layout puts it. (A drag's value is quantized to the track's
// whole pixels, so it depends on the size: docs/REPLAY.md.)
TEST_F(ReplayRun, SameReplayTwiceAndAtTwoSizesGivesTheSameSimulation) {
  const std::string body =
      "@frame 1\nclick \"Thrusters/Satellite 2\"\n@frame 3\ndrag \"Epsilon\" 0.5 0.4 over 3 frames\n"
      "@frame 5\nset camera.zoom 2\nset layout split\n@frame 6\nset thrust.epsilon 3e-6\n";
  const ReplayResult a = run(tandem_header(12) + body, "a");
  const ReplayResult b = run(tandem_header(12) + body, "b");
  EXPECT_EQ(hash_lines(a), hash_lines(b));  // sim and image hashes
  EXPECT_EQ(a.overlay_applied.size(), 2u);
  const std::string no_drag =
      "@frame 1\nclick \"Thrusters/Satellite 2\"\n@frame 5\nset camera.zoom 2\nset layout split\n"
      "@frame 6\nset thrust.epsilon 3e-6\n";
  const ReplayResult small = run(tandem_header(12) + no_drag, "small");
  const ReplayResult big = run(tandem_header(12, "480x270") + no_drag, "big");
  EXPECT_EQ(sim_hashes(small), sim_hashes(big));
  EXPECT_NE(small.frames[4].image, big.frames[4].image);
  EXPECT_EQ(big.overlay_applied, std::vector<std::string>{"frame 3: applied thruster.2 off"});
}

// The reference loop (draw and encode on one thread) and the overlapped pipeline: other thread
// timings, the same hashes, overlay input included.
TEST_F(ReplayRun, SequentialAndOverlappedGiveTheSameHashes) {
  const ReplayTimeline tl = timeline_of(tandem_header(10) + "@frame 1\ndrag \"Epsilon\" 0.5 0.3 over 3 frames\n");
  ReplayRunOptions o;
  o.quiet = true;
  o.gl = "osmesa";
  o.out = dir_ / "overlapped";
  const ReplayResult overlapped = run_replay(tl, o);
  o.out = dir_ / "sequential";
  o.sequential = true;
  const ReplayResult sequential = run_replay(tl, o);
  EXPECT_EQ(hash_lines(overlapped), hash_lines(sequential));
  EXPECT_EQ(overlapped.overlay_applied.size(), 1u);
}

TEST_F(ReplayRun, OverlayOffAndOnGiveTheSameSimulation) {
  const std::string body = "@frame 2\nset thruster.2 off\n@frame 4\npause\nchapter \"paused\"\n@frame 6\nresume\n";
  const ReplayResult on = run(tandem_header(9, "320x180", true) + body, "on");
  const ReplayResult off = run(tandem_header(9, "320x180", false) + body, "off");
  EXPECT_EQ(sim_hashes(on), sim_hashes(off));
  EXPECT_EQ(on.final_sim, off.final_sim);
  EXPECT_EQ(on.frames[5].sim, on.frames[4].sim);  // paused
  EXPECT_NE(on.frames[6].sim, on.frames[7].sim);
}

TEST_F(ReplayRun, RecordingReplaysToTheSameHashesAndTheSameFile) {
  const std::string text = tandem_header(12) +
                           "chapter \"start\"\n@frame 1\nclick \"Thrusters/Satellite 1\"\n"
                           "@frame 4\nramp camera.azimuth 10deg 40deg over 3 frames\n@t 150tu\nsnapshot \"s\"\n";
  write_text(dir_ / "a.replay", text);
  ReplayRunOptions o;
  o.out = dir_ / "out_a";
  o.record = dir_ / "rec" / "a_recorded.replay";
  o.quiet = true;
  o.gl = "osmesa";
  std::filesystem::create_directories(dir_ / "rec");
  const ReplayResult first = run_replay(resolve_replay(parse_replay_file(dir_ / "a.replay"), asset_directory()), o);
  const std::string recording = read_text(o.record);
  // Input events are recorded in the frame they were fed in; the overlay's change in the frame
  // ImGui saw the release (InputQueue: move at 1, press at 2, release at 3).
  EXPECT_NE(
      recording.find(
          "@frame 1\nmouse move 42 110\nmouse press left\nmouse release left\n@frame 3\napplied thruster.1 off\n"),
      std::string::npos)
      << recording;
  EXPECT_NE(recording.find("@frame 8\nsnapshot \"s\"\n"), std::string::npos) << recording;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out_a" / "s.png"));

  o.out = dir_ / "out_b";
  o.record = dir_ / "rec" / "b_recorded.replay";
  const ReplayResult second =
      run_replay(resolve_replay(parse_replay_file(dir_ / "rec" / "a_recorded.replay"), asset_directory()), o);
  EXPECT_EQ(hash_lines(first), hash_lines(second));
  EXPECT_EQ(read_text(o.record), recording);  // the round trip gives the same file back

  // Designed to fail: a recording whose overlay change differs from what the overlay does.
  std::string changed = recording;
  changed.replace(changed.find("applied thruster.1 off"), 22, "applied thruster.1 on");
  write_text(dir_ / "rec" / "diverged.replay", changed);
  o.out = dir_ / "out_c";
  o.record.clear();
  try {
    run_replay(resolve_replay(parse_replay_file(dir_ / "rec" / "diverged.replay"), asset_directory()), o);
    ADD_FAILURE() << "no divergence found";
  } catch (const ReplayDiverged& e) {
    EXPECT_EQ(std::string(e.what()).rfind("replay diverged at frame 3: the overlay applied thruster.1 off", 0), 0u)
        << e.what();
  }
  // And one whose overlay change was recorded but never made (its input removed).
  std::string missing = recording;
  missing.erase(missing.find("mouse press left\n"), 17);
  write_text(dir_ / "rec" / "missing.replay", missing);
  o.out = dir_ / "out_d";
  try {
    run_replay(resolve_replay(parse_replay_file(dir_ / "rec" / "missing.replay"), asset_directory()), o);
    ADD_FAILURE() << "no divergence found";
  } catch (const ReplayDiverged& e) {
    EXPECT_EQ(std::string(e.what()).rfind("replay diverged at frame 3: the recording applies thruster.1 off", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace ff::test

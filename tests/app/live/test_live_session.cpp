// A whole live session (app/live/live_session.hpp) off screen, driven through its inbox as the server
// would: drags of the "Epsilon" and "Time-scale" sliders change the simulation, and
// `formflight replay` of the session's recording (the replay runner) reproduces the session's
// per-frame sim and image hashes bit for bit (docs/REPLAY.md, "Recordings"). A recording with one
// applied value changed must be reported as diverged, and one with the change a frame late must
// not reproduce the hashes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/io/state_hash.hpp"
#include "app/live/live_session.hpp"
#include "app/replay/replay_parameters.hpp"
#include "app/replay/replay_parser.hpp"
#include "app/replay/replay_runner.hpp"
#include "app/replay/replay_timeline.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

namespace fs = std::filesystem;

constexpr double kFps = 30.0;
const double kTimeScale = kFps * units::time_unit_s;  // 1 tu per frame: cheap frames
constexpr long long kFrames = 45;

fs::path asset(const std::string& name) { return fs::path(FORMFLIGHT_ASSET_DIR) / name; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// The hash log's per-frame "sim H image H" pairs, in frame order.
std::vector<std::string> logged_hashes(const std::string& log) {
  std::vector<std::string> hashes;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("frame ", 0) == 0) hashes.push_back(line.substr(line.find(" sim ") + 1));
  return hashes;
}

// Replays `recording` headless and returns its per-frame "sim H image H" (as --hash prints them).
std::vector<std::string> replayed_hashes(const fs::path& recording, const fs::path& out) {
  const ReplayTimeline timeline = resolve_replay(parse_replay_file(recording), asset(""));
  ReplayRunOptions o;
  o.out = out;
  o.quiet = true;
  o.force = true;
  const ReplayResult result = run_replay(timeline, o);
  std::vector<std::string> hashes;
  for (const ReplayFrameHash& f : result.frames)
    hashes.push_back("sim " + hash_hex(f.sim) + " image " + hash_hex(f.image));
  return hashes;
}

// The contract: one line per frame of the session, and each equal.
bool same_hashes(const std::vector<std::string>& session, const std::vector<std::string>& replay) {
  return session.size() == static_cast<std::size_t>(kFrames) && session == replay;
}

// A slider drag as a person makes it: press at fraction `from` of the track, `steps` moves, release.
std::vector<render::InputEvent> drag(const render::WidgetRect& rect, double from, double to, int steps) {
  const float y = rect.centre_y();
  std::vector<render::InputEvent> events{render::InputEvent::move(rect.slider_x(from), y),
                                         render::InputEvent::press(render::MouseButton::left)};
  for (int i = 1; i <= steps; ++i)
    events.push_back(render::InputEvent::move(rect.slider_x(from + (to - from) * i / steps), y));
  events.push_back(render::InputEvent::release(render::MouseButton::left));
  return events;
}

class LiveRecordingReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("formflight_live_session_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    LiveSessionOptions o;
    o.scenario_path = asset("scenarios/tandem.toml").string();
    o.size = "640x360";
    o.fps = kFps;
    o.time_scale = kTimeScale;
    o.max_frames = kFrames;
    o.record = (dir_ / "session.replay").string();
    o.hash_log = (dir_ / "session.hashes").string();
    o.layers.ground_tracks = true;  // a layer other than the default: a set at frame 0
    LiveSession session(o);
    session.set_frame_hook([&](const LiveFrame& frame) {
      // The "View" header, then its "Stars" checkbox: a click each.
      const char* clicked = frame.frame == 30 ? "View" : frame.frame == 36 ? "View/Stars" : nullptr;
      if (clicked) {
        const auto rect = session.widget_rect(clicked);
        ASSERT_TRUE(rect) << clicked;
        session.inbox().push({render::InputEvent::move(std::floor(rect->centre_x()), std::floor(rect->centre_y())),
                              render::InputEvent::press(render::MouseButton::left),
                              render::InputEvent::release(render::MouseButton::left)});
        return;
      }
      // Epsilon from 25 % to 75 % of its track; later the time-scale from 10^4.4 down to 10^4.0.
      const char* widget = frame.frame == 2 ? "Epsilon" : frame.frame == 20 ? "Time-scale" : nullptr;
      if (!widget) return;
      const auto rect = session.widget_rect(widget);
      ASSERT_TRUE(rect) << widget;
      EXPECT_GT(session.inbox().push(frame.frame == 2 ? drag(*rect, 0.25, 0.75, 5) : drag(*rect, 0.55, 0.5, 3)),
                0u);  // its request number
    });
    const std::atomic<bool> stop{false};
    frames_ = session.run(stop).frames;
    recording_ = read_text(o.record);
    session_hashes_ = logged_hashes(read_text(o.hash_log));
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static inline fs::path dir_;
  static inline long long frames_ = 0;
  static inline std::string recording_;
  static inline std::vector<std::string> session_hashes_;
};

TEST_F(LiveRecordingReplay, RecordingHoldsTheChangesInTheInputFrame) {
  EXPECT_EQ(frames_, kFrames);
  // The header keeps the pace as the user set it (--time-scale), not a rounded time per frame.
  EXPECT_NE(recording_.find("\nspeed " + shortest_number(kTimeScale) + "\n"), std::string::npos) << recording_;
  EXPECT_EQ(recording_.find("time-per-frame"), std::string::npos) << recording_;
  // The release of the Epsilon slider and the change it made share frame q's block (applied at q + 1).
  const auto release = recording_.find("mouse release left\napplied thrust.epsilon ");
  ASSERT_NE(release, std::string::npos) << recording_;
  // The slider's value at 75 % of its log track 1e-9..1e-3, to its pixel resolution (one pixel of
  // the track is a few percent of a decade at 640x360).
  const double epsilon = std::stod(recording_.substr(release + 42));
  EXPECT_NEAR(std::log10(epsilon), -9.0 + 0.75 * 6.0, 0.05) << recording_;
  EXPECT_NE(recording_.find("applied time-scale "), std::string::npos) << recording_;
  EXPECT_NE(recording_.find("frames 45\n"), std::string::npos) << recording_;
  // The layers: the start's as a set at frame 0, a "View" checkbox as an applied change.
  EXPECT_NE(recording_.find("set view.ground-tracks on\napplied view.ground-tracks on\n"), std::string::npos)
      << recording_;
  EXPECT_NE(recording_.find("mouse release left\napplied view.stars off\n"), std::string::npos) << recording_;
}

TEST_F(LiveRecordingReplay, ReplayGivesTheSessionsHashes) {
  const std::vector<std::string> replay = replayed_hashes(dir_ / "session.replay", dir_ / "replay");
  std::string first_difference;
  for (std::size_t q = 0; q < session_hashes_.size() && q < replay.size() && first_difference.empty(); ++q)
    if (session_hashes_[q] != replay[q])
      first_difference = "frame " + std::to_string(q) + ": session " + session_hashes_[q] + ", replay " + replay[q];
  EXPECT_TRUE(same_hashes(session_hashes_, replay)) << first_difference << "\n" << recording_;
  std::printf("live session %zu frames, replay %zu frames: sim and image hashes %s\n", session_hashes_.size(),
              replay.size(), session_hashes_ == replay ? "all equal" : "differ");
  // The sim hashes move: the changes took effect (a frozen or unchanged run would not test much).
  EXPECT_NE(session_hashes_.front(), session_hashes_.back());
}

// Designed to fail: a recording whose applied epsilon differs from what its input makes diverges.
TEST_F(LiveRecordingReplay, AChangedAppliedValueDiverges) {
  std::string perturbed = recording_;
  const auto at = perturbed.find("applied thrust.epsilon ") + 23;
  perturbed.replace(at, perturbed.find('\n', at) - at, "2e-05");
  write_text(dir_ / "perturbed.replay", perturbed);
  EXPECT_THROW(replayed_hashes(dir_ / "perturbed.replay", dir_ / "perturbed"), ReplayDiverged);
}

// Designed to fail: the same change one frame late is accepted by the matching (a later block) but
// gives other hashes, which the comparison rejects.
TEST_F(LiveRecordingReplay, AChangeOneFrameLateDoesNotReproduce) {
  std::string late = recording_;
  const auto line_start = late.find("applied thrust.epsilon ");
  const auto line_end = late.find('\n', line_start) + 1;
  const std::string line = late.substr(line_start, line_end - line_start);
  late.erase(line_start, line_end - line_start);
  // The block after it: the next "@frame" line, which must name the next frame for the test to mean "late".
  const auto block = late.find("@frame ", line_start);
  ASSERT_NE(block, std::string::npos);
  const long long released = std::stoll(late.substr(late.rfind("@frame ", line_start - 1) + 7));
  const long long next = std::stoll(late.substr(block + 7));
  if (next == released + 1) {
    late.insert(late.find('\n', block) + 1, line);
  } else {
    late.insert(block, "@frame " + std::to_string(released + 1) + "\n" + line);
  }
  write_text(dir_ / "late.replay", late);
  EXPECT_FALSE(same_hashes(session_hashes_, replayed_hashes(dir_ / "late.replay", dir_ / "late")));
}

}  // namespace
}  // namespace ff

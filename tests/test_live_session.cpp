// A whole live session (app/live_session.hpp) off screen, driven through its inbox as the server
// would: a drag of the "Epsilon" slider changes the simulation, the recording names the frame at
// which the change was applied, and re-running the simulation with the recording's `applied` lines
// at those frames reproduces the session's per-frame sim hashes bit for bit (what
// `formflight replay` of the recording must do).
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/live_producer.hpp"
#include "app/live_session.hpp"
#include "app/scenario.hpp"
#include "app/scenario_setup.hpp"
#include "app/state_hash.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

constexpr double kFps = 30.0;
const double kTimeScale = kFps * units::time_unit_s;  // 1 tu per frame: cheap frames
constexpr long long kFrames = 45;

std::filesystem::path asset(const std::string& name) { return std::filesystem::path(FORMFLIGHT_ASSET_DIR) / name; }

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The recording's applied lines as changes by frame (thrust laws and time-scales: what this test drags).
std::map<long long, LiveChange> applied_changes(const std::string& recording) {
  std::map<long long, LiveChange> changes;
  std::istringstream in(recording);
  long long frame = -1;
  double epsilon = 0.0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("@frame ", 0) == 0) frame = std::stoll(line.substr(7));
    else if (line.rfind("applied thrust.epsilon ", 0) == 0) epsilon = std::stod(line.substr(23));
    else if (line.rfind("applied thrust.power ", 0) == 0)
      changes[frame].parameters.emplace().thrust_terms = std::vector<PowerTerm>{{std::stod(line.substr(21)), epsilon}};
    else if (line.rfind("applied time-scale ", 0) == 0) changes[frame].time_scale = std::stod(line.substr(19));
  }
  return changes;
}

std::vector<std::string> sim_hashes(const std::string& log) {
  std::vector<std::string> hashes;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("frame ", 0) == 0) hashes.push_back(line.substr(line.find(" sim ") + 5, 16));
  return hashes;
}

// Re-runs the simulation with `changes` submitted as the session does (while frame m - 1 is drawn)
// and compares each frame's sim hash with `expected`.
bool reproduces(const SimulationSetup& setup, const std::map<long long, LiveChange>& changes,
                const std::vector<std::string>& expected) {
  LiveProducer p(setup, kFps, kTimeScale);
  for (long long q = 0; q < static_cast<long long>(expected.size()); ++q) {
    const auto f = p.next();
    if (!f || hash_hex(state_hash(f->snapshot)) != expected[q]) return false;
    if (const auto it = changes.find(q + 1); it != changes.end() && p.submit(q + 1, it->second) != q + 1) return false;
    p.finish_frame(q);
  }
  return true;
}

TEST(LiveSession, RecordingReproducesTheSessionsSimulation) {
  const auto dir = std::filesystem::temp_directory_path() / ("formflight_live_session_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  LiveSessionOptions o;
  o.scenario_path = asset("scenarios/tandem.toml").string();
  o.size = "640x360";
  o.fps = kFps;
  o.time_scale = kTimeScale;
  o.max_frames = kFrames;
  o.record = (dir / "session.replay").string();
  o.hash_log = (dir / "session.hashes").string();
  LiveSession session(o);
  session.set_frame_hook([&](const LiveFrame& frame) {
    if (frame.frame != 2) return;
    const auto rect = session.widget_rect("Epsilon");
    ASSERT_TRUE(rect);
    const float y = rect->centre_y();
    std::vector<render::InputEvent> drag{render::InputEvent::move(rect->slider_x(0.25), y),
                                         render::InputEvent::press(render::MouseButton::left)};
    for (int i = 1; i <= 5; ++i) drag.push_back(render::InputEvent::move(rect->slider_x(0.25 + 0.1 * i), y));
    drag.push_back(render::InputEvent::release(render::MouseButton::left));
    EXPECT_EQ(session.inbox().push(std::move(drag)), 1u);
  });
  const std::atomic<bool> stop{false};
  const LiveSessionResult result = session.run(stop);
  EXPECT_EQ(result.frames, kFrames);

  const std::string recording = read_text(o.record);
  const auto changes = applied_changes(recording);
  ASSERT_EQ(changes.size(), 1u) << recording;
  const auto& [frame, change] = *changes.begin();
  // The slider's value at 75 % of its log track 1e-9..1e-3, to its pixel resolution (one pixel of
  // the track is a few percent of a decade at 640x360).
  const double epsilon = change.parameters->thrust_terms->front().coefficient;
  EXPECT_NEAR(std::log10(epsilon), -9.0 + 0.75 * 6.0, 0.05) << recording;
  // Applied at the start of the frame after the one whose input released the slider.
  EXPECT_NE(recording.find("@frame " + std::to_string(frame - 1) + "\nmouse release left\n@frame " +
                           std::to_string(frame) + "\napplied thrust.epsilon"),
            std::string::npos)
      << recording;

  const std::vector<std::string> hashes = sim_hashes(read_text(o.hash_log));
  ASSERT_EQ(static_cast<long long>(hashes.size()), kFrames);
  const SimulationSetup setup = simulation_setup(load_scenario(o.scenario_path, asset("")));
  EXPECT_TRUE(reproduces(setup, changes, hashes));
  // The check is live: the same change one frame later does not reproduce the session.
  std::map<long long, LiveChange> late;
  late[frame + 1] = change;
  EXPECT_FALSE(reproduces(setup, late, hashes));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ff

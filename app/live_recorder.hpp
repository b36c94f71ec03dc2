#pragma once
// `formflight live --record FILE.replay`: what the person did, as a replay file (the pinned replay
// format, docs/LIVE.md "Recording"). The header
//     scenario "PATH"        (relative to the replay file's folder)
//     size WxH
//     fps F
//     overlay on
//     time-per-frame DTtu    (the initial simulated time per frame, shortest round-trip decimal)
//     frames N               (the frames the session drew)
// then, for each frame that has anything, "@frame q" followed by the input events delivered to the
// overlay in that frame (in order, the input syntax of live_input.hpp), then one "applied" line per
// parameter that a change applied at the start of that frame set:
//     applied thrust.epsilon C | applied thrust.power N | applied thruster.K on|off (1-based)
//     applied gravity point|j2|harmonics | applied time-scale S
// Numbers are the shortest decimals that read back to the same double. Frames may be reported out
// of order (an applied change lands on a later frame than the input that made it); the file is
// written in frame order. finish() writes it atomically (AtomicFile): a session that fails leaves
// no half-written recording.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "app/live_producer.hpp"
#include "render/overlay_input.hpp"

namespace ff {

struct LiveRecordingHeader {
  std::filesystem::path scenario;  // as given on the command line
  int width_px = 1280, height_px = 720;
  double fps = 30.0;
  double time_per_frame_tu = 0.0;  // the initial one
};

class LiveRecorder {
 public:
  LiveRecorder(std::filesystem::path out, LiveRecordingHeader header);

  // An input event delivered to the overlay in frame `frame` (>= 0).
  void input(long long frame, const render::InputEvent& event);
  // A change applied at the start of `frame` (LiveProducer::submit's answer).
  void applied(long long frame, const LiveChange& change);
  // The whole file as it would be written after `frames` drawn frames.
  std::string text(long long frames) const;
  // Writes text(frames) to the output path atomically. Throws IoError.
  void finish(long long frames);

  const std::filesystem::path& path() const { return out_; }

 private:
  struct FrameLines {
    std::vector<std::string> inputs, applied;
  };
  std::filesystem::path out_;
  LiveRecordingHeader header_;
  std::map<long long, FrameLines> frames_;
};

// The "applied ..." lines of a change (without line ends), in the order described above.
std::vector<std::string> applied_lines(const LiveChange& change);

}  // namespace ff

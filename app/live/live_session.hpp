#pragma once
// The frame loop of `formflight live` (docs/LIVE.md): on the calling thread (the GL thread),
// paced by the wall clock at fps (LivePacer), for each frame q:
//   1. take frame q's snapshots from the LiveProducer (the simulation thread, one frame ahead);
//   2. take the input that has arrived (LiveInbox), hand one frame's worth to the overlay by
//      InputQueue's rule and record those events under frame q;
//   3. draw the scene and the overlay; a parameter change or a new time-scale made in frame q goes
//      to LiveProducer::submit(q + 1, ...), which applies it at the start of frame q + 1 (the
//      producer runs in lockstep, one frame ahead), recorded as "applied" lines under that frame;
//   4. read the frame back, publish it into the LiveFrameSlot (clients encode and fetch it; the
//      loop never waits for them), write "frame q sim H image H" to the hash log, publish /state.
// Every frame is drawn (the overlay needs all of them to see the input exactly as recorded), so the
// simulation runs in real time when the renderer keeps up with fps and slows down (never skips)
// when it does not.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "app/live/live_frames.hpp"
#include "app/live/live_server.hpp"
#include "render/render_settings.hpp"
#include "render/widget_rects.hpp"

namespace ff {

struct LiveSessionOptions {
  std::string scenario_path;
  std::string size = "1280x720", gl = "automatic";
  double fps = 30.0;         // frames per wall second (and ImGui's clock), 1..120
  double time_scale = 0.0;   // simulated s per wall s; 0: the scenario's duration in 60 s
  long long max_frames = 0;  // 0: until stopped
  std::string record;        // replay file to write, or empty
  std::string hash_log;      // per-frame hash file to write, or empty
  int jpeg_quality = 80;
  render::ViewLayers layers;  // the view's layers at the start (the overlay's "View" changes them)
};

struct LiveSessionResult {
  long long frames = 0;
  double wall_s = 0.0;
  long long pacer_rebases = 0;
  bool simulation_stopped = false;  // a physical event ended the run
  std::string stop_reason;
};

class LiveSession {
 public:
  // Loads the scenario and makes the GL context, renderer, overlay and simulation thread. Throws
  // ScenarioError or std::invalid_argument for bad input, std::runtime_error for GL failures.
  explicit LiveSession(const LiveSessionOptions& options);
  ~LiveSession();
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  // Runs the frame loop until `stop` becomes true, max_frames are drawn or the simulation stops,
  // then writes the recording and the hash log (atomically). Call once, on this object's thread.
  LiveSessionResult run(const std::atomic<bool>& stop);
  // Called on the loop's thread after each frame is published (the desktop window shows it here
  // and polls its input into inbox()).
  void set_frame_hook(std::function<void(const LiveFrame&)> hook);

  LiveFrameSlot& frames();
  LiveInbox& inbox();
  const LiveStateBoard& state() const;
  int width_px() const;
  int height_px() const;
  // Where an overlay widget was in the last drawn frame (Overlay::widget_rect); on the loop's
  // thread (e.g. in the frame hook).
  std::optional<render::WidgetRect> widget_rect(std::string_view path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ff

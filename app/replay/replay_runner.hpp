#pragma once
// Plays a resolved replay headless (docs/REPLAY.md): the simulation thread on the replay's frame
// times, the renderer and the overlay on this thread, the encoder on another (RenderPipeline).
// What happens at each frame:
//   - before frame q is drawn: its view changes (camera, layout, Hill centre), chapter and
//     time-scale display;
//   - while it is drawn: its input events are fed to the overlay (clicks and drags resolved to
//     the named widget's place in the previous frame), then the overlay is drawn;
//   - then the simulation changes of frame q + 1 are scheduled at its lattice index: the overlay's
//     changes of frame q first, then the script's sets of frame q + 1; the simulation thread waits
//     at that index until they are (SnapshotProducer's gate), so the run is the same whatever the
//     thread timing;
//   - the frame's image goes to the output, its snapshots (NAME.png) and its image hash.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/replay/replay_timeline.hpp"
#include "render/widget_rects.hpp"

namespace ff {

// A recording replayed to a different result: what() is "replay diverged at frame N: ...".
class ReplayDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ReplayRunOptions {
  std::filesystem::path out;         // a folder (PNG frames, snapshots) or FILE.mp4 (snapshots beside it)
  std::filesystem::path frames_dir;  // also PNG frames here (optional)
  std::filesystem::path record;      // write the recording here (optional)
  bool force = false;                // replace existing outputs
  bool quiet = false;                // no progress on stderr
  bool sequential = false;           // RenderPipeline's reference loop
  std::string gl = "automatic";      // osmesa | egl | automatic
  int crf = 18;
  std::string preset = "veryfast";
  // Checkpoints (PNG output only; docs/REPLAY.md, "Interrupting and resuming"). frame_written is
  // called on the thread that writes the frames, after frame `frames - 1` and everything before
  // it is on disk (on a resume also for the frames only checked), with the image hashes of
  // frames 0..frames - 1; it may throw to stop the run.
  std::function<void(long long frames, const std::vector<std::uint64_t>& image_hashes)> frame_written;
  // A resume: frames 0..resume_from - 1 are on disk already. They are computed and drawn again
  // (so that the simulation, the trails, the Hill panel, the strip chart and the overlay's widgets
  // are exactly as in an uninterrupted run), their image hashes checked against
  // resume_image_hashes (ReplayDiverged on a difference), and not written again.
  long long resume_from = 0;
  std::vector<std::uint64_t> resume_image_hashes;
};

struct ReplayFrameHash {
  std::uint64_t sim = 0, image = 0;
};

struct ReplayResult {
  std::vector<ReplayFrameHash> frames;
  std::uint64_t final_sim = 0;
  RunStatus status = RunStatus::ok;
  std::string recording;                     // the recording's text (scenario relative to the record file's folder)
  std::vector<std::string> overlay_applied;  // "frame N: applied NAME VALUE", the overlay's changes
  // Where each click and drag went: its frame, widget path and the widget's place then.
  struct Target {
    long long frame;
    std::string widget;
    render::WidgetRect rect;
  };
  std::vector<Target> targets;
  std::vector<std::string> warnings;
};

// Throws ReplayError (no line) when an output exists and force is not set: the output file or a
// non-empty output folder, a non-empty --frames-dir, a snapshot file, the record file.
void check_replay_outputs(const ReplayTimeline& timeline, const ReplayRunOptions& options);
// Runs the replay. Throws ReplayDiverged, ReplayError (a widget that is not on screen), IoError
// and std::runtime_error (GL); outputs are then left unfinished (the writers remove partial files).
ReplayResult run_replay(const ReplayTimeline& timeline, const ReplayRunOptions& options);
// "frame N sim H image H" per frame and "final sim H", one per line (docs/REPLAY.md, "Hashes").
std::string hash_lines(const ReplayResult& result);

}  // namespace ff

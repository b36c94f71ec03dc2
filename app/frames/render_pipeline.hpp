#pragma once
// The render pipeline of `formflight render`: three stages that overlap.
//
//   simulation thread          GL thread (the caller's)                  encoder thread
//   SnapshotProducer ──next()──► push · draw · overlay · read_rgba ──ready──► FrameSink::write
//                                      ▲                                     │ (VideoWriter: swscale
//                                      └──────────────── free ◄──────────────┘  RGBA -> yuv420p, x264)
//
// Frame buffers (width * height * 4 bytes each) are allocated once and circulate between the GL
// thread and the encoder through two bounded queues (`free`, `ready`), so nothing is allocated per
// frame and at most `frame_buffers` frames are in flight: when the encoder is slower, the GL thread
// waits for a free buffer (and the simulation thread, further back, for room in its own queue).
//
// The GL stage runs on the thread that calls run(), which must be the thread that created the GL
// context (an EGL context is current on one thread at a time) and is where an overlay (Dear ImGui)
// lives. The sinks get the same frames in the same order as a sequential loop, so the output is
// the same bytes (libx264 with a fixed thread count is deterministic); `sequential` runs exactly
// that loop, as the reference.
//
// Errors: the first exception of the GL stage or the encoder stage aborts both queues, so neither
// side can wait forever; run() joins the encoder thread and rethrows it. The sink is then left
// unfinished, and its destructor removes what it had not completed (the writers use temporary
// names). The simulation thread stops when its SnapshotProducer is destroyed.
#include <cstddef>
#include <functional>
#include <limits>
#include <string>

#include "app/frames/frame_sink.hpp"
#include "app/frames/snapshot_producer.hpp"
#include "render/frame_renderer.hpp"

namespace ff {

class VideoWriter;

// Thread settings of the pipeline, chosen by measurement on a 2-core machine without a GPU
// (docs/PERFORMANCE.md, "Rendering and encoding"): x264 frame threads for VideoWriter, and
// llvmpipe's rasteriser threads (Mesa's LP_NUM_THREADS).
inline constexpr int kEncoderThreads = 2;
inline constexpr int kLlvmpipeThreads = 2;
// Sets LP_NUM_THREADS to kLlvmpipeThreads unless the environment already sets it (a user's
// choice wins). Mesa reads it when the first GL context of the process is made, so call this
// before make_gl_context.
void use_render_thread_defaults();

// How many snapshots to take per frame (>= 1) so that neighbouring ones are at most 1.8 degrees
// of orbital arc apart on every satellite's initial orbit (at its perigee), under the 3D trail's
// 2-degree bound between vertices (render/orbit_trail.hpp), whatever the time per frame; the
// first of each group is the frame. time_per_frame_tu > 0; initial: the formation at t = 0.
// feed_tu: the trails' length; states older than that before a frame never reach its trails, so
// the snapshots need only cover min(time_per_frame_tu, feed_tu) (trail_snapshot_time).
long long trail_snapshots_per_frame(const FormationState& initial, double time_per_frame_tu,
                                    double feed_tu = std::numeric_limits<double>::infinity());

// The time of snapshot i (1..per_frame - 1) between a frame at t0 and the next, span_tu <= feed_tu
// later: t0 + i span_tu / per_frame; where the frames are further apart, evenly over the last
// feed_tu before the next frame instead: t0 + span_tu - (per_frame - i) feed_tu / per_frame.
double trail_snapshot_time(double t0, double span_tu, long long i, long long per_frame, double feed_tu);

// Where the time goes, summed over one run (steady_clock wall time, seconds) with CPU times
// (CLOCK_THREAD_CPUTIME_ID per thread, getrusage for the process).
struct PipelineStats {
  long long frames = 0;     // frames written
  long long snapshots = 0;  // snapshots pushed into the renderer (trail samples included)
  double wall_s = 0.0;      // run(), from the first snapshot to the finished output
  double cpu_s = 0.0;       // process CPU time (user + system, all threads: simulation, GL, llvmpipe, encoder)
  // GL thread.
  double sim_wait_s = 0.0;     // waiting in SnapshotProducer::next()
  double push_s = 0.0;         // FrameRenderer::push: trails, Hill panel, camera
  double draw_s = 0.0;         // FrameRenderer::draw: issuing the frame's GL commands
  double overlay_s = 0.0;      // the overlay hook
  double buffer_wait_s = 0.0;  // waiting for a free frame buffer (the encoder is behind)
  double readback_s = 0.0;     // FrameRenderer::read_rgba: llvmpipe finishes rasterising, glReadPixels, row flip
  double gl_thread_cpu_s = 0.0;
  // Encoder thread (the GL thread in sequential mode).
  double frame_wait_s = 0.0;  // waiting for the next drawn frame (the GL side is behind)
  double convert_s = 0.0;     // RGBA -> yuv420p in the VideoWriter (0 without one)
  double encode_s = 0.0;      // the sinks' write() and finish() without the conversion: x264, muxing, PNG
  double encoder_thread_cpu_s = 0.0;
};

// One line: frames, fps, CPU per frame, and ms per frame of each stage, e.g.
// "render stats: 300 frames, 41.2 fps, CPU 44.1 ms/frame | GL: sim wait 0.10, push 0.52, ...".
std::string format_stats(const PipelineStats& stats);

struct PipelineOptions {
  // Every snapshots_per_frame-th snapshot (the first one included) becomes a frame; the others
  // only extend the trails. >= 1.
  long long snapshots_per_frame = 1;
  // When set, instead: whether snapshot k (0-based, in order) is a frame (a replay's snapshot
  // counts per frame follow its time-scale: SnapshotProducer::is_frame_index).
  std::function<bool(long long)> is_frame;
  // Frames in flight between the GL thread and the encoder, >= 1. Four absorb the jitter of a
  // shared machine; each costs width * height * 4 bytes (3.7 MB at 1280x720).
  std::size_t frame_buffers = 4;
  // The reference loop: draw, read back and encode one frame after the other on the calling thread.
  bool sequential = false;
  // The VideoWriter among the sinks, if any: its conversion time is reported apart from encoding.
  const VideoWriter* video = nullptr;
};

class RenderPipeline {
 public:
  using SnapshotHook = std::function<void(const Snapshot&)>;
  using FrameDone = std::function<void(const Snapshot&, long long frames_drawn)>;

  // The producer, renderer and sink must outlive the pipeline; sink.width_px() and height_px()
  // must equal the renderer's (else std::invalid_argument).
  RenderPipeline(SnapshotProducer& producer, render::FrameRenderer& renderer, FrameSink& sink, PipelineOptions options);
  RenderPipeline(const RenderPipeline&) = delete;
  RenderPipeline& operator=(const RenderPipeline&) = delete;

  // Called on the GL thread for each frame between FrameRenderer::draw() and read_rgba(), with the
  // renderer's framebuffer bound (see FrameRenderer): the overlay draws here.
  void set_overlay(SnapshotHook overlay) { overlay_ = std::move(overlay); }
  // Called with every snapshot that is not a frame (the trail states between frames), after the
  // renderer has it: the overlay's strip chart takes them (Overlay::add_sample).
  void set_sample_hook(SnapshotHook hook) { sample_hook_ = std::move(hook); }
  // Called on the GL thread after each frame is handed to the encoder, with the number of frames
  // drawn so far (progress, diagnostics at the frame times).
  void set_frame_done(FrameDone done) { frame_done_ = std::move(done); }

  // Runs until the producer has no more snapshots, then finishes the sink. Returns the number of
  // frames written. Throws the first failure of any stage after stopping the others (see above).
  // Call once.
  long long run();
  const PipelineStats& stats() const { return stats_; }

 private:
  long long run_sequential();
  long long run_overlapped();
  // Pushes snapshots until the next frame's snapshot has been pushed; false at the end.
  bool advance_to_frame(Snapshot& frame);
  void draw_frame(const Snapshot& frame);

  SnapshotProducer& producer_;
  render::FrameRenderer& renderer_;
  FrameSink& sink_;
  PipelineOptions options_;
  SnapshotHook overlay_;
  SnapshotHook sample_hook_;
  FrameDone frame_done_;
  PipelineStats stats_;
  bool ran_ = false;
};

}  // namespace ff

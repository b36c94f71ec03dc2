#include "app/replay/replay_runner.hpp"

#include <algorithm>
#include <deque>
#include <map>
#include <memory>

#include "app/frames/png_sequence_writer.hpp"
#include "app/frames/render_pipeline.hpp"
#include "app/frames/snapshot_producer.hpp"
#include "app/frames/video_writer.hpp"
#include "app/io/progress.hpp"
#include "app/io/state_hash.hpp"
#include "app/replay/replay_parameters.hpp"
#include "app/replay/replay_recorder.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/overlay.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

namespace fs = std::filesystem;
using Kind = ReplayStatement::Kind;

bool is_video(const fs::path& p) { return p.extension() == ".mp4"; }
fs::path snapshot_folder(const fs::path& out) { return is_video(out) ? out.parent_path() : out; }

// Every frame on its way to the output: its image hash, and the snapshots taken of it. On a
// resume, the frames already on disk are only hashed and checked (ReplayRunOptions::resume_from).
class FrameTap final : public FrameSink {
 public:
  FrameTap(std::unique_ptr<FrameSink> inner, std::map<long long, std::vector<fs::path>> snapshots,
           const ReplayRunOptions& options)
      : inner_(std::move(inner)), snapshots_(std::move(snapshots)), options_(options) {}
  void write(const std::uint8_t* rgba) override {
    const std::size_t bytes = static_cast<std::size_t>(width_px()) * height_px() * 4;
    hashes_.push_back(image_hash({rgba, bytes}));
    if (frames_ < options_.resume_from) {
      const auto q = static_cast<std::size_t>(frames_);
      if (q >= options_.resume_image_hashes.size() || options_.resume_image_hashes[q] != hashes_.back())
        throw ReplayDiverged("replay diverged at frame " + std::to_string(frames_) +
                             ": the resumed run draws another image than the one written before the checkpoint");
      ++frames_;
      if (options_.frame_written) options_.frame_written(frames_, hashes_);
      return;
    }
    if (const auto it = snapshots_.find(frames_); it != snapshots_.end())
      for (const fs::path& path : it->second) write_png(path, width_px(), height_px(), rgba);
    inner_->write(rgba);
    ++frames_;
    if (options_.frame_written) options_.frame_written(frames_, hashes_);
  }
  void finish() override { inner_->finish(); }
  long long frames_written() const override { return frames_; }
  int width_px() const override { return inner_->width_px(); }
  int height_px() const override { return inner_->height_px(); }
  const std::vector<std::uint64_t>& hashes() const { return hashes_; }

 private:
  std::unique_ptr<FrameSink> inner_;
  std::map<long long, std::vector<fs::path>> snapshots_;
  const ReplayRunOptions& options_;
  std::vector<std::uint64_t> hashes_;
  long long frames_ = 0;
};

// A drag in progress: pointer moves along the widget, one per frame. The widget is found again by
// name each frame, so that a drag goes on along it when a layout change moves it.
struct Drag {
  std::string widget;
  render::WidgetRect rect;
  double from = 0.0, to = 0.0;
  long long start = 0, frames = 1;
};

void apply_view(const ReplayStatement& s, render::RenderSettings& v) {
  const ReplayParameter p = *find_replay_parameter(s.name);
  switch (p.kind) {
    case ReplayParameterKind::camera_target:
      v.camera_target = s.value == "earth" ? render::CameraTarget::earth : render::CameraTarget::formation;
      break;
    case ReplayParameterKind::camera_azimuth: v.camera_azimuth_deg = s.number; break;
    case ReplayParameterKind::camera_elevation: v.camera_elevation_deg = s.number; break;
    case ReplayParameterKind::camera_zoom: v.camera_zoom = s.number; break;
    case ReplayParameterKind::layout:
      v.hill_layout = s.value == "split" ? render::HillLayout::split : render::HillLayout::inset;
      break;
    case ReplayParameterKind::hill_centre:
      v.hill_centre = s.value == "barycentre" ? render::HillCentre::barycentre : render::HillCentre::satellite1;
      break;
    case ReplayParameterKind::orbit_rings:
      v.orbit_rings = render::orbit_rings_named(s.value).value_or(render::OrbitRings::automatic);
      break;
    case ReplayParameterKind::view_switch: v.*p.layer->layer = s.value == "on"; break;
    default: break;
  }
}

bool is_view(const std::string& name) {
  const ReplayParameterKind k = find_replay_parameter(name)->kind;
  return k == ReplayParameterKind::camera_target || k == ReplayParameterKind::camera_azimuth ||
         k == ReplayParameterKind::camera_elevation || k == ReplayParameterKind::camera_zoom ||
         k == ReplayParameterKind::layout || k == ReplayParameterKind::hill_centre ||
         k == ReplayParameterKind::orbit_rings || k == ReplayParameterKind::view_switch;
}

bool is_sim(const std::string& name) {
  const ReplayParameterKind k = find_replay_parameter(name)->kind;
  return k == ReplayParameterKind::thrust_epsilon || k == ReplayParameterKind::thrust_power ||
         k == ReplayParameterKind::thruster || k == ReplayParameterKind::gravity;
}

// The change a `set` or `applied` of a simulation parameter makes from `state` (which it updates).
ParameterChange change_of(const std::string& name, const std::string& value, double number,
                          ReplayParameterState& state) {
  const ReplayParameter p = *find_replay_parameter(name);
  ParameterChange c;
  switch (p.kind) {
    case ReplayParameterKind::thrust_epsilon: c.thrust_terms = std::vector<PowerTerm>{{state.power, number}}; break;
    case ReplayParameterKind::thrust_power: c.thrust_terms = std::vector<PowerTerm>{{number, state.epsilon}}; break;
    case ReplayParameterKind::thruster:
      c.thrusters.push_back({static_cast<std::size_t>(p.satellite - 1), value == "on"});
      break;
    case ReplayParameterKind::gravity:
      c.gravity = value == "point" ? GravityKind::point : value == "j2" ? GravityKind::j2 : GravityKind::harmonics;
      break;
    default: break;
  }
  state.apply(c);
  return c;
}

// Folds `next` into `into` (later parts win, as Simulation::apply would apply them in turn).
void merge(ParameterChange& into, const ParameterChange& next) {
  if (next.thrust_terms) into.thrust_terms = next.thrust_terms;
  into.thrusters.insert(into.thrusters.end(), next.thrusters.begin(), next.thrusters.end());
  if (next.gravity) into.gravity = next.gravity;
}

std::string statement_line(const ReplayStatement& s) {
  switch (s.kind) {
    case Kind::set: return "set " + s.name + " " + s.value;
    case Kind::pause: return "pause";
    case Kind::resume: return "resume";
    case Kind::snapshot: return "snapshot " + quoted(s.text);
    case Kind::chapter: return "chapter " + quoted(s.text);
    default: return "";
  }
}

std::string widget_list(const render::Overlay& overlay) {
  std::string out;
  for (const std::string& p : overlay.widget_paths()) out += (out.empty() ? "" : ", ") + quoted(p);
  return out;
}

}  // namespace

void check_replay_outputs(const ReplayTimeline& tl, const ReplayRunOptions& o) {
  if (o.force) return;
  const auto fail = [](const fs::path& p) {
    throw ReplayError(p.string(), 0, 0, "output exists (use --force to overwrite)");
  };
  std::error_code ec;
  if (fs::exists(o.out / "checkpoint.ffck", ec))
    throw ReplayError(o.out.string(), 0, 0,
                      "holds an interrupted replay (continue with: formflight replay --resume " + o.out.string() +
                          ", or start again with --force)");
  if (fs::exists(o.out, ec) && (is_video(o.out) || !fs::is_directory(o.out) || !fs::is_empty(o.out))) fail(o.out);
  if (!o.frames_dir.empty() && fs::exists(o.frames_dir, ec) && !fs::is_empty(o.frames_dir)) fail(o.frames_dir);
  if (!o.record.empty() && fs::exists(o.record, ec)) fail(o.record);
  for (const auto& [q, f] : tl.at)
    for (const ReplayStatement& s : f.statements)
      if (s.kind == Kind::snapshot && fs::exists(snapshot_folder(o.out) / (s.text + ".png"), ec))
        fail(snapshot_folder(o.out) / (s.text + ".png"));
}

namespace {

// The state of a replay being played, shared by the steps of a frame: the view in force, the
// recorder, the parameters in force, the frame clock (which the overlay's Time-scale slider may
// move), the overlay's recorded changes still to be matched, the drags in progress.
struct ReplayPlay {
  // An overlay change of a recording, matched against what the overlay does by the end of its frame.
  struct Recorded {
    long long frame;
    const ReplayStatement* applied;
  };

  ReplayPlay(const ReplayTimeline& timeline, const ReplayRunOptions& options, ReplayResult& out)
      : tl(timeline),
        o(options),
        result(out),
        h(timeline.script.header),
        recorder({h.scenario, h.width_px, h.height_px, h.fps, h.overlay, tl.initial_time_per_frame_tu, tl.frames,
                  std::nullopt}),
        state(ReplayParameterState::of(tl.setup.thrust, tl.setup.gravity, tl.setup.initial.size())),
        clock(tl.clock),
        scales(tl.time_scale) {
    view.width_px = h.width_px;
    view.height_px = h.height_px;
    for (const ReplayStatement& st : frame_at(0).statements)
      if (st.kind == Kind::set && is_view(st.name)) apply_view(st, view);
    for (const auto& [q, f] : tl.at)
      for (const ReplayStatement& st : f.overlay_applied) recorded.push_back({q, &st});
  }

  const ReplayFrame& frame_at(long long q) const {
    const auto it = tl.at.find(q);
    return it == tl.at.end() ? empty_frame : it->second;
  }

  // Statements of frame q: recorded, and the simulation sets folded into one change (after the
  // overlay's change of the previous frame, `before`).
  ParameterChange script_changes(long long q, ParameterChange before) {
    const ReplayFrame& f = frame_at(q);
    for (std::size_t i = 0; i < f.statements.size(); ++i) {
      const ReplayStatement& st = f.statements[i];
      const std::string line = statement_line(st);
      if (line.empty()) continue;
      recorder.statement(q, line);
      if (st.kind != Kind::set) continue;
      if (f.echo[i] && f.echo[i]->value != st.value)
        throw ReplayDiverged("replay diverged at frame " + std::to_string(q) + ": " + f.echo[i]->at.file + ":" +
                             std::to_string(f.echo[i]->at.line) + " records applied " + st.name + " " +
                             f.echo[i]->value + " but the set gives " + st.value);
      recorder.applied(q, st.name, st.value);
      if (is_sim(st.name)) merge(before, change_of(st.name, st.value, st.number, state));
    }
    return before;
  }

  // Trail snapshots per frame: as live mode, from the time per frame in force (a pause keeps it).
  std::vector<long long> trail_counts(const std::vector<double>& rates_tu) const {
    std::vector<long long> counts;
    for (long long q = 0; q < tl.frames; ++q)
      counts.push_back(trail_snapshots_per_frame(tl.setup.initial, rates_tu[q], view.trail_length_tu));
    return counts;
  }

  // The view, chapter and time-scale of frame q.
  void frame_view(long long q) {
    bool changed = false;
    for (const auto& [name, value] : overlay_view) {  // the "View" checkboxes of frame q - 1
      ReplayStatement st;
      st.name = name;
      st.value = value;
      apply_view(st, view);
      changed = true;
    }
    overlay_view.clear();
    for (const ReplayStatement& st : frame_at(q).statements) {
      if (st.kind == Kind::set && is_view(st.name)) {
        apply_view(st, view);
        changed = true;
      }
      if (st.kind == Kind::chapter && overlay) overlay->set_chapter(st.text);
    }
    if (changed && q > 0) {
      renderer->set_view(view);
      if (overlay) overlay->set_area(renderer->view_rect(), renderer->hill_panel_rect());
    }
    if (changed && overlay) overlay->set_view_layers(view);
    if (overlay && q > 0 && scales[q] != scales[q - 1]) {
      overlay->set_time_scale(scales[q]);
      overlay_scale = overlay->time_scale();
    }
  }

  // Frame q's input statements fed to the overlay (clicks and drags at their widgets' places).
  void feed_input(long long q) {
    const auto feed = [&](const render::InputEvent& e) {
      overlay->feed(e);
      recorder.input(q, e);
    };
    for (const ReplayStatement& st : frame_at(q).statements) {
      if (st.kind == Kind::input) feed(st.event);
      if (st.kind != Kind::click && st.kind != Kind::drag) continue;
      const auto rect = overlay->widget_rect(st.text);
      if (!rect)
        st.at.fail("no widget \"" + st.text + "\" on screen in frame " + std::to_string(q - 1) +
                   "; widgets: " + widget_list(*overlay));
      if (rect->x_min < 0.0f || rect->y_min < 0.0f || rect->x_max > static_cast<float>(view.width_px) ||
          rect->y_max > static_cast<float>(view.height_px))
        st.at.fail("widget \"" + st.text + "\" reaches outside the " + std::to_string(view.width_px) + "x" +
                   std::to_string(view.height_px) + " frame in frame " + std::to_string(q - 1) +
                   " (its window is taller than the frame: close a header such as \"Thrusters\" first, or use a "
                   "larger size)");
      result.targets.push_back({q, st.text, *rect});
      if (st.kind == Kind::click) {
        feed(render::InputEvent::move(std::floor(rect->centre_x()), std::floor(rect->centre_y())));
        feed(render::InputEvent::press(render::MouseButton::left));
        feed(render::InputEvent::release(render::MouseButton::left));
      } else {
        drags.push_back({st.text, *rect, st.number, st.number_end, q, st.frames});
        feed(render::InputEvent::move(rect->slider_x(st.number), std::floor(rect->centre_y())));
        feed(render::InputEvent::press(render::MouseButton::left));
      }
    }
    for (auto it = drags.begin(); it != drags.end();) {
      const long long j = q - it->start;
      if (const auto moved = overlay->widget_rect(it->widget)) it->rect = *moved;
      if (j >= 1) {
        const double f = it->from + (it->to - it->from) * (static_cast<double>(j) / static_cast<double>(it->frames));
        feed(
            render::InputEvent::move(it->rect.slider_x(j == it->frames ? it->to : f), std::floor(it->rect.centre_y())));
        if (j == it->frames) {
          feed(render::InputEvent::release(render::MouseButton::left));
          it = drags.erase(it);
          continue;
        }
      }
      ++it;
    }
  }

  // The overlay's values changed in frame q: recorded, or (a recording) matched against the
  // recording's next change.
  void match_overlay_values(long long q, const std::vector<std::pair<std::string, std::string>>& values) {
    for (const auto& [name, value] : values) {
      result.overlay_applied.push_back("frame " + std::to_string(q) + ": applied " + name + " " + value);
      if (!tl.recording) {
        recorder.overlay_applied(q, name, value);
        continue;
      }
      const ReplayStatement* expected = recorded.empty() ? nullptr : recorded.front().applied;
      if (!expected || expected->name != name || expected->value != value)
        throw ReplayDiverged(
            "replay diverged at frame " + std::to_string(q) + ": the overlay applied " + name + " " + value +
            (!expected ? std::string(", and the recording has no further change")
                       : ", the recording's next change is applied " + expected->name + " " + expected->value + " (" +
                             expected->at.file + ":" + std::to_string(expected->at.line) + ")"));
      recorded.pop_front();
    }
  }

  // A recording: every recorded change of frames up to q was made; the recorded values are what
  // is applied at the next frame.
  ParameterChange recorded_changes(long long q) {
    if (!recorded.empty() && recorded.front().frame <= q) {
      const ReplayStatement& st = *recorded.front().applied;
      throw ReplayDiverged("replay diverged at frame " + std::to_string(recorded.front().frame) +
                           ": the recording applies " + st.name + " " + st.value + " (" + st.at.file + ":" +
                           std::to_string(st.at.line) + ") but the overlay made no such change");
    }
    ParameterChange next;
    for (const ReplayStatement& st : frame_at(q).overlay_applied) {
      recorder.overlay_applied(q, st.name, st.value);
      if (is_view(st.name)) overlay_view.emplace_back(st.name, st.value);
      else merge(next, change_of(st.name, st.value, st.number, state));
    }
    return next;
  }

  // After frame q's overlay: the simulation changes of frame q + 1, then release it.
  void end_of_frame(long long q, const std::optional<ParameterChange>& made) {
    ParameterChange next;
    std::vector<std::pair<std::string, std::string>> values;
    if (made) values = applied_values(*made, state);
    std::optional<double> new_scale;
    if (overlay && overlay->time_scale() != overlay_scale) {
      new_scale = overlay_scale = overlay->time_scale();
      values.emplace_back("time-scale", shortest_number(*new_scale));
    }
    std::vector<std::pair<std::string, std::string>> view_values;
    if (const std::optional<render::ViewLayers> layers = overlay ? overlay->view_change() : std::nullopt)
      view_values = view_layer_values(view, *layers);
    values.insert(values.end(), view_values.begin(), view_values.end());
    match_overlay_values(q, values);
    if (!tl.recording) {
      overlay_view = std::move(view_values);
      if (made) {
        state.apply(*made);
        next = *made;
      }
      if (new_scale && q + 1 < tl.frames) {
        clock.set_time_scale(q + 1, *new_scale);
        clock.compute();
        scales.assign(clock.scales().begin(), clock.scales().begin() + tl.frames);
        if (q + 2 < tl.frames)
          producer->retime(q + 2, {clock.times().begin(), clock.times().begin() + tl.frames},
                           trail_counts(clock.rates()));
      }
    } else {
      next = recorded_changes(q);
    }
    if (q + 1 < tl.frames) {
      ParameterChange c = script_changes(q + 1, std::move(next));
      if (!c.empty()) producer->schedule(producer->frame_index(q + 1), std::move(c));
      producer->open_frame(q + 1);
    }
  }

  const ReplayTimeline& tl;
  const ReplayRunOptions& o;
  ReplayResult& result;
  const ReplayHeader& h;
  const ReplayFrame empty_frame{};
  render::RenderSettings view;
  ReplayRecorder recorder;
  ReplayParameterState state;
  // The frame times and time-scales, which the overlay's Time-scale slider changes (from the frame
  // after the one it moved in) unless this is a recording, whose recorded values are in already.
  ReplayFrameClock clock;
  std::vector<double> scales;
  double overlay_scale = 0.0;
  std::deque<Recorded> recorded;
  std::vector<Drag> drags;
  // The view.* changes the overlay's "View" checkboxes made in a frame, for the next frame's view.
  std::vector<std::pair<std::string, std::string>> overlay_view;
  render::FrameRenderer* renderer = nullptr;
  render::Overlay* overlay = nullptr;
  SnapshotProducer* producer = nullptr;
};

// The frame sinks of the replay's outputs (the MP4 or PNG folder of --out, --frames-dir), behind
// the tap that hashes every frame and writes the snapshots.
std::unique_ptr<FrameTap> replay_sinks(const ReplayTimeline& tl, const ReplayRunOptions& o,
                                       const render::RenderSettings& view, const VideoWriter*& video) {
  std::map<long long, std::vector<fs::path>> snapshots;
  for (const auto& [q, f] : tl.at)
    for (const ReplayStatement& s : f.statements)
      if (s.kind == Kind::snapshot) snapshots[q].push_back(snapshot_folder(o.out) / (s.text + ".png"));
  std::vector<std::unique_ptr<FrameSink>> sinks;
  const int w = view.width_px, h = view.height_px;
  if (is_video(o.out)) {
    if (o.out.has_parent_path()) fs::create_directories(o.out.parent_path());
    auto writer =
        std::make_unique<VideoWriter>(o.out, w, h, FrameRate(tl.script.header.fps), o.crf, o.preset, kEncoderThreads);
    video = writer.get();
    sinks.push_back(std::move(writer));
  } else {
    fs::create_directories(o.out);
    sinks.push_back(std::make_unique<PngSequenceWriter>(o.out, w, h, "frame_%06d.png", o.resume_from));
  }
  if (!o.frames_dir.empty()) {
    fs::create_directories(o.frames_dir);
    sinks.push_back(std::make_unique<PngSequenceWriter>(o.frames_dir, w, h, "frame_%06d.png", o.resume_from));
  }
  return std::make_unique<FrameTap>(std::make_unique<FrameSinks>(std::move(sinks)), std::move(snapshots), o);
}

}  // namespace

ReplayResult run_replay(const ReplayTimeline& tl, const ReplayRunOptions& o) {
  ReplayResult result;
  ReplayPlay play(tl, o, result);
  const ReplayHeader& h = tl.script.header;
  use_render_thread_defaults();
  auto context = render::make_gl_context(render::parse_gl_backend(o.gl), play.view.width_px, play.view.height_px);
  render::FrameRenderer renderer(*context, play.view, render::default_render_assets());
  play.renderer = &renderer;
  for (const auto& w : renderer.warnings()) result.warnings.push_back(w);
  std::unique_ptr<render::Overlay> overlay;
  if (h.overlay) {
    overlay =
        std::make_unique<render::Overlay>(*context,
                                          render::OverlaySettings{play.view.width_px, play.view.height_px,
                                                                  static_cast<double>(h.fps), tl.time_scale.front()},
                                          render::default_render_assets());
    for (const auto& w : overlay->warnings()) result.warnings.push_back(w);
    play.overlay = overlay.get();
    play.overlay_scale = overlay->time_scale();
    overlay->set_area(renderer.view_rect(), renderer.hill_panel_rect());
    overlay->set_view_layers(play.view);
  }
  play.frame_view(0);
  const VideoWriter* video = nullptr;
  std::unique_ptr<FrameTap> tap = replay_sinks(tl, o, play.view, video);

  std::vector<ScheduledChange> first;
  if (ParameterChange c = play.script_changes(0, {}); !c.empty()) first.push_back({0, std::move(c)});
  SnapshotProducer producer(tl.setup, tl.frame_times_tu, play.trail_counts(tl.clock.rates()),
                            SnapshotProducer::kDefaultCapacity, first, true, play.view.trail_length_tu);
  play.producer = &producer;
  producer.open_frame(0);
  Progress progress("replay " + tl.script.file.filename().string(), static_cast<double>(tl.frames), "frames", o.quiet);

  PipelineOptions pipeline_options;
  pipeline_options.is_frame = [&producer](long long k) { return producer.is_frame_index(k); };
  pipeline_options.sequential = o.sequential;
  pipeline_options.video = video;
  RenderPipeline pipeline(producer, renderer, *tap, pipeline_options);
  long long drawn_frame = 0;  // the frame being drawn
  if (overlay) {
    pipeline.set_overlay([&](const Snapshot& snapshot) {
      overlay->push(snapshot);
      play.feed_input(drawn_frame);
      play.end_of_frame(drawn_frame, overlay->draw(renderer.framebuffer()));
    });
    pipeline.set_sample_hook([&](const Snapshot& snapshot) { overlay->add_sample(snapshot); });
  }
  pipeline.set_frame_done([&](const Snapshot& snapshot, long long drawn) {
    if (!overlay) play.end_of_frame(drawn - 1, std::nullopt);
    result.frames.push_back({state_hash(snapshot), 0});
    result.final_sim = result.frames.back().sim;
    drawn_frame = drawn;
    if (drawn < tl.frames) play.frame_view(drawn);
    progress.update(static_cast<double>(drawn));
  });
  const long long written = pipeline.run();
  const auto& image_hashes = tap->hashes();
  for (std::size_t q = 0; q < result.frames.size() && q < image_hashes.size(); ++q)
    result.frames[q].image = image_hashes[q];
  result.status = producer.status();
  progress.finish(o.quiet ? "" : "wrote " + std::to_string(written) + " frames to " + o.out.string());
  result.recording = play.recorder.text(o.record.empty() ? fs::path(".") : o.record.parent_path());
  if (!o.record.empty()) play.recorder.write(o.record);
  return result;
}

std::string hash_lines(const ReplayResult& result) {
  std::string out;
  for (std::size_t q = 0; q < result.frames.size(); ++q)
    out += "frame " + std::to_string(q) + " sim " + hash_hex(result.frames[q].sim) + " image " +
           hash_hex(result.frames[q].image) + "\n";
  out += "final sim " + hash_hex(result.final_sim) + "\n";
  return out;
}

}  // namespace ff

#include "app/live/live_session.hpp"

#include <chrono>
#include <cmath>
#include <deque>
#include <optional>
#include <stdexcept>
#include <thread>

#include "app/frames/frame_size.hpp"
#include "app/frames/render_pipeline.hpp"
#include "app/io/atomic_file.hpp"
#include "app/io/number_format.hpp"
#include "app/io/state_hash.hpp"
#include "app/live/live_pacer.hpp"
#include "app/live/live_producer.hpp"
#include "app/replay/replay_parameters.hpp"
#include "app/replay/replay_recorder.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "render/frame_renderer.hpp"
#include "render/gl_context.hpp"
#include "render/overlay.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

// Input waiting in the overlay's queue beyond which the inbox is left alone (and fills, so POSTs
// get 503): a person's input never comes that fast, a flood is refused instead of queued.
constexpr std::size_t kMaxQueuedEvents = 256;

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

}  // namespace

struct LiveSession::Impl {
  LiveSessionOptions options;
  Scenario scenario;
  SimulationSetup setup;
  render::RenderSettings settings;
  double time_scale = 0.0;
  std::unique_ptr<render::GlContext> context;
  std::unique_ptr<render::FrameRenderer> renderer;
  std::unique_ptr<render::Overlay> overlay;
  std::unique_ptr<LiveProducer> producer;
  std::unique_ptr<ReplayRecorder> recorder;
  ReplayParameterState recorded_state;  // the parameters in force, for the recording's `applied` lines
  std::unique_ptr<AtomicFile> hash_log;
  LiveFrameSlot frames;
  LiveInbox inbox;
  LiveStateBoard state;
  std::function<void(const LiveFrame&)> hook;

  explicit Impl(const LiveSessionOptions& o) : options(o), frames(o.jpeg_quality) {}

  // The `applied` lines of a change the overlay made while drawing frame q, as `formflight replay`
  // writes them (applied_values: thrust.epsilon / thrust.power as changed, thruster.K, gravity;
  // then time-scale).
  void record_change(long long q, const LiveChange& change) {
    if (change.parameters) {
      for (const auto& [name, value] : applied_values(*change.parameters, recorded_state))
        recorder->overlay_applied(q, name, value);
      recorded_state.apply(*change.parameters);
    }
    if (change.time_scale) recorder->overlay_applied(q, "time-scale", shortest_number(*change.time_scale));
  }

  std::string state_json(const LiveFrameSnapshots& f, std::uint64_t input_seq) const {
    const Snapshot& s = f.snapshot;
    std::string j = "{\"frame\":" + std::to_string(f.frame) + ",\"t_tu\":" + format_number(s.t_tu) +
                    ",\"t_days\":" + format_number(s.t_tu * units::time_unit_s / 86400.0) +
                    ",\"time_scale\":" + format_number(s.time_scale) + ",\"input_seq\":" + std::to_string(input_seq);
    if (s.thrust_terms.size() == 1)
      j += ",\"epsilon\":" + format_number(s.thrust_terms[0].coefficient) +
           ",\"power\":" + format_number(s.thrust_terms[0].power);
    j += ",\"thrust_terms\":[";
    for (std::size_t i = 0; i < s.thrust_terms.size(); ++i)
      j += std::string(i ? "," : "") + "[" + format_number(s.thrust_terms[i].coefficient) + "," +
           format_number(s.thrust_terms[i].power) + "]";
    j += "],\"thrusters\":[";
    for (std::size_t i = 0; i < s.has_thruster.size(); ++i)
      j += std::string(i ? "," : "") + (s.has_thruster[i] ? "true" : "false");
    j += std::string("],\"gravity\":\"") + to_string(s.gravity) + "\",\"width\":" + std::to_string(settings.width_px) +
         ",\"height\":" + std::to_string(settings.height_px) + ",\"widgets\":{";
    bool first = true;
    for (const std::string& path : overlay->widget_paths()) {
      const auto r = overlay->widget_rect(path);
      if (!r) continue;
      j += std::string(first ? "" : ",") + json_string(path) + ":[" + format_number(r->x_min) + "," +
           format_number(r->y_min) + "," + format_number(r->x_max) + "," + format_number(r->y_max) + "," +
           format_number(r->track_x_min) + "," + format_number(r->track_x_max) + "]";
      first = false;
    }
    return j + "}}";
  }
};

LiveSession::LiveSession(const LiveSessionOptions& o) : impl_(std::make_unique<Impl>(o)) {
  Impl& m = *impl_;
  // Whole numbers only: a recording's `fps` is one (docs/REPLAY.md), and its frame times are
  // computed from it exactly as here.
  if (!(o.fps >= 1.0 && o.fps <= 120.0) || o.fps != std::floor(o.fps))
    throw std::invalid_argument("--fps must be a whole number 1..120");
  if (o.jpeg_quality < 1 || o.jpeg_quality > 100) throw std::invalid_argument("--jpeg-quality must be 1..100");
  m.scenario = load_scenario(o.scenario_path, asset_directory());
  m.setup = simulation_setup(m.scenario);
  std::tie(m.settings.width_px, m.settings.height_px) = parse_frame_size(o.size);
  static_cast<render::ViewLayers&>(m.settings) = o.layers;
  // By default the scenario's whole run takes a minute of wall time.
  m.time_scale = o.time_scale > 0.0 ? o.time_scale : m.scenario.run.duration_tu * units::time_unit_s / 60.0;
  if (!std::isfinite(m.time_scale)) throw std::invalid_argument("bad --time-scale");
  use_render_thread_defaults();
  m.context = render::make_gl_context(render::parse_gl_backend(o.gl), m.settings.width_px, m.settings.height_px);
  m.renderer = std::make_unique<render::FrameRenderer>(*m.context, m.settings, render::default_render_assets());
  m.overlay = std::make_unique<render::Overlay>(
      *m.context, render::OverlaySettings{m.settings.width_px, m.settings.height_px, o.fps, m.time_scale},
      render::default_render_assets());
  m.overlay->set_area(m.renderer->view_rect(), m.renderer->hill_panel_rect());
  m.overlay->set_view_layers(o.layers);
  if (!o.record.empty()) {
    m.recorder = std::make_unique<ReplayRecorder>(
        ReplayRecordingHeader{o.scenario_path, m.settings.width_px, m.settings.height_px, static_cast<int>(o.fps), true,
                              LiveProducer::frame_tu(m.time_scale, o.fps), 0, m.time_scale});
    m.recorded_state = ReplayParameterState::of(m.setup.thrust, m.setup.gravity, m.setup.initial.size());
    // Layers other than the defaults, as a replay's sets at frame 0 (with their `applied` echo).
    for (const auto& [name, value] : view_layer_values(render::ViewLayers{}, o.layers)) {
      m.recorder->statement(0, "set " + name + " " + value);
      m.recorder->applied(0, name, value);
    }
  }
  if (!o.hash_log.empty()) m.hash_log = std::make_unique<AtomicFile>(o.hash_log);
  m.producer = std::make_unique<LiveProducer>(m.setup, o.fps, m.time_scale);
}

LiveSession::~LiveSession() = default;

LiveFrameSlot& LiveSession::frames() { return impl_->frames; }
LiveInbox& LiveSession::inbox() { return impl_->inbox; }
const LiveStateBoard& LiveSession::state() const { return impl_->state; }
int LiveSession::width_px() const { return impl_->settings.width_px; }
int LiveSession::height_px() const { return impl_->settings.height_px; }
std::optional<render::WidgetRect> LiveSession::widget_rect(std::string_view path) const {
  return impl_->overlay->widget_rect(path);
}
void LiveSession::set_frame_hook(std::function<void(const LiveFrame&)> hook) { impl_->hook = std::move(hook); }

LiveSessionResult LiveSession::run(const std::atomic<bool>& stop) {
  Impl& m = *impl_;
  LiveSessionResult result;
  const double start_s = seconds_now();
  LivePacer pacer(m.options.fps, start_s);
  render::InputQueue queue;
  std::deque<std::uint64_t> queued_seqs;  // the request of each event in `queue`
  std::uint64_t delivered_seq = 0;
  double requested_time_scale = m.overlay->time_scale();
  std::uint64_t last_sim_hash = 0;
  for (long long q = 0; !stop.load(); ++q) {
    if (m.options.max_frames > 0 && q >= m.options.max_frames) break;
    for (double wait = pacer.wait_s(seconds_now()); wait > 0.0 && !stop.load(); wait = pacer.wait_s(seconds_now()))
      std::this_thread::sleep_for(std::chrono::duration<double>(std::min(wait, 0.05)));
    if (stop.load()) break;
    std::optional<LiveFrameSnapshots> f = m.producer->next();
    if (!f) break;
    for (const Snapshot& s : f->trail) {
      m.renderer->push(s);
      m.overlay->add_sample(s);
    }
    m.renderer->push(f->snapshot);
    m.overlay->push(f->snapshot);

    if (queue.pending() < kMaxQueuedEvents)
      for (LiveInbox::Entry& e : m.inbox.take_all()) {
        queue.push(std::move(e.event));
        queued_seqs.push_back(e.seq);
      }
    for (render::InputEvent& e : queue.take_frame()) {
      delivered_seq = queued_seqs.front();
      queued_seqs.pop_front();
      if (m.recorder) m.recorder->input(q, e);
      m.overlay->feed(std::move(e));
    }

    m.renderer->draw();
    LiveChange change;
    if (auto p = m.overlay->draw(m.renderer->framebuffer())) change.parameters = std::move(*p);
    if (m.overlay->time_scale() != requested_time_scale) {
      requested_time_scale = m.overlay->time_scale();
      change.time_scale = requested_time_scale;
    }
    // A "View" checkbox: the layers change from the next frame on, as in a replay.
    if (const std::optional<render::ViewLayers> layers = m.overlay->view_change()) {
      if (m.recorder)
        for (const auto& [name, value] : view_layer_values(m.settings, *layers))
          m.recorder->overlay_applied(q, name, value);
      static_cast<render::ViewLayers&>(m.settings) = *layers;
      m.renderer->set_view(m.settings);
    }
    if (change.parameters || change.time_scale) {
      const long long applied_at = m.producer->submit(q + 1, change);
      // Lockstep: the change lands on frame q + 1, which a recording says with an `applied` line
      // in frame q's block (docs/REPLAY.md, "Recordings").
      if (applied_at != q + 1)
        throw std::logic_error("live: a change of frame q landed on frame " + std::to_string(applied_at));
      if (m.recorder) m.record_change(q, change);
    }
    m.producer->finish_frame(q);

    std::shared_ptr<LiveFrame> frame = m.frames.buffer();
    m.renderer->read_rgba(frame->rgba);
    frame->frame = q;
    frame->input_seq = delivered_seq;
    frame->width_px = m.settings.width_px;
    frame->height_px = m.settings.height_px;
    last_sim_hash = state_hash(f->snapshot);
    if (m.hash_log)
      m.hash_log->write("frame " + std::to_string(q) + " sim " + hash_hex(last_sim_hash) + " image " +
                        hash_hex(image_hash(frame->rgba)) + "\n");
    m.state.set(m.state_json(*f, delivered_seq));
    m.frames.publish(frame);
    if (m.hook) m.hook(*frame);
    pacer.advance();
    result.frames = q + 1;
  }
  result.wall_s = seconds_now() - start_s;
  result.pacer_rebases = pacer.rebases();
  if (m.producer->status() != RunStatus::ok) {
    result.simulation_stopped = true;
    result.stop_reason = std::string(to_string(m.producer->status()));
  }
  m.producer->stop();
  m.frames.close();
  if (m.recorder) {
    m.recorder->set_frames(result.frames);
    m.recorder->write(m.options.record);
  }
  if (m.hash_log) {
    m.hash_log->write("final sim " + hash_hex(last_sim_hash) + "\n");
    m.hash_log->commit();
  }
  return result;
}

}  // namespace ff

#include "app/replay/replay_timeline.hpp"

#include <algorithm>
#include <cmath>

#include "app/replay/replay_parameters.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/parameter_change.hpp"
#include "sim/units.hpp"

namespace ff {

void ReplayFrameClock::set_time_scale(long long q, double seconds_per_second) {
  changes_[q].push_back({seconds_per_second / fps_ / units::time_unit_s, seconds_per_second, {}});
}

void ReplayFrameClock::compute() {
  times_.assign(static_cast<std::size_t>(frames_), 0.0);
  scales_.assign(static_cast<std::size_t>(frames_), 0.0);
  rates_.assign(static_cast<std::size_t>(frames_), 0.0);
  double rate_tu = initial_tu_, anchor_t_tu = 0.0, scale = initial_tu_ * fps_ * units::time_unit_s;
  bool paused = false;
  long long anchor = 0;
  for (long long q = 0; q < frames_; ++q) {
    const auto i = static_cast<std::size_t>(q);
    if (q > 0) times_[i] = anchor_t_tu + static_cast<double>(q - anchor) * (paused ? 0.0 : rate_tu);
    if (const auto it = changes_.find(q); it != changes_.end()) {
      for (const Change& c : it->second) {
        if (c.rate_tu) {
          rate_tu = *c.rate_tu;
          scale = c.seconds_per_second;
        }
        if (c.paused) paused = *c.paused;
      }
      anchor = q;
      anchor_t_tu = times_[i];
    }
    scales_[i] = scale;
    rates_[i] = rate_tu;
  }
}

std::optional<long long> ReplayFrameClock::first_frame_at(double t_tu, long long from) {
  compute();
  for (long long q = from; q < frames_; ++q)
    if (times_[static_cast<std::size_t>(q)] >= t_tu) return q;
  return std::nullopt;
}

namespace {

using Kind = ReplayStatement::Kind;

// The overlay's widget paths for a formation of `satellites` (render/overlay.hpp names them; a
// path listed here can still be off screen, e.g. inside a closed header, which the run reports).
std::vector<std::string> overlay_widget_paths(std::size_t satellites) {
  std::vector<std::string> paths = {"Status", "Parameters", "Chapter", "Epsilon", "Power n", "Thrusters"};
  for (std::size_t k = 1; k <= satellites; ++k) paths.push_back("Thrusters/Satellite " + std::to_string(k));
  for (const char* p :
       {"Gravity", "Gravity/point", "Gravity/J2", "Gravity/harmonics", "Time-scale", "View", "View/Orbit rings"})
    paths.emplace_back(p);
  for (const render::ViewSwitch& s : render::view_switches()) paths.push_back(std::string("View/") + s.label);
  return paths;
}

// What the scenario admits, checked per statement.
void check_against_scenario(const ReplayStatement& s, const SimulationSetup& setup, bool overlay) {
  if (s.kind == Kind::input || s.kind == Kind::click || s.kind == Kind::drag) {
    if (!overlay) s.at.fail("input events need the overlay (the header says overlay off)");
  }
  if (s.kind == Kind::click || s.kind == Kind::drag) {
    if (s.stamp == std::nullopt || (s.stamp->frame && *s.stamp->frame == 0))
      s.at.fail("the overlay's widgets are placed in frame 0; target them from frame 1 on");
  }
  if (s.kind == Kind::click || s.kind == Kind::drag) {
    const std::vector<std::string> widgets = overlay_widget_paths(setup.initial.size());
    if (std::find(widgets.begin(), widgets.end(), s.text) == widgets.end()) {
      std::string list;
      for (const std::string& w : widgets) list += (list.empty() ? "\"" : ", \"") + w + "\"";
      s.at.fail("unknown widget \"" + s.text + "\"; the overlay's widgets: " + list);
    }
  }
  if (s.kind != Kind::set && s.kind != Kind::ramp && s.kind != Kind::applied) return;
  const ReplayParameter p = *find_replay_parameter(s.name);
  const std::size_t satellites = setup.initial.size();
  const auto& terms = setup.thrust.terms;
  switch (p.kind) {
    case ReplayParameterKind::thruster:
      if (static_cast<std::size_t>(p.satellite) > satellites)
        s.at.fail(s.name + ": the formation has " + std::to_string(satellites) + " satellites (thruster.1..thruster." +
                  std::to_string(satellites) + ")");
      break;
    case ReplayParameterKind::gravity:
      if (s.value == "harmonics" && setup.gravity.field_path.empty())
        s.at.fail("gravity harmonics needs a gravity field file, and the scenario has none ([model] field)");
      break;
    case ReplayParameterKind::thrust_epsilon:
    case ReplayParameterKind::thrust_power: {
      if (terms.size() != 1)
        s.at.fail(s.name + " sets the single-term law epsilon Delta^n, but the scenario's law has " +
                  std::to_string(terms.size()) + " terms");
      if (p.kind == ReplayParameterKind::thrust_power) {
        for (double n : {s.number, s.kind == Kind::ramp ? s.number_end : s.number}) {
          ParameterChange change;
          change.thrust_terms = std::vector<PowerTerm>{{n, terms.front().coefficient}};
          try {
            check_change(change, setup.gravity, setup.thrust, satellites);
          } catch (const std::invalid_argument& e) {
            s.at.fail(e.what());
          }
        }
      }
      break;
    }
    default: break;
  }
}

}  // namespace

ReplayTimeline resolve_replay(ReplayScript script, const std::filesystem::path& asset_dir,
                              std::optional<std::pair<int, int>> size_override,
                              std::optional<long long> frames_override) {
  ReplayTimeline tl;
  ReplayHeader& h = script.header;
  try {
    tl.scenario = load_scenario(h.scenario, asset_dir);
  } catch (const ScenarioError& e) {
    // A scenario file that cannot be opened is a mistake of the replay line that names it.
    if (e.line() == 0) h.scenario_at->fail(e.what());
    throw;
  } catch (const std::exception& e) {
    h.scenario_at->fail(e.what());
  }
  try {
    tl.setup = simulation_setup(tl.scenario);
  } catch (const std::invalid_argument& e) {
    h.scenario_at->fail(e.what());
  }
  if (size_override) std::tie(h.width_px, h.height_px) = *size_override;
  tl.frames = h.frames.value_or(10LL * h.fps);
  if (tl.frames < 1 || tl.frames > 10'000'000)
    throw ReplayError(script.file.string(), 0, 0, "the replay needs 1 to 1e7 frames");
  tl.initial_time_per_frame_tu =
      h.time_per_frame_tu.value_or(tl.scenario.run.duration_tu / static_cast<double>(tl.frames));
  if (!(tl.initial_time_per_frame_tu > 0.0) || !std::isfinite(tl.initial_time_per_frame_tu))
    throw ReplayError(script.file.string(), 0, 0, "bad time per frame");
  tl.recording = script.is_recording();

  ReplayFrameClock clock(tl.frames, tl.initial_time_per_frame_tu, h.fps);
  long long frame = 0;
  const ReplayStamp* last_stamp = nullptr;
  std::optional<ReplayStamp> current;
  const auto place = [&](ReplayStatement s, long long q) {
    ReplayFrame& f = tl.at[q];
    f.statements.push_back(std::move(s));
    f.echo.emplace_back();
  };
  for (const ReplayStatement& s : script.statements) {
    // A new stamp: resolve it to a frame.
    if (s.stamp &&
        (!last_stamp || s.stamp->at.line != last_stamp->at.line || s.stamp->at.file != last_stamp->at.file)) {
      last_stamp = &*s.stamp;
      long long q = 0;
      if (s.stamp->frame) {
        q = *s.stamp->frame;
      } else {
        const auto found = clock.first_frame_at(s.stamp->t_tu, 0);
        if (!found)
          s.stamp->at.fail("@t " + shortest_number(s.stamp->t_tu) + " tu is never reached: the last frame is at " +
                           shortest_number(clock.times().back()) + " tu (frame " + std::to_string(tl.frames - 1) + ")");
        q = *found;
      }
      if (q < frame)
        s.stamp->at.fail("this time stamp is frame " + std::to_string(q) + ", before frame " + std::to_string(frame) +
                         " of an earlier stamp");
      if (q >= tl.frames)
        s.stamp->at.fail("frame " + std::to_string(q) + " is past the end (the replay has " +
                         std::to_string(tl.frames) + " frames, 0.." + std::to_string(tl.frames - 1) + ")");
      frame = q;
    }
    check_against_scenario(s, tl.setup, h.overlay);
    switch (s.kind) {
      case Kind::ramp: {
        if (frame + s.frames >= tl.frames)
          s.at.fail("the ramp ends at frame " + std::to_string(frame + s.frames) + ", past the last frame " +
                    std::to_string(tl.frames - 1));
        for (long long j = 0; j <= s.frames; ++j) {
          ReplayStatement step = s;
          step.kind = Kind::set;
          step.number = s.number + (s.number_end - s.number) * (static_cast<double>(j) / static_cast<double>(s.frames));
          if (j == s.frames) step.number = s.number_end;
          step.value = shortest_number(step.number);
          if (s.name == "time-scale") clock.set_time_scale(frame + j, step.number);
          place(std::move(step), frame + j);
        }
        break;
      }
      case Kind::drag:
        if (frame + s.frames >= tl.frames)
          s.at.fail("the drag ends at frame " + std::to_string(frame + s.frames) + ", past the last frame " +
                    std::to_string(tl.frames - 1));
        place(s, frame);
        break;
      case Kind::applied: {
        ReplayFrame& f = tl.at[frame];
        // An echo: directly after a set of this frame with the same name and no echo yet.
        if (!f.statements.empty() && f.statements.back().kind == Kind::set && !f.echo.back() &&
            f.overlay_applied.empty() && f.statements.back().name == s.name) {
          f.echo.back() = s;
        } else {
          // The overlay's change of this frame: a new time-scale sets the step from the next frame on.
          if (s.name == "time-scale" && frame + 1 < tl.frames) clock.set_time_scale(frame + 1, s.number);
          f.overlay_applied.push_back(s);
        }
        break;
      }
      case Kind::set:
        if (s.name == "time-scale") clock.set_time_scale(frame, s.number);
        place(s, frame);
        break;
      case Kind::pause:
        clock.pause(frame);
        place(s, frame);
        break;
      case Kind::resume:
        clock.resume(frame);
        place(s, frame);
        break;
      default: place(s, frame);
    }
  }
  clock.compute();
  tl.clock = clock;
  tl.frame_times_tu = clock.times();
  tl.time_scale = clock.scales();
  // --frames previews the first frames; more than the replay has is a mistake, not a longer replay.
  if (frames_override && *frames_override > tl.frames) {
    throw std::invalid_argument("--frames " + std::to_string(*frames_override) + " exceeds the replay's " +
                                std::to_string(tl.frames) + " frames (--frames renders only the first N)");
  }
  if (frames_override && *frames_override < tl.frames) {
    // A preview of the first frames: the whole timeline was checked, what lies beyond is dropped.
    tl.frames = *frames_override;
    tl.frame_times_tu.resize(static_cast<std::size_t>(tl.frames));
    tl.time_scale.resize(static_cast<std::size_t>(tl.frames));
    tl.at.erase(tl.at.lower_bound(tl.frames), tl.at.end());
  }
  tl.script = std::move(script);
  return tl;
}

}  // namespace ff

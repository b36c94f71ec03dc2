#pragma once
// Writes the normalized timeline of a session in the replay format (docs/REPLAY.md,
// "Recordings"): the header, then for every frame that has anything a `@frame N` line, the
// statements delivered in it (semantic ones, each followed by its `applied` line), the input
// events fed to the overlay in it, and an `applied` line per parameter value the overlay changed
// in it (those take effect at the next frame). Used by `formflight replay --record` and by live
// mode; it only collects text, so any thread may own it (one at a time).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/overlay_input.hpp"
#include "sim/model_config.hpp"
#include "sim/parameter_change.hpp"

namespace ff {

// The simulation parameters a change is applied to, for the `applied` lines: the single-term
// law epsilon Delta^n, the thrusters (per satellite) and the gravity model.
struct ReplayParameterState {
  double epsilon = 0.0;
  double power = 1.0;
  std::vector<bool> thrusters;
  GravityKind gravity = GravityKind::j2;

  // From a set-up's descriptions (an empty has_thruster means every satellite has one; a law of
  // other than one term leaves epsilon 0, power 1).
  static ReplayParameterState of(const ThrustConfig& thrust, const GravityConfig& gravity, std::size_t satellites);
  // Applies `change` (thrust_terms must be empty or one term).
  void apply(const ParameterChange& change);
};

// The `applied` name/value pairs of `change` made from `before`: thrust.epsilon when the
// coefficient changed or the law was re-sent unchanged, thrust.power when n changed,
// thruster.K per switch, gravity. Numbers in shortest round-trip form.
std::vector<std::pair<std::string, std::string>> applied_values(const ParameterChange& change,
                                                                const ReplayParameterState& before);
// The input event as a replay statement ("mouse move 120 340", "key press tab", "text \"1e-6\"").
std::string input_statement(const render::InputEvent& event);
// A double-quoted string with " and \ escaped.
std::string quoted(const std::string& text);

struct ReplayRecordingHeader {
  std::filesystem::path scenario;  // absolute or relative to the working folder
  int width_px = 1280, height_px = 720, fps = 30;
  bool overlay = true;
  double time_per_frame_tu = 1.0;
  long long frames = 1;
  // A session paced by a speed (live --time-scale, simulated seconds per wall second) writes
  // `speed S`, the value as given, rather than S / fps / time unit in tu: the replay computes
  // the time per frame from it with the same expression, bit for bit, and the header shows the
  // number the user chose (5 rather than 4.999999999999999).
  std::optional<double> speed;
};

class ReplayRecorder {
 public:
  explicit ReplayRecorder(ReplayRecordingHeader header) : header_(std::move(header)) {}

  // A semantic statement delivered at `frame` ("set thrust.epsilon 2e-06", "pause", ...), in order.
  void statement(long long frame, std::string line) { frames_[frame].script.push_back(std::move(line)); }
  // The resulting value of a statement's change (written right after the statement).
  void applied(long long frame, const std::string& name, const std::string& value) {
    frames_[frame].script.push_back("applied " + name + " " + value);
  }
  // An input event fed to the overlay at `frame`.
  void input(long long frame, const render::InputEvent& event) {
    frames_[frame].input.push_back(input_statement(event));
  }
  // A value the overlay changed while drawing `frame` (it takes effect at frame + 1).
  void overlay_applied(long long frame, const std::string& name, const std::string& value) {
    frames_[frame].overlay.push_back("applied " + name + " " + value);
  }

  // The number of frames for the header (live mode knows it only at the end).
  void set_frames(long long frames) { header_.frames = frames; }

  // The recording as text; the scenario path is written relative to `recording_folder`.
  std::string text(const std::filesystem::path& recording_folder) const;
  // Writes text(file's folder) atomically to `file` (IoError on failure).
  void write(const std::filesystem::path& file) const;

 private:
  struct Frame {
    std::vector<std::string> script, input, overlay;
  };
  ReplayRecordingHeader header_;
  std::map<long long, Frame> frames_;
};

}  // namespace ff

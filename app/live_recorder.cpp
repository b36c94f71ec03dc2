#include "app/live_recorder.hpp"

#include <stdexcept>
#include <utility>

#include "app/atomic_file.hpp"
#include "app/live_input.hpp"
#include "app/number_format.hpp"

namespace ff {

std::vector<std::string> applied_lines(const LiveChange& change) {
  std::vector<std::string> lines;
  if (change.parameters) {
    const ParameterChange& p = *change.parameters;
    if (p.thrust_terms) {
      // The overlay edits single-term laws c Delta^n only (the replay format's epsilon and power).
      if (p.thrust_terms->size() != 1)
        throw std::invalid_argument("a recording can hold single-term thrust laws only, got: " + describe(p));
      lines.push_back("applied thrust.epsilon " + format_number(p.thrust_terms->front().coefficient));
      lines.push_back("applied thrust.power " + format_number(p.thrust_terms->front().power));
    }
    for (const ThrusterSwitch& s : p.thrusters)
      lines.push_back("applied thruster." + std::to_string(s.satellite + 1) + (s.on ? " on" : " off"));
    if (p.gravity) lines.push_back(std::string("applied gravity ") + to_string(*p.gravity));
  }
  if (change.time_scale) lines.push_back("applied time-scale " + format_number(*change.time_scale));
  return lines;
}

LiveRecorder::LiveRecorder(std::filesystem::path out, LiveRecordingHeader header)
    : out_(std::move(out)), header_(std::move(header)) {}

void LiveRecorder::input(long long frame, const render::InputEvent& event) {
  frames_[frame].inputs.push_back(encode_input(event));
}

void LiveRecorder::applied(long long frame, const LiveChange& change) {
  auto lines = applied_lines(change);
  auto& target = frames_[frame].applied;
  target.insert(target.end(), lines.begin(), lines.end());
}

std::string LiveRecorder::text(long long frames) const {
  // The scenario path relative to the replay file's folder, as the replay format asks.
  const std::filesystem::path folder = std::filesystem::absolute(out_).parent_path();
  const std::filesystem::path scenario =
      std::filesystem::absolute(header_.scenario).lexically_normal().lexically_relative(folder);
  std::string s = "# formflight live recording\n";
  s += "scenario \"" + scenario.generic_string() + "\"\n";
  s += "size " + std::to_string(header_.width_px) + "x" + std::to_string(header_.height_px) + "\n";
  s += "fps " + format_number(header_.fps) + "\n";
  s += "overlay on\n";
  s += "time-per-frame " + format_number(header_.time_per_frame_tu) + "tu\n";
  s += "frames " + std::to_string(frames) + "\n";
  for (const auto& [frame, lines] : frames_) {
    if (frame >= frames) break;  // a change scheduled for a frame the session never drew
    s += "@frame " + std::to_string(frame) + "\n";
    for (const std::string& line : lines.inputs) s += line + "\n";
    for (const std::string& line : lines.applied) s += line + "\n";
  }
  return s;
}

void LiveRecorder::finish(long long frames) { write_file_atomically(out_, text(frames)); }

}  // namespace ff

#include "app/replay/replay_recorder.hpp"

#include <cmath>

#include "app/io/atomic_file.hpp"
#include "app/replay/replay_parameters.hpp"
#include "app/replay/replay_parser.hpp"
#include "sim/units.hpp"

namespace ff {

ReplayParameterState ReplayParameterState::of(const ThrustConfig& thrust, const GravityConfig& gravity,
                                              std::size_t satellites) {
  ReplayParameterState s;
  if (thrust.terms.size() == 1) {
    s.epsilon = thrust.terms.front().coefficient;
    s.power = thrust.terms.front().power;
  }
  s.thrusters = thrust.has_thruster.empty() ? std::vector<bool>(satellites, true) : thrust.has_thruster;
  s.gravity = gravity.kind;
  return s;
}

void ReplayParameterState::apply(const ParameterChange& change) {
  if (change.thrust_terms && change.thrust_terms->size() == 1) {
    epsilon = change.thrust_terms->front().coefficient;
    power = change.thrust_terms->front().power;
  }
  for (const ThrusterSwitch& s : change.thrusters)
    if (s.satellite < thrusters.size()) thrusters[s.satellite] = s.on;
  if (change.gravity) gravity = *change.gravity;
}

std::vector<std::pair<std::string, std::string>> applied_values(const ParameterChange& change,
                                                                const ReplayParameterState& before) {
  std::vector<std::pair<std::string, std::string>> out;
  if (change.thrust_terms && change.thrust_terms->size() == 1) {
    const PowerTerm& term = change.thrust_terms->front();
    const bool power_changed = term.power != before.power;
    if (term.coefficient != before.epsilon || !power_changed)
      out.emplace_back("thrust.epsilon", shortest_number(term.coefficient));
    if (power_changed) out.emplace_back("thrust.power", shortest_number(term.power));
  }
  for (const ThrusterSwitch& s : change.thrusters)
    out.emplace_back("thruster." + std::to_string(s.satellite + 1), s.on ? "on" : "off");
  if (change.gravity) out.emplace_back("gravity", to_string(*change.gravity));
  return out;
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string input_statement(const render::InputEvent& e) {
  using render::InputEvent;
  static const char* const buttons[] = {"left", "right", "middle"};
  switch (e.kind) {
    case InputEvent::Kind::mouse_move: return "mouse move " + shortest_number(e.x) + " " + shortest_number(e.y);
    case InputEvent::Kind::mouse_button:
      return std::string("mouse ") + (e.down ? "press " : "release ") + buttons[static_cast<int>(e.button)];
    case InputEvent::Kind::mouse_wheel: {
      std::string line = "wheel ";
      line += shortest_number(e.y);
      if (e.x != 0.0f) line.append(" ").append(shortest_number(e.x));
      return line;
    }
    case InputEvent::Kind::key: return std::string("key ") + (e.down ? "press " : "release ") + replay_key_name(e.key);
    case InputEvent::Kind::text: return "text " + quoted(e.text);
  }
  return "";
}

std::string ReplayRecorder::text(const std::filesystem::path& recording_folder) const {
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(recording_folder.empty() ? fs::path(".") : recording_folder);
  const fs::path scenario = fs::absolute(header_.scenario).lexically_normal();
  const fs::path relative = scenario.lexically_relative(folder.lexically_normal());
  std::string out = "# formflight replay recording: the normalized timeline of what was applied (docs/REPLAY.md)\n";
  out += "scenario " + quoted((relative.empty() ? scenario : relative).generic_string()) + "\n";
  out += "size " + std::to_string(header_.width_px) + "x" + std::to_string(header_.height_px) + "\n";
  out += "fps " + std::to_string(header_.fps) + "\n";
  out += std::string("overlay ") + (header_.overlay ? "on" : "off") + "\n";
  if (header_.speed) {
    out += "speed " + shortest_number(*header_.speed) + "\n";
  } else {
    out += "time-per-frame " + shortest_number(header_.time_per_frame_tu) + "tu\n";
  }
  out += "frames " + std::to_string(header_.frames) + "\n";
  for (const auto& [q, f] : frames_) {
    out += "@frame " + std::to_string(q) + "\n";
    for (const auto* lines : {&f.script, &f.input, &f.overlay})
      for (const std::string& line : *lines) out += line + "\n";
  }
  return out;
}

void ReplayRecorder::write(const std::filesystem::path& file) const {
  write_file_atomically(file, text(file.parent_path()));
}

}  // namespace ff

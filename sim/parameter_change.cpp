#include "sim/parameter_change.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "sim/thrust/thrust.hpp"

namespace ff {

namespace {

// The shortest decimal that reads back as the same double.
std::string shortest(double x) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

}  // namespace

const char* to_string(GravityKind kind) {
  switch (kind) {
    case GravityKind::point: return "point";
    case GravityKind::j2: return "j2";
    case GravityKind::harmonics: return "harmonics";
  }
  return "unknown";
}

void check_change(const ParameterChange& change, const GravityConfig& gravity, const ThrustConfig& thrust,
                  std::size_t satellites) {
  if (change.thrust_terms) {
    const std::vector<PowerTerm>& terms = *change.thrust_terms;
    for (std::size_t k = 0; k < terms.size(); ++k) {
      const PowerTerm& term = terms[k];
      if (!std::isfinite(term.power) || !std::isfinite(term.coefficient))
        throw std::invalid_argument("parameter change: thrust term " + std::to_string(k + 1) + " is not finite");
      if (term.power == 0.0)
        throw std::invalid_argument("parameter change: power n = 0 is a constant potential and exerts no force");
      for (std::size_t j = 0; j < k; ++j)
        if (terms[j].power == term.power)
          throw std::invalid_argument("parameter change: power n = " + shortest(term.power) + " is given twice");
    }
    if (!terms.empty()) {
      // The thrust model's own rules (e.g. which laws its coupling admits), checked by building it:
      // no I/O, and cheap next to the restart that follows a change.
      ThrustConfig changed = thrust;
      changed.terms = terms;
      changed.has_thruster.clear();
      try {
        static_cast<void>(ThrustForce(changed, satellites));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("parameter change: ") + e.what());
      }
    }
  }
  for (const ThrusterSwitch& s : change.thrusters)
    if (s.satellite >= satellites)
      throw std::invalid_argument("parameter change: satellite " + std::to_string(s.satellite + 1) +
                                  " does not exist (the formation has " + std::to_string(satellites) + ")");
  if (change.gravity == GravityKind::harmonics && gravity.field_path.empty())
    throw std::invalid_argument("parameter change: harmonics needs a gravity field file, and the scenario has none");
}

void apply_change(const ParameterChange& change, GravityConfig& gravity, ThrustConfig& thrust, std::size_t satellites) {
  if (change.thrust_terms) thrust.terms = *change.thrust_terms;
  if (!change.thrusters.empty() && thrust.has_thruster.empty()) thrust.has_thruster.assign(satellites, true);
  for (const ThrusterSwitch& s : change.thrusters) thrust.has_thruster[s.satellite] = s.on;
  if (change.gravity) gravity.kind = *change.gravity;
}

std::string describe(const ParameterChange& change) {
  std::string out;
  const auto add = [&out](const std::string& part) { out += (out.empty() ? "" : "; ") + part; };
  if (change.thrust_terms) {
    if (change.thrust_terms->empty()) {
      add("no thrust");
    } else {
      std::string law = "thrust";
      for (std::size_t k = 0; k < change.thrust_terms->size(); ++k) {
        const PowerTerm& term = (*change.thrust_terms)[k];
        law += (k == 0 ? " " : " + ") + shortest(term.coefficient) + " Delta^" + shortest(term.power);
      }
      add(law);
    }
  }
  for (const ThrusterSwitch& s : change.thrusters)
    add("satellite " + std::to_string(s.satellite + 1) + " thruster " + (s.on ? "on" : "off"));
  if (change.gravity) add(std::string("gravity ") + to_string(*change.gravity));
  return out.empty() ? "no change" : out;
}

}  // namespace ff

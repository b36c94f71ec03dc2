#pragma once
// A change of a running simulation's parameters, made by a person (the overlay) or a script and
// applied by Simulation::apply at one instant. Plain data: any combination of the kinds below;
// what a change leaves out stays as it is.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "sim/model_config.hpp"

namespace ff {

struct ThrusterSwitch {
  std::size_t satellite = 0;  // 0-based index (satellite k + 1 in the user interface)
  bool on = true;             // whether the satellite's thruster fires
};

struct ParameterChange {
  // Replaces the thruster law R12(Delta) = sum_n c_n Delta^n (paper units, as ThrustConfig::terms);
  // an empty vector switches the thrust off. The single-term law c Delta^n is the paper's
  // epsilon = c with power n.
  std::optional<std::vector<PowerTerm>> thrust_terms;
  // Switches thrusters on or off, in this order (a later switch of the same satellite wins).
  std::vector<ThrusterSwitch> thrusters;
  // point, j2 or harmonics; harmonics uses the set-up's field file, degree and order.
  std::optional<GravityKind> gravity;

  bool empty() const { return !thrust_terms && thrusters.empty() && !gravity; }
};

// A change planned before the run (a scenario's [[schedule]]): Simulation::advance_to stops the
// integrator exactly at t_tu, applies the change and restarts from the state there, so no step
// crosses the discontinuity.
struct TimedChange {
  double t_tu = 0.0;  // > the start time
  ParameterChange change;
};

// Throws std::invalid_argument, naming the problem, when `change` cannot be applied to a run of
// `satellites` satellites described by `gravity` and `thrust`: a power n = 0 (a constant potential
// exerts no force), a power given twice, a non-finite power or coefficient, a law the thrust's
// coupling does not admit (mean_direction takes the power-1 law only; ThrustForce decides), a
// satellite index >= satellites, or harmonics when gravity has no field file. Whether a change is
// valid does not depend on the laws, switches or gravity kind in force, only on the coupling, the
// direction noise, the field file and the number of satellites, which no change alters.
void check_change(const ParameterChange& change, const GravityConfig& gravity, const ThrustConfig& thrust,
                  std::size_t satellites);

// Writes `change` into the descriptions of a run (does not check it; see check_change). An empty
// has_thruster ("every satellite") is expanded to `satellites` entries before a switch is applied.
void apply_change(const ParameterChange& change, GravityConfig& gravity, ThrustConfig& thrust, std::size_t satellites);

// One line for logs, with every number in its shortest round-trip form, e.g.
// "thrust 2.5e-06 Delta^1; satellite 2 thruster off; gravity j2"; "no change" when empty.
std::string describe(const ParameterChange& change);

// "point", "j2" or "harmonics".
const char* to_string(GravityKind kind);

}  // namespace ff

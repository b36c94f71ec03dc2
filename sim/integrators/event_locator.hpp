#pragma once
// Physical events located inside integration steps: impact on the Earth, two satellites closer
// than a minimum separation, escape from the Earth (an orbit that is no longer elliptic).
//
// How: after every accepted step [t0, t1] an integrator hands the locator the states at both
// ends and its dense output over the step. Each event has a smooth event function g(t) that is
// positive while all is well:
//   impact of satellite k:        g = |r_k|^2 - 1                      (R_E^2)
//   collision of the pair (j, k): g = |r_j - r_k|^2 - d_min^2          (R_E^2)
//   escape of satellite k:        g = 1 / |r_k| - |v_k|^2 / 2          (minus the orbital energy)
// A sign change over the step brackets a root. The two distance events can also dip below zero
// and come back within one step (a grazing pass): their derivative g' = 2 dr . dv is known at
// both ends, and where it goes from negative to positive the minimum is located first (a root of
// g') and the root, if g is negative there, bracketed before it. A cheap bound skips that search
// for steps that cannot come near: a distance moving at most at twice the larger end speed stays
// above (d0 + d1 - 2 V h) / 2 over the step.
// Roots are found with the Illinois method (regula falsi with halving of the stale end) on the
// dense output, to a bracket of kTimeTolerance_tu; the event is reported at the bracket's lower
// end, so the reported state is the last one on the good side (still above the surface, still
// apart, still elliptic), at most kTimeTolerance_tu before the true crossing.
// Accuracy of the time: that bracket plus the dense output's own error (the integrator's
// tolerance, propagated through g / g'). Multiple crossings of one function within a single step
// (more than one minimum per step) are not resolved: steps are short against the time scales of
// the distance functions that integrators resolve.
#include <cstddef>
#include <functional>
#include <optional>

#include "sim/formation_state.hpp"
#include "sim/run_status.hpp"
#include "sim/state_stream.hpp"

namespace ff {

struct EventSettings {
  double min_separation = 0.0;  // R_E; 0: collisions are not events
};

struct Event {
  RunStatus status = RunStatus::ok;  // impact, collision or hyperbolic
  double t_tu = 0.0;
  int satellite = -1;     // impact, escape: the satellite (0-based); collision: the first of the pair
  int other = -1;         // collision: the second of the pair
  double distance = 0.0;  // collision: the pair's distance at t_tu (R_E)
};

// An event with the formation's state at its time.
struct LocatedEvent {
  Event event;
  FormationState state;
};

// The solution inside the last accepted step: writes the state at t (t0 <= t <= t1).
using StepSolution = std::function<void(double t_tu, FormationState& out)>;

class EventLocator {
 public:
  static constexpr double kTimeTolerance_tu = 1e-11;

  explicit EventLocator(const EventSettings& settings);
  const EventSettings& settings() const { return settings_; }
  // The earliest event in (s0.t_tu, s1.t_tu], with its state; nullopt when the step is clean.
  // s0 and s1 are the step's end states (no event at s0: it was checked with the step before).
  std::optional<LocatedEvent> locate(const FormationState& s0, const FormationState& s1,
                                     const StepSolution& dense) const;
  // An event that holds already in `s` (a start below the surface, two satellites closer than
  // the minimum separation, an orbit that is not elliptic), at s's time; the first in the order
  // impact, collision, hyperbolic, by satellite.
  std::optional<LocatedEvent> check(const FormationState& s) const;

 private:
  EventSettings settings_;
  double min_separation_squared_;
};

// A located event in a checkpoint (absent: no event yet).
void save_event(StateWriter& out, const std::optional<LocatedEvent>& event);
void load_event(StateReader& in, std::optional<LocatedEvent>& event, std::size_t satellites);

}  // namespace ff

#pragma once
// A running formation: the force model, the integrator and the current state, advanced to
// requested times, with parameter changes applied at chosen instants. No threads, no I/O (other
// than reading the gravity field file when harmonics are chosen): the app drives it from one thread
// at a time (a command's own, or a simulation thread of app/frames or app/live), the renderer reads
// Snapshots made from it.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/acceleration.hpp"
#include "sim/force_model.hpp"
#include "sim/formation_state.hpp"
#include "sim/integrators/integrator.hpp"
#include "sim/model_config.hpp"
#include "sim/parameter_change.hpp"

namespace ff {

struct SimulationSetup {
  GravityConfig gravity;
  ThrustConfig thrust;
  FormationState initial;
  std::string method;  // empty: the default integrator (default_integrator)
  IntegratorOptions options;
  EventSettings events;  // impact and escape always; collisions when events.min_separation > 0
  // Changes at planned times, in increasing t_tu (Simulation throws std::invalid_argument
  // otherwise); each is checked like apply's (check_change) when the Simulation is built.
  std::vector<TimedChange> schedule;
};

class Simulation {
 public:
  explicit Simulation(const SimulationSetup& setup);

  // Advances to exactly t_tu (>= the current time). On a physical event (impact, collision,
  // hyperbolic) located at or before t_tu the state is the one at the event's time and event()
  // says what happened; on a failure (non_finite, step_collapse) the state is the last good one.
  // An event that holds in the initial state already ends the run at its start. Later calls
  // return the same status.
  // A scheduled change at T <= t_tu not yet applied is applied on the way: the run is advanced to
  // exactly T, the change applied as by apply(), and the run continued (a change at T = t_tu is in
  // force when this returns).
  RunStatus advance_to(double t_tu);
  // Applies `change` at the current time (state().t_tu): rebuilds the force model with the new
  // parameters and restarts the integrator from the current state (Integrator::restart, which
  // continues exactly like a fresh start). So the run continues bit for bit as a Simulation
  // built with the new parameters from state() would (same method and options). An empty change
  // does nothing (no restart). Throws std::invalid_argument (check_change) or the field reader's
  // error before anything changes, and std::logic_error after a physical event (status() != ok):
  // the run is over.
  void apply(const ParameterChange& change);

  const FormationState& state() const { return state_; }
  // The parameters in force (the set-up's, with every applied change).
  const GravityConfig& gravity() const { return setup_.gravity; }
  const ThrustConfig& thrust() const { return setup_.thrust; }
  // How many of the set-up's scheduled changes are applied so far (a viewer recomputes what depends
  // on the parameters when this moves).
  std::size_t scheduled_changes_applied() const { return next_change_; }
  RunStatus status() const { return status_; }
  // The located event that stopped the run; null while it runs or after a failure.
  const LocatedEvent* event() const {
    if (initial_event_) return &*initial_event_;
    return status_ == RunStatus::ok ? nullptr : integrator_->event();
  }
  std::uint64_t force_evaluations() const { return acceleration_.evaluations(); }
  std::uint64_t steps() const { return integrator_->steps(); }
  const ForceModel& forces() const { return *forces_; }
  std::string_view integrator_name() const { return integrator_->name(); }
  // Checkpoints: the state, status, force-evaluation counter and the integrator's complete
  // state. load needs a Simulation built with the parameters in force when save was called (the
  // set-up, with the same changes applied); it then continues bit for bit as the saved one would
  // have. Throws StateFormatError for bytes that do not fit (other method, formation, truncated).
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  // The force model for new parameters (validated first; nothing changes when it throws).
  void set_parameters(const ParameterChange& change);
  SimulationSetup setup_;
  std::unique_ptr<ForceSum> forces_;
  Acceleration acceleration_;
  EventLocator locator_;  // before integrator_, which points to it
  std::unique_ptr<Integrator> integrator_;
  FormationState state_;
  RunStatus status_ = RunStatus::ok;
  std::optional<LocatedEvent> initial_event_;  // an event that held at the start (EventLocator::check)
  std::size_t next_change_ = 0;                // setup_.schedule[next_change_] is the next change to apply
};

}  // namespace ff

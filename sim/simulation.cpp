#include "sim/simulation.hpp"

#include <stdexcept>
#include <utility>

#include "sim/force_builder.hpp"
#include "sim/integrators/integrator_support.hpp"

namespace ff {

Simulation::Simulation(const SimulationSetup& setup)
    : setup_(setup),
      forces_(build_forces(setup.gravity, setup.thrust, setup.initial.size())),
      acceleration_(*forces_),
      locator_(setup.events),
      integrator_(make_integrator(
          setup.method.empty() ? default_integrator(*forces_, setup.initial, setup.options.tolerance) : setup.method,
          acceleration_, setup.initial, setup.options)),
      state_(setup.initial) {
  integrator_->set_event_locator(&locator_);
  initial_event_ = locator_.check(state_);
  if (initial_event_) status_ = initial_event_->event.status;
  double previous = setup.initial.t_tu;
  for (const TimedChange& c : setup.schedule) {
    if (!(c.t_tu > previous))
      throw std::invalid_argument("schedule: change times must increase and come after the start time");
    previous = c.t_tu;
    check_change(c.change, setup.gravity, setup.thrust, setup.initial.size());
  }
}

RunStatus Simulation::advance_to(double t_tu) {
  if (status_ != RunStatus::ok) return status_;
  while (next_change_ < setup_.schedule.size() && setup_.schedule[next_change_].t_tu <= t_tu) {
    const TimedChange& c = setup_.schedule[next_change_];
    status_ = integrator_->advance_to(c.t_tu, state_);
    if (status_ != RunStatus::ok) return status_;
    ++next_change_;
    apply(c.change);
  }
  status_ = integrator_->advance_to(t_tu, state_);
  return status_;
}

void Simulation::apply(const ParameterChange& change) {
  if (change.empty()) return;
  if (status_ != RunStatus::ok)
    throw std::logic_error(std::string("Simulation::apply: the run stopped (") + std::string(to_string(status_)) + ")");
  set_parameters(change);
  integrator_->restart(state_);
}

void Simulation::set_parameters(const ParameterChange& change) {
  const std::size_t n = state_.size();
  check_change(change, setup_.gravity, setup_.thrust, n);
  GravityConfig gravity = setup_.gravity;
  ThrustConfig thrust = setup_.thrust;
  apply_change(change, gravity, thrust, n);
  std::unique_ptr<ForceSum> forces = build_forces(gravity, thrust, n);  // may throw: nothing has changed yet
  std::swap(forces_, forces);
  acceleration_.set_model(*forces_);
  setup_.gravity = std::move(gravity);
  setup_.thrust = std::move(thrust);
}

void Simulation::save(StateWriter& out) const {
  out.tag("simulation");
  out.tag(integrator_->name());
  out.state(state_);
  save_status(out, status_);
  out.u64(acceleration_.evaluations());
  // Only runs with a schedule record how far it got (older checkpoints stay readable).
  if (!setup_.schedule.empty()) out.u64(next_change_);
  integrator_->save(out);
}

void Simulation::load(StateReader& in) {
  in.tag("simulation");
  in.tag(integrator_->name());
  in.state(state_, setup_.initial.size());
  status_ = load_status(in);
  acceleration_.set_evaluations(in.u64());
  if (!setup_.schedule.empty()) {
    const std::uint64_t applied = in.u64();
    if (applied > setup_.schedule.size() || next_change_ != 0)
      throw StateFormatError("checkpoint: schedule position does not fit this run");
    // The parameters in force at the checkpoint; the integrator's state follows.
    for (; next_change_ < applied; ++next_change_) set_parameters(setup_.schedule[next_change_].change);
  }
  integrator_->load(in);
}

}  // namespace ff

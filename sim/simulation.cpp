#include "sim/simulation.hpp"

#include <stdexcept>
#include <utility>

#include "sim/force_builder.hpp"
#include "sim/integrator_support.hpp"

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
}

RunStatus Simulation::advance_to(double t_tu) {
  if (status_ != RunStatus::ok) return status_;
  status_ = integrator_->advance_to(t_tu, state_);
  return status_;
}

void Simulation::apply(const ParameterChange& change) {
  if (change.empty()) return;
  if (status_ != RunStatus::ok)
    throw std::logic_error(std::string("Simulation::apply: the run stopped (") + std::string(to_string(status_)) + ")");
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
  integrator_->restart(state_);
}

void Simulation::save(StateWriter& out) const {
  out.tag("simulation");
  out.tag(integrator_->name());
  out.state(state_);
  save_status(out, status_);
  out.u64(acceleration_.evaluations());
  integrator_->save(out);
}

void Simulation::load(StateReader& in) {
  in.tag("simulation");
  in.tag(integrator_->name());
  in.state(state_, setup_.initial.size());
  status_ = load_status(in);
  acceleration_.set_evaluations(in.u64());
  integrator_->load(in);
}

}  // namespace ff

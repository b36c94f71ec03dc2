#pragma once
// Integrators advance all satellites of a formation as one coupled state.
//
// Contract shared by every method:
//  * advance_to(t) integrates with the method's own step sequence until the solution covers
//    t, then writes the state at exactly t (dense output, or a grid point). Asking for output
//    never changes the step sequence, so the trajectory is the same whatever the sampling.
//  * Times are derived from step counters or compensated sums, never from a drifting t += h.
//  * Every accepted step is checked: a non-finite value or a step size below min_step_tu stops
//    the integration with that status, and `out` then holds the last good state (at its own
//    time, which may be earlier than t). Physical events: with an EventLocator set
//    (set_event_locator), impact, collision and escape are located inside the step by the dense
//    output (sim/integrators/event_locator.hpp); advance_to(t) for t before the event still returns ok and
//    the state at t, for t at or after it the event's status and the state at the event's time.
//    Without a locator an impact is the end-of-step test |r_k| < 1 R_E, at the last good state.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/acceleration.hpp"
#include "sim/formation_state.hpp"
#include "sim/integrators/event_locator.hpp"
#include "sim/run_status.hpp"
#include "sim/state_stream.hpp"

namespace ff {

struct IntegratorOptions {
  double tolerance = 1e-12;      // relative local error target (method-specific meaning, documented per method)
  double initial_step_tu = 0.0;  // 0: chosen automatically
  double max_step_tu = 1.0;      // never step farther than this
  double min_step_tu = 1e-9;     // smaller steps count as a step-size collapse
  double output_step_tu = 0.0;   // hint: the sampling interval; fixed-step methods pick a divisor of it
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual std::string_view name() const = 0;
  virtual std::string description() const = 0;
  // Requires t_tu >= the time of the previous call (or of the initial state).
  virtual RunStatus advance_to(double t_tu, FormationState& out) = 0;
  // Forgets history and continues from `s` (after a discontinuous change of the forces).
  virtual void restart(const FormationState& s) = 0;
  virtual std::uint64_t steps() const = 0;
  // Checkpoints: save writes the complete state (history, step controller, counters, status);
  // load, on an integrator built with the same forces, initial state and options, restores it,
  // after which the integrator continues bit for bit as the saved one would have. load throws
  // StateFormatError for bytes that do not fit (truncated, another method or formation).
  virtual void save(StateWriter& out) const = 0;
  virtual void load(StateReader& in) = 0;
  // Locates physical events from now on (null: none); the locator must outlive the integrator.
  virtual void set_event_locator(const EventLocator* locator) { locator_ = locator; }
  // The located event that stopped the integration; null while none has.
  const LocatedEvent* event() const { return event_ ? &*event_ : nullptr; }

 protected:
  const EventLocator* locator_ = nullptr;
  std::optional<LocatedEvent> event_;
};

// Methods known to make_integrator.
std::vector<std::string> integrator_names();
// The method used when a scenario names none, chosen from the physics of the initial state
// (docs/OUTPUTS.md, "Which integrator"): dop853 for three or more satellites, whose close passes
// make the motion chaotic, so that the result is only as good as the integrator's accuracy floor
// (docs/PERFORMANCE.md, "Three satellites"); dop853 when the coupling between the satellites is
// strong (coupling_ratio above kStrongCoupling) or the satellites start so close that
// the thrust turns within a few gauss_jackson8 steps; gauss_jackson8 otherwise.
std::string default_integrator(const ForceModel& forces, const FormationState& initial, double tolerance);
// Thrust against gravity above which gauss_jackson8 is not trusted (see default_integrator).
inline constexpr double kStrongCoupling = 1e-3;
// Throws std::invalid_argument for an unknown name.
std::unique_ptr<Integrator> make_integrator(std::string_view method, Acceleration& f, const FormationState& initial,
                                            const IntegratorOptions& options);

}  // namespace ff

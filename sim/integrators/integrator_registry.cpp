#include <stdexcept>
#include <string>

#include "sim/integrators/dop853.hpp"
#include "sim/integrators/gauss_jackson.hpp"
#include "sim/integrators/integrator.hpp"

namespace ff {

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::ok: return "ok";
    case RunStatus::impact: return "impact";
    case RunStatus::non_finite: return "non_finite";
    case RunStatus::step_collapse: return "step_collapse";
    case RunStatus::collision: return "collision";
    case RunStatus::hyperbolic: return "hyperbolic";
  }
  return "unknown";
}

// The default depends on the start (default_integrator; docs/OUTPUTS.md, "Which integrator"):
// dop853 for three or more satellites, for thrust above kStrongCoupling (1e-3) of gravity, or for a
// thrust direction that turns within kCloseApproachSteps (4) gauss_jackson8 steps; gauss_jackson8
// otherwise. For LEO formations (near-circular orbits, smooth forces) gauss_jackson8 reaches the
// accuracy of dop853 at the same tolerance with 3 to 6 times fewer force evaluations per revolution
// (docs/PERFORMANCE.md, "Integrators"). dop853 stays the reference and the method for eccentric
// orbits and frequent restarts.
namespace {
// The thrust must not turn within this many gauss_jackson8 steps at the start (the grid's own
// hand-over threshold, kResolvedSteps in gauss_jackson.cpp).
constexpr double kCloseApproachSteps = 4.0;
}  // namespace

std::vector<std::string> integrator_names() { return {"gauss_jackson8", "dop853"}; }

std::string default_integrator(const ForceModel& forces, const FormationState& initial, double tolerance) {
  if (initial.size() > 2) return "dop853";
  if (coupling_ratio(forces, initial.r) > kStrongCoupling) return "dop853";
  // Satellites that start so close that the thrust turns within a few grid steps would be bridged
  // by DOP853 from the first node on: DOP853 at once is the same answer without the hand-overs.
  if (forces.variation_time_tu(initial.t_tu, initial.r, initial.v) <
      kCloseApproachSteps * GaussJackson8::automatic_step_tu(initial, tolerance))
    return "dop853";
  return "gauss_jackson8";
}

std::unique_ptr<Integrator> make_integrator(std::string_view method, Acceleration& f, const FormationState& initial,
                                            const IntegratorOptions& options) {
  if (method == "gauss_jackson8") return std::make_unique<GaussJackson8>(f, initial, options);
  if (method == "dop853") return std::make_unique<Dop853>(f, initial, options);
  throw std::invalid_argument("unknown integrator '" + std::string(method) + "' (known: gauss_jackson8, dop853)");
}

}  // namespace ff

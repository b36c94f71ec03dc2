#pragma once
// How a run stands: still going, or the event that ended it.
#include <string_view>

namespace ff {

// impact, collision and hyperbolic are physical events located in time (sim/integrators/event_locator.hpp);
// non_finite and step_collapse are failures of the integration at the last good state.
enum class RunStatus { ok, impact, non_finite, step_collapse, collision, hyperbolic };
// "ok", "impact", "non_finite", "step_collapse", "collision", "hyperbolic" (summary.json's status).
std::string_view to_string(RunStatus status);

}  // namespace ff

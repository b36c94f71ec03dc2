#pragma once
// An immutable picture of a running formation at one instant: all the renderer and the
// overlay may know about the running simulation. Made by simulation_snapshot
// (app/frames/snapshot_producer.hpp), consumed by render/, which otherwise takes only plain data
// and helpers from sim (units, Vec3, the Hill frame, epoch formatting, ParameterChange).
#include <cstdint>
#include <string>
#include <vector>

#include "sim/diagnostics/relative_motion.hpp"
#include "sim/model_config.hpp"
#include "sim/vec3.hpp"

namespace ff {

// The averaged theory's theta period of the pair (1, 2) for the state and parameters in force when
// they were last set (the start, or the last parameter change), with its validity flag
// (docs/THEORY.md, "Where it fails"): what the overlay shows beside the measured theta.
struct SnapshotTheory {
  bool valid = false;
  double theta_period_tu = 0.0;  // when valid
  std::string flag;              // when not valid: why, in a few words ("3 satellites", "no thruster")
};

struct Snapshot {
  double t_tu = 0.0;                   // time since the epoch
  Epoch epoch;                         // the scenario epoch (TT); the date shown is epoch + t
  std::vector<Vec3> r, v;              // inertial positions (R_E) and velocities (R_E/tu), satellite k
  double earth_angle_rad = 0.0;        // rotation of the Earth-fixed frame about inertial z at t
  Vec3 sun_direction = Vec3::UnitX();  // unit vector from the Earth to the Sun, inertial
  std::vector<PairDiagnostics> pairs;  // pairs[k - 2]: the pair (1, k)
  // The parameters in force, for the overlay.
  std::vector<PowerTerm> thrust_terms;
  std::vector<bool> has_thruster;  // per satellite
  // mean_direction admits the power-1 law only (ThrustForce), so the overlay keeps n fixed then.
  ThrustCoupling thrust_coupling = ThrustCoupling::mean_direction;
  GravityKind gravity = GravityKind::j2;
  bool harmonics_available = false;  // the set-up has a gravity field file, so harmonics can be chosen
  double time_scale = 1.0;           // simulated seconds per wall second (display only)
  std::uint64_t force_evaluations = 0;
  SnapshotTheory theory;
  // The simulation stopped here (an event's state, or the last good one): the last snapshot,
  // always shown as a frame so that an animation ends at the event.
  bool final_state = false;
};

}  // namespace ff

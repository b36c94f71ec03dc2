#include "sim/force_builder.hpp"

#include <stdexcept>

#include "sim/gravity/gravity_field.hpp"
#include "sim/gravity/j2_gravity.hpp"
#include "sim/gravity/point_mass.hpp"
#include "sim/gravity/spherical_harmonics.hpp"
#include "sim/gravity/third_body.hpp"
#include "sim/thrust/thrust.hpp"

namespace ff {

std::unique_ptr<ForceSum> build_forces(const GravityConfig& gravity, const ThrustConfig& thrust,
                                       std::size_t satellites) {
  auto forces = std::make_unique<ForceSum>();
  forces->add(std::make_unique<PointMass>());
  switch (gravity.kind) {
    case GravityKind::point: break;
    case GravityKind::j2: forces->add(std::make_unique<J2Gravity>()); break;
    case GravityKind::harmonics: {
      const GravityField field = read_gfc(gravity.field_path, gravity.degree);
      forces->add(std::make_unique<SphericalHarmonicGravity>(field, gravity.degree, gravity.order,
                                                             EarthRotation(gravity.epoch, gravity.earth_rotation)));
      break;
    }
  }
  if (gravity.sun || gravity.moon)
    forces->add(std::make_unique<ThirdBodyGravity>(ThirdBodySet{gravity.sun, gravity.moon}, gravity.epoch));
  // No law, or no satellite with a thruster: no thrust force (so `forces` does not list one).
  // A later change of either rebuilds the forces (Simulation::apply).
  bool any_thruster = thrust.has_thruster.empty();  // empty: every satellite thrusts
  for (bool on : thrust.has_thruster) any_thruster = any_thruster || on;
  if (!thrust.terms.empty() && any_thruster) forces->add(std::make_unique<ThrustForce>(thrust, satellites));
  return forces;
}

}  // namespace ff

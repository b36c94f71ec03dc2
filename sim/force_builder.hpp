#pragma once
// Builds the force model of a run from its plain description.
#include <cstddef>
#include <memory>

#include "sim/force_model.hpp"
#include "sim/model_config.hpp"

namespace ff {

// Earth point mass (mu = 1), then J2 or the spherical-harmonic field, then the Sun and Moon,
// then the thrusters (when thrust.terms is not empty). Throws std::invalid_argument or
// GfcError (a bad field file) for descriptions that cannot be built.
std::unique_ptr<ForceSum> build_forces(const GravityConfig& gravity, const ThrustConfig& thrust,
                                       std::size_t satellites);

}  // namespace ff

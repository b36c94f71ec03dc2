#include "app/scenario/scenario_theory.hpp"

#include <cmath>
#include <string>

#include "sim/gravity/gravity_field.hpp"
#include "sim/units.hpp"

namespace ff {

double model_j2(const GravityConfig& gravity) {
  switch (gravity.kind) {
    case GravityKind::point: return 0.0;
    case GravityKind::j2: return units::j2_paper;
    case GravityKind::harmonics: {
      if (gravity.degree < 2) return 0.0;
      const GravityField field = read_gfc(gravity.field_path, 2);
      const double gm_ratio = field.gm_m3_s2 / (units::gm_earth_km3_s2 * 1e9);
      const double radius_ratio = field.radius_m / (units::earth_radius_km * 1000.0);
      return -std::sqrt(5.0) * field.c_nm(2, 0) * gm_ratio * radius_ratio * radius_ratio;
    }
  }
  return 0.0;
}

theory::ThetaPrediction predict_setup_theta(const SimulationSetup& setup) {
  const FormationState& initial = setup.initial;
  theory::ThetaPrediction out;
  if (initial.size() != 2) {
    out.reason = initial.size() < 2 ? "one satellite: there is no pair"
                                    : "more than two satellites: the pair theory does not apply";
    out.flag = std::to_string(initial.size()) + (initial.size() == 1 ? " satellite" : " satellites");
    return out;
  }
  const ThrustConfig& thrust = setup.thrust;
  const auto has = [&](std::size_t k) {
    return thrust.has_thruster.empty() || (k < thrust.has_thruster.size() && thrust.has_thruster[k]);
  };
  theory::PairStart start{initial.r[0], initial.v[0], initial.r[1], initial.v[1], model_j2(setup.gravity),
                          thrust.terms, has(0),       has(1)};
  out = theory::predict_theta(start);
  if (!out.valid) return out;
  std::string notes;
  const auto note = [&notes](const char* text) { notes += (notes.empty() ? "" : "; ") + std::string(text); };
  if (setup.gravity.kind == GravityKind::harmonics && setup.gravity.degree > 2)
    note("only the field's J2 enters (higher harmonics neglected)");
  if (setup.gravity.sun || setup.gravity.moon) note("Sun and Moon neglected");
  if (thrust.direction_noise > 0.0) note("thrust direction noise neglected");
  out.reason = notes;
  return out;
}

}  // namespace ff

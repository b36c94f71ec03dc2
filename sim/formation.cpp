#include "sim/formation.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "sim/units.hpp"

namespace ff {

namespace {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

// Elements that elements_to_state accepts and whose orbit stays above the Earth's surface
// (perigee a (1 - e) > 1 R_E); `what` names the satellite in the message.
void require_orbit_above_surface(const KeplerElements& el, const std::string& what) {
  if (!std::isfinite(el.a) || !std::isfinite(el.e) || !std::isfinite(el.i_rad) || !std::isfinite(el.raan_rad) ||
      !std::isfinite(el.argp_rad) || !std::isfinite(el.mean_anomaly_rad)) {
    throw std::invalid_argument(what + ": an element is not finite");
  }
  if (!(el.e >= 0.0 && el.e < 1.0))
    throw std::invalid_argument(what + ": eccentricity " + number(el.e) + " is outside [0, 1)");
  const double perigee = el.a * (1.0 - el.e);
  if (!(perigee > 1.0)) {
    throw std::invalid_argument(what + ": perigee a (1 - e) = " + number(units::re_to_km(perigee)) +
                                " km is not above the Earth's surface (" + number(units::earth_radius_km) + " km)");
  }
}

}  // namespace

// omega and M move by the same angle in opposite
// directions, so M + omega + Omega (the mean longitude) is common to all satellites.
KeplerElements recipe_elements(const FormationRecipe& recipe, std::size_t k) {
  const double offset_rad = static_cast<double>(k) * (units::two_pi / static_cast<double>(recipe.satellites));
  KeplerElements el;
  el.a = units::km_to_re(recipe.a_km) + static_cast<double>(k) * units::km_to_re(recipe.delta_a_km);
  el.e = recipe.e;
  el.i_rad = recipe.i_deg * units::deg;
  el.raan_rad = recipe.raan_deg * units::deg;
  el.argp_rad = recipe.argp_deg * units::deg + offset_rad;
  el.mean_anomaly_rad = recipe.mean_anomaly_deg * units::deg - offset_rad;
  return el;
}

FormationState build_formation(const FormationRecipe& recipe, const std::vector<SatelliteOverride>& overrides) {
  // The recipe is checked as a whole, also for satellites that an override replaces.
  if (recipe.satellites < 1) {
    throw std::invalid_argument("formation: satellites = " + std::to_string(recipe.satellites) + ", need at least 1");
  }
  if (!(recipe.e >= 0.0 && recipe.e < 1.0)) {
    throw std::invalid_argument("formation: eccentricity e = " + number(recipe.e) + " is outside [0, 1)");
  }
  const std::size_t n = static_cast<std::size_t>(recipe.satellites);
  std::vector<KeplerElements> elements;
  elements.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    elements.push_back(recipe_elements(recipe, k));
    require_orbit_above_surface(elements.back(),
                                "formation: satellite " + std::to_string(k + 1) +
                                    " of the recipe (a = " + number(units::re_to_km(elements.back().a)) + " km)");
  }

  std::vector<const SatelliteOverride*> replacement(n, nullptr);
  for (const SatelliteOverride& over : overrides) {
    const std::string what = "formation: override of satellite " + std::to_string(over.index);
    if (over.index < 1 || over.index > recipe.satellites) {
      throw std::invalid_argument(what + ": index outside 1.." + std::to_string(recipe.satellites));
    }
    if (over.elements.has_value() == over.state.has_value()) {
      throw std::invalid_argument(what + ": give exactly one of elements or state");
    }
    if (replacement[over.index - 1] != nullptr) throw std::invalid_argument(what + ": given more than once");
    if (over.elements) require_orbit_above_surface(*over.elements, what);
    if (over.state && !(over.state->r.allFinite() && over.state->v.allFinite())) {
      throw std::invalid_argument(what + ": the state is not finite");
    }
    replacement[over.index - 1] = &over;
  }

  FormationState formation;
  formation.t_tu = 0.0;
  formation.r.reserve(n);
  formation.v.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const SatelliteOverride* over = replacement[k];
    const CartesianState state = over == nullptr ? elements_to_state(elements[k])
                                 : over->state   ? *over->state
                                                 : elements_to_state(*over->elements);
    formation.r.push_back(state.r);
    formation.v.push_back(state.v);
  }
  return formation;
}

}  // namespace ff

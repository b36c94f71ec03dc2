// [formation] (the paper's recipe) and [[satellite]] overrides.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "app/interchange/oem_import.hpp"
#include "app/scenario/scenario_sections.hpp"
#include "sim/units.hpp"

namespace ff::scenario_toml {

namespace {

// More satellites would make the O(N^2) pairwise thrust and the output files unwieldy; the
// paper uses at most six.
constexpr int kMaxSatellites = 1000;

std::string km(double x_km) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.6g km", x_km);
  return buffer;
}

const std::string kSurface = " (R_E = 6378.137 km)";
// The largest semi-major axis accepted: the Moon's mean distance. Beyond it the Moon's pull is
// no longer a perturbation of the Earth's (the Earth's Hill sphere ends at ~1.5e6 km), so an
// orbit there is outside every model of this program; a value that large is most often metres
// typed as kilometres.
constexpr double kLargestSemiMajorAxisKm = 384400.0;

// e in [0, 1) and i in [0, 180] deg, at the keys' values.
void check_e(const TableReader& t, double e) {
  if (!(e >= 0.0 && e < 1.0)) t.fail("e", "eccentricity must be in [0, 1), got " + to_text(e));
}
void check_i(const TableReader& t, double i_deg) {
  if (!(i_deg >= 0.0 && i_deg <= 180.0)) t.fail("i_deg", "inclination must be in [0, 180] deg, got " + to_text(i_deg));
}

// a at most kLargestSemiMajorAxisKm, blamed on `key`.
void check_below_the_moon(const TableReader& t, std::string_view key, double a_km) {
  if (!(a_km <= kLargestSemiMajorAxisKm)) {
    t.fail(key, "semi-major axis " + km(a_km) + " is beyond the Moon's distance " + km(kLargestSemiMajorAxisKm) +
                    ", outside the Earth-dominated region that the force models describe (metres typed as km?)");
  }
}

// a above the surface (blamed on a_key) and the perigee a (1 - e) above it (blamed on e if it
// was written in this table, else on a_key).
void check_orbit_above_surface(const TableReader& t, std::string_view a_key, double a_km, double e) {
  if (!(a_km > units::earth_radius_km)) {
    t.fail(a_key, "semi-major axis " + km(a_km) + " is not above the Earth's surface" + kSurface);
  }
  check_below_the_moon(t, a_key, a_km);
  const double perigee_km = a_km * (1.0 - e);
  if (!(perigee_km > units::earth_radius_km)) {
    t.fail(t.has("e") ? "e" : a_key,
           "perigee a (1 - e) = " + km(perigee_km) + " is below the Earth's surface" + kSurface);
  }
}

}  // namespace

FormationRecipe read_formation(const Source& source, const toml::table* table) {
  const TableReader t(source, table_or_empty(table), "formation", header_of(table),
                      {"satellites", "a_km", "delta_a_km", "e", "i_deg", "raan_deg", "argp_deg", "mean_anomaly_deg"});
  FormationRecipe r;
  r.satellites = t.integer_in("satellites", 1, kMaxSatellites).value_or(r.satellites);
  r.a_km = t.number("a_km").value_or(r.a_km);
  r.delta_a_km = t.number("delta_a_km").value_or(r.delta_a_km);
  r.e = t.number("e").value_or(r.e);
  r.i_deg = t.number("i_deg").value_or(r.i_deg);
  r.raan_deg = t.number("raan_deg").value_or(r.raan_deg);
  r.argp_deg = t.number("argp_deg").value_or(r.argp_deg);
  r.mean_anomaly_deg = t.number("mean_anomaly_deg").value_or(r.mean_anomaly_deg);

  // Independent checks, each reported on its own; the satellites' orbits only when a and e are valid.
  const bool e_valid = source.attempt([&] { check_e(t, r.e); });
  source.attempt([&] { check_i(t, r.i_deg); });
  if (e_valid && source.attempt([&] { check_orbit_above_surface(t, "a_km", r.a_km, r.e); })) {
    // The other satellites differ only in a: a negative delta_a may take one of them down, a
    // large one beyond the Moon.
    source.attempt([&] {
      for (int k = 2; k <= r.satellites; ++k) {
        const double a_k_km = r.a_km + (k - 1) * r.delta_a_km;
        if (!(a_k_km * (1.0 - r.e) > units::earth_radius_km)) {
          t.fail("delta_a_km", "satellite " + std::to_string(k) + " gets a = " + km(a_k_km) + " and perigee " +
                                   km(a_k_km * (1.0 - r.e)) + ", below the Earth's surface" + kSurface);
        }
        if (!(a_k_km <= kLargestSemiMajorAxisKm)) {
          t.fail("delta_a_km", "satellite " + std::to_string(k) + " gets a = " + km(a_k_km) +
                                   ", beyond the Moon's distance " + km(kLargestSemiMajorAxisKm));
        }
      }
    });
  }
  return r;
}

namespace {

const std::vector<std::string_view> kElementKeys = {"a_km", "e", "i_deg", "raan_deg", "argp_deg", "mean_anomaly_deg"};
const std::vector<std::string_view> kStateKeys = {"r_km", "v_kmps"};
const std::vector<std::string_view> kOemKeys = {"oem", "oem_object"};

KeplerElements read_override_elements(const TableReader& t, const FormationRecipe& recipe, int index) {
  KeplerElements el = recipe_elements(recipe, static_cast<std::size_t>(index - 1));
  const double a_km = t.number("a_km").value_or(units::re_to_km(el.a));
  el.a = units::km_to_re(a_km);
  el.e = t.number("e").value_or(el.e);
  const double i_deg = t.number("i_deg").value_or(el.i_rad / units::deg);
  el.i_rad = i_deg * units::deg;
  if (auto x = t.number("raan_deg")) el.raan_rad = *x * units::deg;
  if (auto x = t.number("argp_deg")) el.argp_rad = *x * units::deg;
  if (auto x = t.number("mean_anomaly_deg")) el.mean_anomaly_rad = *x * units::deg;
  const bool e_valid = t.source().attempt([&] { check_e(t, el.e); });
  t.source().attempt([&] { check_i(t, i_deg); });
  if (e_valid) check_orbit_above_surface(t, "a_km", a_km, el.e);
  return el;
}

// The state of `oem_object` in the OEM file `oem` at the epoch; errors inside the OEM are reported
// at the key, with the OEM's own FILE:LINE:COL.
CartesianState read_oem_state(const TableReader& t, const Epoch& epoch, const std::filesystem::path& base_dir) {
  const auto oem_file = t.string("oem");
  if (!oem_file) throw Source::FollowOnError{};  // not a string: already reported
  const std::string file = *oem_file;
  if (file.empty()) t.fail("oem", "must name an OEM file");
  const auto object = t.string("oem_object");
  if (!object) t.fail_header("missing " + t.qualified("oem_object") + " (the OBJECT_NAME to start from)");
  std::filesystem::path path(file);
  if (path.is_relative()) path = base_dir / path;
  try {
    const oem::Message message = oem::read_file(path);
    const StateVector x = oem::inertial_state_at(message, path, *object, epoch);
    return CartesianState{x.r / units::earth_radius_km, x.v / units::velocity_unit_kmps};
  } catch (const oem::OemError& e) {
    t.fail("oem", e.what());
  }
  return {};
}

// Orbit checks of a Cartesian start (the key blamed for the position and the velocity).
void check_state(const TableReader& t, const CartesianState& s, std::string_view r_key, std::string_view v_key);

CartesianState read_override_state(const TableReader& t) {
  for (std::string_view key : kStateKeys) {
    if (!t.has(key)) t.fail_header("missing " + t.qualified(key) + " (r_km and v_kmps go together)");
  }
  CartesianState s;
  s.r = t.source().vector3(*t.find("r_km"), t.qualified("r_km")) / units::earth_radius_km;
  s.v = t.source().vector3(*t.find("v_kmps"), t.qualified("v_kmps")) / units::velocity_unit_kmps;
  check_state(t, s, "r_km", "v_kmps");
  return s;
}

void check_state(const TableReader& t, const CartesianState& s, std::string_view r_key, std::string_view v_key) {
  const double r_km = units::re_to_km(s.r.norm());
  if (!(r_km > units::earth_radius_km))
    t.fail(r_key, "|r| = " + km(r_km) + " is not above the Earth's surface" + kSurface);
  // Two-body orbit of the state (mu = 1): vis-viva for a, p = h^2 = a (1 - e^2) for e.
  const double inverse_a = 2.0 / s.r.norm() - s.v.squaredNorm();
  if (!(inverse_a > 0.0)) t.fail(v_key, "the state is not a bound orbit (speed at or above escape speed)");
  const double a = 1.0 / inverse_a;
  check_below_the_moon(t, v_key, units::re_to_km(a));
  const double e = std::sqrt(std::max(0.0, 1.0 - s.r.cross(s.v).squaredNorm() / a));
  const double perigee_km = units::re_to_km(a * (1.0 - e));
  if (!(perigee_km > units::earth_radius_km)) {
    t.fail(v_key, "the orbit's perigee " + km(perigee_km) + " is below the Earth's surface" + kSurface);
  }
}

}  // namespace

std::vector<SatelliteOverride> read_satellites(const Source& source, const toml::array& satellites,
                                               const FormationRecipe& recipe, const Epoch& epoch,
                                               const std::filesystem::path& base_dir) {
  std::vector<SatelliteOverride> overrides;
  std::vector<bool> seen(static_cast<std::size_t>(recipe.satellites) + 1, false);
  std::vector<std::string_view> valid_keys = {"index"};
  valid_keys.insert(valid_keys.end(), kElementKeys.begin(), kElementKeys.end());
  valid_keys.insert(valid_keys.end(), kStateKeys.begin(), kStateKeys.end());
  valid_keys.insert(valid_keys.end(), kOemKeys.begin(), kOemKeys.end());

  for (const toml::node& node : satellites)
    source.attempt([&] {
      const toml::table& table = source.table(node, "satellite (a [[satellite]] table)");
      const TableReader t(source, table, "satellite", position_of(table), valid_keys);
      const auto index = t.integer("index");
      if (!index) t.fail_header("missing satellite.index (the 1-based number of the satellite it replaces)");
      if (*index < 1 || *index > recipe.satellites) {
        t.fail("index", "must be in [1, " + std::to_string(recipe.satellites) + "] (formation.satellites), got " +
                            std::to_string(*index));
      }
      if (seen[static_cast<std::size_t>(*index)])
        t.fail("index", "satellite " + std::to_string(*index) + " is given twice");
      seen[static_cast<std::size_t>(*index)] = true;

      for (std::string_view element : kElementKeys) {
        for (std::string_view state : kStateKeys) t.exclusive(element, state);
        t.exclusive(element, "oem");
      }
      for (std::string_view state : kStateKeys) t.exclusive(state, "oem");
      if (t.has("oem_object") && !t.has("oem")) t.fail("oem_object", "needs satellite.oem (the OEM file to read)");
      SatelliteOverride o;
      o.index = static_cast<int>(*index);
      if (t.has("oem")) {
        o.state = read_oem_state(t, epoch, base_dir);
        check_state(t, *o.state, "oem", "oem");
      } else if (t.has("r_km") || t.has("v_kmps")) {
        o.state = read_override_state(t);
      } else {
        bool any_element = false;
        for (std::string_view key : kElementKeys) any_element = any_element || t.has(key);
        if (!any_element) t.fail_header("gives neither orbital elements nor r_km and v_kmps");
        o.elements = read_override_elements(t, recipe, o.index);
      }
      overrides.push_back(o);
    });
  return overrides;
}

}  // namespace ff::scenario_toml

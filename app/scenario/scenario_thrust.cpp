// [thrust]: the thruster law R12(Delta) = sum_n c_n Delta^n, which satellites thrust, and how.
#include <cmath>
#include <cstdint>
#include <string>

#include "app/scenario/scenario_sections.hpp"
#include "sim/units.hpp"

namespace ff::scenario_toml {

namespace {

// Default law: the paper's constant repulsive acceleration of 1e-6 GM_E / R_E^2 ("1e-6 g").
constexpr double kDefaultEpsilon = 1e-6;
// Limits on the law (absurd values are input errors, not runs that stop at once): a coefficient
// of 10 GM_E / R_E^2 is ten times the surface gravity, far beyond any thruster (the paper's are
// 1e-6); powers beyond +-10 make Delta^n over- or underflow across a formation's distances.
constexpr double kLargestCoefficient = 10.0;
constexpr double kLargestPower = 10.0;

std::string law_limits_error(const PowerTerm& term) {
  if (!(std::abs(term.power) <= kLargestPower)) return "power n = " + to_text(term.power) + " is outside [-10, 10]";
  if (!(std::abs(term.coefficient) <= kLargestCoefficient))
    return "coefficient " + to_text(term.coefficient) +
           " is outside [-10, 10] GM_E/R_E^2 (ten times the surface gravity)";
  return {};
}

std::vector<PowerTerm> read_terms(const TableReader& t) {
  const toml::array* terms_array = t.array("terms");
  if (terms_array == nullptr) throw Source::FollowOnError{};  // not an array: already reported
  const toml::array& terms = *terms_array;
  std::vector<PowerTerm> out;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const std::string what = t.qualified("terms") + "[" + std::to_string(k) + "]";
    const toml::array& pair = t.source().array(terms[k], what);
    if (pair.size() != 2)
      t.source().fail(terms[k], what + ": expected [n, c_n], got " + std::to_string(pair.size()) + " values");
    PowerTerm term;
    term.power = t.source().number(pair[0], what + " power n");
    term.coefficient = t.source().number(pair[1], what + " coefficient c_n");
    if (term.power == 0.0) t.source().fail(pair[0], what + ": power n = 0 is a constant potential and exerts no force");
    if (const std::string why = law_limits_error(term); !why.empty()) t.source().fail(terms[k], what + ": " + why);
    for (const PowerTerm& earlier : out) {
      if (earlier.power == term.power)
        t.source().fail(pair[0], what + ": power n = " + to_text(term.power) + " is given twice");
    }
    out.push_back(term);
  }
  return out;
}

std::vector<PowerTerm> read_power_law(const TableReader& t) {
  PowerTerm term;
  term.power = t.number("power").value_or(1.0);
  if (term.power == 0.0) t.fail("power", "must not be 0 (a constant potential exerts no force)");
  if (const auto epsilon = t.number("epsilon")) {
    term.coefficient = *epsilon;
  } else if (const auto epsilon_mps2 = t.number("epsilon_mps2")) {
    if (term.power != 1.0) {
      t.fail("power", "epsilon_mps2 is an acceleration and needs power = 1; give epsilon in paper units instead");
    }
    term.coefficient = *epsilon_mps2 / units::accel_unit_mps2;
  } else {
    term.coefficient = kDefaultEpsilon;
  }
  if (const std::string why = law_limits_error(term); !why.empty())
    t.fail(!(std::abs(term.power) <= kLargestPower) ? "power" : t.has("epsilon") ? "epsilon" : "epsilon_mps2", why);
  return {term};
}

std::vector<bool> read_thrusters(const TableReader& t, int satellites) {
  const toml::node* node = t.find("thrusters");
  if (node == nullptr) return {};
  if (const auto* s = node->as_string()) {
    if (s->get() != "all")
      t.fail("thrusters", "expected \"all\" or a list of satellite indices, got \"" + s->get() + "\"");
    return {};
  }
  if (!node->is_array()) t.fail("thrusters", "expected \"all\" or a list of 1-based satellite indices such as [2]");
  const toml::array& list = *node->as_array();
  std::vector<bool> has_thruster(static_cast<std::size_t>(satellites), false);
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string what = t.qualified("thrusters") + "[" + std::to_string(k) + "]";
    const std::int64_t index = t.source().integer(list[k], what);
    if (index < 1 || index > satellites) {
      t.source().fail(list[k], what + ": satellite index must be in [1, " + std::to_string(satellites) +
                                   "] (formation.satellites), got " + std::to_string(index));
    }
    const auto slot = static_cast<std::size_t>(index - 1);
    if (has_thruster[slot])
      t.source().fail(list[k], what + ": satellite " + std::to_string(index) + " is listed twice");
    has_thruster[slot] = true;
  }
  return has_thruster;
}

}  // namespace

ThrustConfig read_thrust(const Source& source, const toml::table* table, int satellites) {
  const TableReader t(
      source, table_or_empty(table), "thrust", header_of(table),
      {"epsilon", "epsilon_mps2", "power", "terms", "thrusters", "coupling", "direction_noise", "seed"});
  // Independent checks, each reported on its own.
  bool law_read = source.attempt([&] { t.exclusive("epsilon", "epsilon_mps2"); });
  for (std::string_view key : {"epsilon", "epsilon_mps2", "power"}) {
    law_read = source.attempt([&] { t.exclusive(key, "terms"); }) && law_read;
  }

  ThrustConfig c;
  if (law_read) law_read = source.attempt([&] { c.terms = t.has("terms") ? read_terms(t) : read_power_law(t); });
  source.attempt([&] { c.has_thruster = read_thrusters(t, satellites); });
  source.attempt([&] {
    if (const auto coupling = t.string("coupling")) {
      if (*coupling == "mean_direction") {
        c.coupling = ThrustCoupling::mean_direction;
      } else if (*coupling == "pairwise") {
        c.coupling = ThrustCoupling::pairwise;
      } else {
        t.fail("coupling", "unknown coupling \"" + *coupling + "\"; valid: \"mean_direction\", \"pairwise\"");
      }
    }
    // mean_direction is defined for the constant law only (sim/thrust/thrust.hpp): other laws default to
    // pairwise, and asking for mean_direction with them is an error at the coupling key.
    const bool constant_law = c.terms.empty() || (c.terms.size() == 1 && c.terms[0].power == 1.0);
    if (law_read && !constant_law && c.coupling == ThrustCoupling::mean_direction) {
      if (t.has("coupling"))
        t.fail("coupling",
               "mean_direction is defined for the constant law only (one term with power 1); use \"pairwise\"");
      c.coupling = ThrustCoupling::pairwise;
    }
  });
  source.attempt([&] {
    c.direction_noise = t.number("direction_noise").value_or(c.direction_noise);
    if (!(c.direction_noise >= 0.0 && c.direction_noise < 1.0)) {
      t.fail("direction_noise", "must be a fraction in [0, 1), got " + to_text(c.direction_noise));
    }
  });
  source.attempt([&] {
    if (const auto seed = t.integer("seed")) {
      if (*seed < 0) t.fail("seed", "must be a non-negative integer, got " + std::to_string(*seed));
      c.seed = static_cast<std::uint64_t>(*seed);
    }
  });
  return c;
}

}  // namespace ff::scenario_toml

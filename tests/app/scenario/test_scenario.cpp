// Scenario files: every key lands in the Scenario struct with the documented unit conversion,
// the defaults are those of docs/SCENARIOS.md, and every shipped scenario file parses.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <set>

#include <erfa.h>

#include "sim/integrators/integrator.hpp"
#include "sim/units.hpp"
#include "support/scenario_support.hpp"

namespace ff::test {
namespace {

// Relative closeness. Conversions here are one or two floating-point operations, so 4 ulp-ish
// (1e-15) covers the rounding; parsing a decimal literal is exact to the nearest double.
bool near_rel(double actual, double expected, double tol = 1e-15) {
  return std::abs(actual - expected) <= tol * std::max(std::abs(expected), 1e-300);
}

TEST(ScenarioCheck, NearRelRejectsAPerturbedValue) {
  EXPECT_TRUE(near_rel(1.0 + 1e-16, 1.0));
  EXPECT_FALSE(near_rel(1.0 + 1e-14, 1.0));
}

const char* const kEveryKey = R"(title = "Every key"
[model]
gravity = "harmonics"
field = "other"
degree = 20
order = 12
earth_rotation = false
third_bodies = ["moon", "sun"]
epoch = "2020-03-04T05:06:07.25"
[thrust]
epsilon = -2.5e-6
power = 1
thrusters = [3, 1]
coupling = "pairwise"
direction_noise = 0.1
seed = 42
[formation]
satellites = 3
a_km = 7100.0
delta_a_km = 2.5
e = 0.02
i_deg = 50.0
raan_deg = 10.0
argp_deg = 20.0
mean_anomaly_deg = 30.0
[[satellite]]
index = 2
e = 0.03
raan_deg = 15
[[satellite]]
index = 3
r_km = [7000.0, 100.0, -50.0]
v_kmps = [0.1, 7.5, 1.2]
[integrator]
method = "gauss_jackson8"
tolerance = 1e-10
[run]
duration_days = 30
sample_tu = 2
)";

TEST(Scenario, EveryKeyIsParsed) {
  const Scenario s = parse(kEveryKey);
  EXPECT_EQ(s.title, "Every key");
  EXPECT_TRUE(s.path.empty());

  EXPECT_EQ(s.gravity.kind, GravityKind::harmonics);
  EXPECT_EQ(s.field_name, "other");
  EXPECT_EQ(s.gravity.field_path, (scratch().asset_dir / "gravity" / "other.gfc").string());
  EXPECT_EQ(s.gravity.degree, 20);
  EXPECT_EQ(s.gravity.order, 12);
  EXPECT_FALSE(s.gravity.earth_rotation);
  EXPECT_TRUE(s.gravity.sun);
  EXPECT_TRUE(s.gravity.moon);
  // 2020-03-04 is MJD 58912 (2020-01-01 is MJD 58849, plus 31 + 29 + 3 days), JD 2458912.5;
  // 05:06:07.25 is 18367.25 s into the day. The fraction to 1e-12 days (0.1 us): a few ulp of
  // the day fraction.
  EXPECT_DOUBLE_EQ(s.gravity.epoch.jd1_tt, 2458912.5);
  EXPECT_NEAR(s.gravity.epoch.jd2_tt, 18367.25 / 86400.0, 1e-12);

  ASSERT_EQ(s.thrust.terms.size(), 1u);
  EXPECT_EQ(s.thrust.terms[0].power, 1.0);
  EXPECT_EQ(s.thrust.terms[0].coefficient, -2.5e-6);  // negative: an attractive constant force
  EXPECT_EQ(s.thrust.has_thruster, (std::vector<bool>{true, false, true}));
  EXPECT_EQ(s.thrust.coupling, ThrustCoupling::pairwise);
  EXPECT_EQ(s.thrust.direction_noise, 0.1);
  EXPECT_EQ(s.thrust.seed, 42u);

  EXPECT_EQ(s.formation.satellites, 3);
  EXPECT_EQ(s.formation.a_km, 7100.0);
  EXPECT_EQ(s.formation.delta_a_km, 2.5);
  EXPECT_EQ(s.formation.e, 0.02);
  EXPECT_EQ(s.formation.i_deg, 50.0);
  EXPECT_EQ(s.formation.raan_deg, 10.0);
  EXPECT_EQ(s.formation.argp_deg, 20.0);
  EXPECT_EQ(s.formation.mean_anomaly_deg, 30.0);

  ASSERT_EQ(s.overrides.size(), 2u);
  const SatelliteOverride& o2 = s.overrides[0];
  EXPECT_EQ(o2.index, 2);
  ASSERT_TRUE(o2.elements.has_value());
  EXPECT_FALSE(o2.state.has_value());
  // Given: e and raan. Taken from the recipe's satellite 2: a + delta_a, i, omega + 120 deg,
  // M - 120 deg.
  EXPECT_TRUE(near_rel(o2.elements->a, (7100.0 + 2.5) / 6378.137));
  EXPECT_EQ(o2.elements->e, 0.03);
  EXPECT_TRUE(near_rel(o2.elements->i_rad, 50.0 * std::numbers::pi / 180.0));
  EXPECT_TRUE(near_rel(o2.elements->raan_rad, 15.0 * std::numbers::pi / 180.0));
  EXPECT_TRUE(near_rel(o2.elements->argp_rad, 140.0 * std::numbers::pi / 180.0));
  EXPECT_TRUE(near_rel(o2.elements->mean_anomaly_rad, -90.0 * std::numbers::pi / 180.0));

  const SatelliteOverride& o3 = s.overrides[1];
  EXPECT_EQ(o3.index, 3);
  ASSERT_TRUE(o3.state.has_value());
  EXPECT_FALSE(o3.elements.has_value());
  // Paper units: R_E = 6378.137 km, velocity unit R_E / 806.811064922699 s.
  const double v_unit_kmps = 6378.137 / 806.811064922699;
  EXPECT_TRUE(near_rel(o3.state->r.x(), 7000.0 / 6378.137));
  EXPECT_TRUE(near_rel(o3.state->r.y(), 100.0 / 6378.137));
  EXPECT_TRUE(near_rel(o3.state->r.z(), -50.0 / 6378.137));
  EXPECT_TRUE(near_rel(o3.state->v.x(), 0.1 / v_unit_kmps));
  EXPECT_TRUE(near_rel(o3.state->v.y(), 7.5 / v_unit_kmps));
  EXPECT_TRUE(near_rel(o3.state->v.z(), 1.2 / v_unit_kmps));

  EXPECT_EQ(s.integrator.method, "gauss_jackson8");
  EXPECT_EQ(s.integrator.tolerance, 1e-10);
  // One day is 86400 / 806.811064922699 = 107.0882 tu.
  EXPECT_TRUE(near_rel(s.run.duration_tu, 30.0 * 86400.0 / 806.811064922699));
  EXPECT_EQ(s.run.sample_tu, 2.0);
}

TEST(Scenario, DefaultsOfAMinimalFile) {
  const Scenario s = parse("title = \"minimal\"\n[run]\nduration_tu = 3000\n");
  EXPECT_EQ(s.gravity.kind, GravityKind::j2);
  EXPECT_TRUE(s.field_name.empty());
  EXPECT_TRUE(s.gravity.field_path.empty());
  EXPECT_TRUE(s.gravity.earth_rotation);
  EXPECT_FALSE(s.gravity.sun);
  EXPECT_FALSE(s.gravity.moon);
  // 2015-01-01T00:00:00 TT = JD 2457023.5.
  EXPECT_EQ(s.gravity.epoch.jd1_tt + s.gravity.epoch.jd2_tt, 2457023.5);

  ASSERT_EQ(s.thrust.terms.size(), 1u);
  EXPECT_EQ(s.thrust.terms[0].power, 1.0);
  EXPECT_EQ(s.thrust.terms[0].coefficient, 1e-6);
  EXPECT_TRUE(s.thrust.has_thruster.empty());  // every satellite
  EXPECT_EQ(s.thrust.coupling, ThrustCoupling::mean_direction);
  EXPECT_EQ(s.thrust.direction_noise, 0.0);
  EXPECT_EQ(s.thrust.seed, 1u);

  EXPECT_EQ(s.formation.satellites, 2);
  EXPECT_EQ(s.formation.a_km, 7000.0);
  EXPECT_EQ(s.formation.delta_a_km, 1.0);
  EXPECT_EQ(s.formation.e, 0.01);
  EXPECT_EQ(s.formation.i_deg, 30.0);
  EXPECT_EQ(s.formation.raan_deg, 0.0);
  EXPECT_EQ(s.formation.argp_deg, 0.0);
  EXPECT_EQ(s.formation.mean_anomaly_deg, 0.0);
  EXPECT_TRUE(s.overrides.empty());

  EXPECT_EQ(s.integrator.method, "");  // chosen by default_integrator when the run is built
  EXPECT_EQ(s.integrator.tolerance, 1e-12);
  EXPECT_EQ(s.run.duration_tu, 3000.0);
  EXPECT_EQ(s.run.sample_tu, 0.5);
}

TEST(Scenario, HarmonicsDefaults) {
  const Scenario s = parse("title = \"t\"\n[model]\ngravity = \"harmonics\"\n[run]\nduration_tu = 1\n");
  EXPECT_EQ(s.field_name, "egm96_to36");
  EXPECT_EQ(s.gravity.field_path, (scratch().asset_dir / "gravity" / "egm96_to36.gfc").string());
  EXPECT_EQ(s.gravity.degree, 36);
  EXPECT_EQ(s.gravity.order, 36);
  // order follows degree unless given.
  const Scenario d = parse("title = \"t\"\n[model]\ngravity = \"harmonics\"\ndegree = 8\n[run]\nduration_tu = 1\n");
  EXPECT_EQ(d.gravity.order, 8);
}

TEST(Scenario, FieldPathsResolveAgainstTheScenarioFolder) {
  auto field_of = [](const std::string& field) {
    return parse("title = \"t\"\n[model]\ngravity = \"harmonics\"\nfield = \"" + field +
                 "\"\n[run]\nduration_tu = 1\n");
  };
  EXPECT_EQ(field_of("local.gfc").gravity.field_path, (scratch().base_dir / "local.gfc").string());
  EXPECT_EQ(field_of("fields/sub.gfc").gravity.field_path, (scratch().base_dir / "fields" / "sub.gfc").string());
  EXPECT_EQ(field_of("./fields/../local.gfc").gravity.field_path, (scratch().base_dir / "local.gfc").string());
  const std::string absolute = (scratch().asset_dir / "gravity" / "other.gfc").string();
  const Scenario a = field_of(absolute);
  EXPECT_EQ(a.gravity.field_path, absolute);
  EXPECT_EQ(a.field_name, absolute);
}

TEST(Scenario, UnitConversionsAndAlternatives) {
  // epsilon_mps2 / (GM_E / R_E^2) with GM_E / R_E^2 = 6378137 m / (806.811064922699 s)^2.
  const Scenario m = parse("title = \"t\"\n[thrust]\nepsilon_mps2 = 1e-5\n[run]\nduration_tu = 1\n");
  EXPECT_TRUE(near_rel(m.thrust.terms[0].coefficient, 1e-5 * 806.811064922699 * 806.811064922699 / 6378137.0));
  EXPECT_EQ(m.thrust.terms[0].power, 1.0);
  // A power other than 1 keeps epsilon as the coefficient c_n.
  const Scenario p = parse("title = \"t\"\n[thrust]\nepsilon = 3e-9\npower = -1.5\n[run]\nduration_tu = 1\n");
  ASSERT_EQ(p.thrust.terms.size(), 1u);
  EXPECT_EQ(p.thrust.terms[0].power, -1.5);
  EXPECT_EQ(p.thrust.terms[0].coefficient, 3e-9);
  // terms, in file order; integers are accepted for floats.
  const Scenario t = parse("title = \"t\"\n[thrust]\nterms = [[1, 1e-6], [-1, 2], [2, 0.5]]\n[run]\nduration_tu = 1\n");
  ASSERT_EQ(t.thrust.terms.size(), 3u);
  EXPECT_EQ(t.thrust.terms[1].power, -1.0);
  EXPECT_EQ(t.thrust.terms[1].coefficient, 2.0);
  EXPECT_EQ(t.thrust.terms[2].power, 2.0);
  EXPECT_EQ(t.thrust.terms[2].coefficient, 0.5);
  // An empty terms list: no thrust; an empty thrusters list: no satellite thrusts.
  EXPECT_TRUE(parse("title = \"t\"\n[thrust]\nterms = []\n[run]\nduration_tu = 1\n").thrust.terms.empty());
  EXPECT_EQ(parse("title = \"t\"\n[thrust]\nthrusters = []\n[run]\nduration_tu = 1\n").thrust.has_thruster,
            (std::vector<bool>{false, false}));
  EXPECT_TRUE(
      parse("title = \"t\"\n[thrust]\nthrusters = \"all\"\n[run]\nduration_tu = 1\n").thrust.has_thruster.empty());
  // A run shorter than the default sampling interval is sampled at its end.
  EXPECT_EQ(parse("title = \"t\"\n[run]\nduration_tu = 0.2\n").run.sample_tu, 0.2);
  // Integers where floats are expected.
  const Scenario f = parse("title = \"t\"\n[formation]\na_km = 7000\ne = 0\n[run]\nduration_tu = 1\n");
  EXPECT_EQ(f.formation.a_km, 7000.0);
  EXPECT_EQ(f.formation.e, 0.0);
}

TEST(Scenario, EpochForms) {
  auto epoch_of = [](const std::string& value) {
    return parse("title = \"t\"\n[model]\nepoch = " + value + "\n[run]\nduration_tu = 1\n").gravity.epoch;
  };
  // J2000.0 is 2000-01-01T12:00:00 TT = JD 2451545.0 by definition.
  const Epoch j2000 = epoch_of("\"2000-01-01T12:00:00\"");
  EXPECT_EQ(j2000.jd1_tt + j2000.jd2_tt, 2451545.0);
  // Fractional seconds: 0.5 s after J2000.0. The day fraction is kept separately, so the
  // half second survives to ~1e-16 days.
  const Epoch half = epoch_of("\"2000-01-01T12:00:00.5\"");
  EXPECT_EQ(half.jd1_tt, 2451544.5);
  EXPECT_NEAR(half.jd2_tt, 0.5 + 0.5 / 86400.0, 1e-15);
  // A TOML local date-time means the same as the string.
  const Epoch native = epoch_of("2000-01-01T12:00:00.5");
  EXPECT_EQ(native.jd1_tt, half.jd1_tt);
  EXPECT_NEAR(native.jd2_tt, half.jd2_tt, 1e-15);
  // Agreement with ERFA itself for an arbitrary instant.
  double d1 = 0.0, d2 = 0.0;
  ASSERT_EQ(eraDtf2d("TT", 2099, 12, 31, 23, 59, 59.999, &d1, &d2), 0);
  const Epoch late = epoch_of("\"2099-12-31T23:59:59.999\"");
  EXPECT_EQ(late.jd1_tt, d1);
  EXPECT_EQ(late.jd2_tt, d2);
}

TEST(Scenario, LoadScenarioSetsThePathAndResolvesFieldsNextToTheFile) {
  const auto file = scratch().base_dir / "loaded.toml";
  std::ofstream(file) << "title = \"loaded\"\n[model]\ngravity = \"harmonics\"\nfield = \"fields/sub.gfc\"\n"
                         "[run]\nduration_tu = 5\n";
  const Scenario s = load_scenario(file, scratch().asset_dir);
  EXPECT_EQ(s.path, file);
  EXPECT_EQ(s.title, "loaded");
  EXPECT_EQ(s.gravity.field_path, (scratch().base_dir / "fields" / "sub.gfc").string());
}

// ---- The shipped scenario files ----

std::filesystem::path shipped(const std::string& name) {
  return std::filesystem::path(FORMFLIGHT_ASSET_DIR) / "scenarios" / name;
}

TEST(ShippedScenarios, EveryFileParses) {
  const std::filesystem::path assets = FORMFLIGHT_ASSET_DIR;
  std::set<std::string> names;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(FORMFLIGHT_ASSET_DIR) / "scenarios")) {
    if (entry.path().extension() != ".toml") continue;
    names.insert(entry.path().filename().string());
    EXPECT_NO_THROW({
      const Scenario s = load_scenario(entry.path(), assets);
      EXPECT_FALSE(s.title.empty());
    }) << entry.path();
  }
  const std::set<std::string> expected = {"tandem.toml",
                                          "tandem_two_body.toml",
                                          "tandem_j2.toml",
                                          "tandem_full_i10.toml",
                                          "tandem_full_i30.toml",
                                          "tandem_full_i50.toml",
                                          "tandem_full_i70.toml",
                                          "tandem_full_i90.toml",
                                          "tandem_one_thruster.toml",
                                          "tandem_attractive.toml",
                                          "triangle.toml",
                                          "triangle_noisy.toml",
                                          "triangle_thruster_failure.toml",
                                          "cluster6.toml"};
  EXPECT_EQ(names, expected);
}

TEST(ShippedScenarios, ContentsMatchThePaper) {
  const std::filesystem::path assets = FORMFLIGHT_ASSET_DIR;
  const Scenario tandem = load_scenario(shipped("tandem.toml"), assets);
  EXPECT_EQ(tandem.gravity.kind, GravityKind::j2);
  EXPECT_EQ(tandem.formation.satellites, 2);
  EXPECT_EQ(tandem.formation.i_deg, 30.0);
  EXPECT_EQ(tandem.run.duration_tu, 3000.0);

  EXPECT_EQ(load_scenario(shipped("tandem_two_body.toml"), assets).gravity.kind, GravityKind::point);
  for (int i : {10, 30, 50, 70, 90}) {
    const Scenario full = load_scenario(shipped("tandem_full_i" + std::to_string(i) + ".toml"), assets);
    EXPECT_EQ(full.gravity.kind, GravityKind::harmonics);
    EXPECT_EQ(full.gravity.degree, 36);
    EXPECT_EQ(full.gravity.order, 36);
    EXPECT_TRUE(full.gravity.sun && full.gravity.moon && full.gravity.earth_rotation);
    EXPECT_EQ(full.formation.i_deg, i);
    EXPECT_EQ(full.run.duration_tu, 1e5);
  }
  EXPECT_EQ(load_scenario(shipped("tandem_one_thruster.toml"), assets).thrust.has_thruster,
            (std::vector<bool>{false, true}));
  EXPECT_EQ(load_scenario(shipped("triangle.toml"), assets).formation.satellites, 3);
  EXPECT_EQ(load_scenario(shipped("triangle_noisy.toml"), assets).thrust.direction_noise, 0.1);
  EXPECT_EQ(load_scenario(shipped("cluster6.toml"), assets).formation.satellites, 6);
}

// The attractive law's coefficient is chosen so that the force c / Delta^2, averaged over the
// relative orbit Delta(w) = a e~ sqrt(cos^2 w + 4 sin^2 w) (theta = 0), equals eps = 1e-6.
// Checked here by quadrature, independently of the closed form in the file's comment.
TEST(ShippedScenarios, AttractiveCoefficientGivesTheConstantThrustOnAverage) {
  const Scenario s = load_scenario(shipped("tandem_attractive.toml"), std::filesystem::path(FORMFLIGHT_ASSET_DIR));
  ASSERT_EQ(s.thrust.terms.size(), 1u);
  EXPECT_EQ(s.thrust.terms[0].power, -1.0);
  const double c = s.thrust.terms[0].coefficient;
  const double a_e = s.formation.a_km / units::earth_radius_km * 2.0 * s.formation.e;  // e~ = 2 e (omega + 180 deg)
  const int n = 4096;  // the integrand is smooth and periodic: the trapezoid rule converges geometrically
  double mean_force = 0.0;
  for (int k = 0; k < n; ++k) {
    const double w = units::two_pi * k / n;
    const double delta2 = a_e * a_e * (std::cos(w) * std::cos(w) + 4.0 * std::sin(w) * std::sin(w));
    mean_force += c / delta2 / n;
  }
  // c is written with 7 significant digits: 1e-6 relative.
  EXPECT_TRUE(near_rel(mean_force, 1e-6, 1e-6)) << mean_force;
  EXPECT_FALSE(near_rel(mean_force * 1.00001, 1e-6, 1e-6));  // the same check rejects a 1e-5 error
}

}  // namespace
}  // namespace ff::test

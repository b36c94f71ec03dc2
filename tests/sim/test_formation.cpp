// The formation builder (sim/formation.hpp): the paper's recipe, overrides and validation.
// The states are read back with the independent element code of kepler.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "sim/formation.hpp"
#include "sim/kepler.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

double angle_difference(double a_rad, double b_rad) {
  return std::abs(wrap_pi(wrap_two_pi(a_rad) - wrap_two_pi(b_rad)));
}

// All mean longitudes equal to 1e-14 rad: the recipe's angles are exact sums up to the rounding of
// (k-1) 2 pi / N and of the degree conversion (a few 1e-16 rad), and mean_longitude reads a state
// back to 32 eps = 7e-15 rad (test_kepler).
double mean_longitude_spread(const FormationState& f) {
  const double first = mean_longitude(f.r[0], f.v[0]);
  double spread = 0.0;
  for (std::size_t k = 1; k < f.size(); ++k)
    spread = std::max(spread, angle_difference(mean_longitude(f.r[k], f.v[k]), first));
  return spread;
}
bool mean_longitudes_equal(const FormationState& f) { return mean_longitude_spread(f) <= 1e-14; }

FormationRecipe recipe(int satellites) {
  FormationRecipe r;
  r.satellites = satellites;
  r.a_km = 7000.0;
  r.delta_a_km = 1.0;
  r.e = 0.01;
  r.i_deg = 30.0;
  r.raan_deg = 40.0;
  r.argp_deg = 50.0;
  r.mean_anomaly_deg = 60.0;
  return r;
}

TEST(FormationRecipe, PaperRecipeForTwoThreeSixSatellites) {
  for (int n : {1, 2, 3, 6}) {
    SCOPED_TRACE(n);
    const FormationRecipe rec = recipe(n);
    const FormationState f = build_formation(rec);
    ASSERT_EQ(f.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(f.v.size(), static_cast<std::size_t>(n));
    EXPECT_EQ(f.t_tu, 0.0);
    EXPECT_TRUE(mean_longitudes_equal(f));
    std::printf("N = %d: mean longitude spread %.3g rad\n", n, mean_longitude_spread(f));
    const KeplerElements first = state_to_elements({f.r[0], f.v[0]});
    for (int k = 1; k <= n; ++k) {
      const KeplerElements el = state_to_elements({f.r[k - 1], f.v[k - 1]});
      const double step_rad = (k - 1) * units::two_pi / n;
      // Tolerances as in test_kepler: 64 eps / (1 - e) for a, 64 eps for e, 16 eps / sin i for
      // i and Omega, 64 eps / e for omega and M (e = 0.01: 1.4e-12 rad).
      EXPECT_NEAR(units::re_to_km(el.a), rec.a_km + (k - 1) * rec.delta_a_km, rec.a_km * 64.0 * kEps / (1.0 - rec.e));
      EXPECT_NEAR(el.e, rec.e, 64.0 * kEps);
      EXPECT_NEAR(el.i_rad, rec.i_deg * units::deg, 16.0 * kEps);
      EXPECT_LE(angle_difference(el.raan_rad, rec.raan_deg * units::deg), 32.0 * kEps);
      EXPECT_LE(angle_difference(el.argp_rad, rec.argp_deg * units::deg + step_rad), 64.0 * kEps / rec.e);
      EXPECT_LE(angle_difference(el.mean_anomaly_rad, rec.mean_anomaly_deg * units::deg - step_rad),
                64.0 * kEps / rec.e);
      // The offsets relative to satellite 1.
      EXPECT_LE(angle_difference(el.argp_rad - first.argp_rad, step_rad), 128.0 * kEps / rec.e);
      EXPECT_LE(angle_difference(el.mean_anomaly_rad - first.mean_anomaly_rad, -step_rad), 128.0 * kEps / rec.e);
    }
  }
}

TEST(FormationRecipe, MeanLongitudesEqualForCircularAndEquatorial) {
  FormationRecipe rec = recipe(6);
  rec.e = 0.0;
  EXPECT_TRUE(mean_longitudes_equal(build_formation(rec)));
  rec.i_deg = 0.0;
  EXPECT_TRUE(mean_longitudes_equal(build_formation(rec)));
  rec.e = 0.02;
  EXPECT_TRUE(mean_longitudes_equal(build_formation(rec)));
}

TEST(FormationRecipe, CheckRejectsShiftedMeanLongitude) {
  FormationState f = build_formation(recipe(3));
  KeplerElements el = state_to_elements({f.r[2], f.v[2]});
  el.mean_anomaly_rad += 1e-13;  // 1e-13 rad, ten times the tolerance
  const CartesianState moved = elements_to_state(el);
  f.r[2] = moved.r;
  f.v[2] = moved.v;
  EXPECT_FALSE(mean_longitudes_equal(f));
}

TEST(FormationOverrides, ReplaceSatellitesByIndex) {
  const FormationRecipe rec = recipe(3);
  const FormationState plain = build_formation(rec);
  SatelliteOverride by_elements;
  by_elements.index = 2;
  by_elements.elements = KeplerElements{1.2, 0.05, 0.4, 0.3, 0.2, 0.1};
  SatelliteOverride by_state;
  by_state.index = 3;
  by_state.state = CartesianState{Vec3(1.1, 0.0, 0.1), Vec3(0.0, 0.95, 0.05)};
  const FormationState f = build_formation(rec, {by_elements, by_state});
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f.r[0], plain.r[0]);
  EXPECT_EQ(f.v[0], plain.v[0]);
  const CartesianState from_elements = elements_to_state(*by_elements.elements);
  EXPECT_EQ(f.r[1], from_elements.r);
  EXPECT_EQ(f.v[1], from_elements.v);
  EXPECT_EQ(f.r[2], by_state.state->r);
  EXPECT_EQ(f.v[2], by_state.state->v);
}

std::string error_of(const FormationRecipe& rec, const std::vector<SatelliteOverride>& overrides = {}) {
  try {
    build_formation(rec, overrides);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

bool mentions(const std::string& message, const std::string& part) { return message.find(part) != std::string::npos; }

TEST(FormationErrors, RecipeMessages) {
  FormationRecipe rec = recipe(0);
  EXPECT_TRUE(mentions(error_of(rec), "satellites = 0")) << error_of(rec);
  rec = recipe(2);
  rec.e = 1.0;
  EXPECT_TRUE(mentions(error_of(rec), "eccentricity e = 1 ")) << error_of(rec);
  rec.e = -0.1;
  EXPECT_TRUE(mentions(error_of(rec), "eccentricity e = -0.1")) << error_of(rec);
  rec = recipe(2);
  rec.a_km = 6500.0;
  rec.e = 0.1;  // perigee 5850 km
  EXPECT_TRUE(mentions(error_of(rec), "perigee a (1 - e) = 5850 km")) << error_of(rec);
  rec = recipe(3);
  rec.a_km = 6400.0;
  rec.e = 0.0;
  rec.delta_a_km = -15.0;  // satellite 3 at 6370 km
  EXPECT_TRUE(mentions(error_of(rec), "satellite 3 of the recipe")) << error_of(rec);
  rec.delta_a_km = -10.0;  // satellite 3 at 6380 km: valid
  EXPECT_EQ(error_of(rec), "");
  rec.a_km = 6500.0;
  rec.e = 0.1;
  std::printf("example message: %s\n", error_of(rec).c_str());
  rec.a_km = NAN;
  EXPECT_TRUE(mentions(error_of(rec), "not finite")) << error_of(rec);
}

TEST(FormationErrors, OverrideMessages) {
  const FormationRecipe rec = recipe(2);
  SatelliteOverride over;
  over.elements = KeplerElements{1.2, 0.05, 0.4, 0.3, 0.2, 0.1};
  over.index = 0;
  EXPECT_TRUE(mentions(error_of(rec, {over}), "index outside 1..2")) << error_of(rec, {over});
  over.index = 3;
  EXPECT_TRUE(mentions(error_of(rec, {over}), "index outside 1..2")) << error_of(rec, {over});
  over.index = 2;
  EXPECT_EQ(error_of(rec, {over}), "");
  EXPECT_TRUE(mentions(error_of(rec, {over, over}), "more than once")) << error_of(rec, {over, over});
  over.state = CartesianState{Vec3(1.1, 0.0, 0.0), Vec3(0.0, 0.95, 0.0)};
  EXPECT_TRUE(mentions(error_of(rec, {over}), "exactly one of elements or state")) << error_of(rec, {over});
  over.elements.reset();
  over.state.reset();
  EXPECT_TRUE(mentions(error_of(rec, {over}), "exactly one of elements or state")) << error_of(rec, {over});
  over.elements = KeplerElements{1.2, 1.2, 0.4, 0.3, 0.2, 0.1};
  EXPECT_TRUE(mentions(error_of(rec, {over}), "override of satellite 2: eccentricity 1.2")) << error_of(rec, {over});
  over.elements = KeplerElements{1.05, 0.1, 0.4, 0.3, 0.2, 0.1};  // perigee 0.945 R_E
  EXPECT_TRUE(mentions(error_of(rec, {over}), "perigee")) << error_of(rec, {over});
  over.elements.reset();
  over.state = CartesianState{Vec3(NAN, 0.0, 0.0), Vec3(0.0, 0.95, 0.0)};
  EXPECT_TRUE(mentions(error_of(rec, {over}), "not finite")) << error_of(rec, {over});
}

}  // namespace
}  // namespace ff

// The relative-motion diagnostics against the paper's linear theory (section 2.3.2):
// with satellite 1 circular and satellite 2 of small eccentricity e, in satellite 1's
// co-rotating frame, along-track = a (2 e sin M + theta) and radial = -a e cos M, to O(e^2) a.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/diagnostics/relative_motion.hpp"
#include "sim/kepler.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

struct LinearCase {
  double e, theta, mean_anomaly;
};

// Largest deviation (R_E) of the measured Hill position from the linear prediction.
double linear_theory_deviation(const LinearCase& c, double a) {
  KeplerElements circular{a, 0.0, 0.5, 0.3, 0.0, 0.0};
  KeplerElements eccentric{a, c.e, 0.5, 0.3, 0.0, 0.0};
  // Satellite 2 has pericentre at the node (omega = 0), mean anomaly M; satellite 1 sits at
  // mean longitude lambda_2 - theta.
  eccentric.mean_anomaly_rad = c.mean_anomaly;
  circular.mean_anomaly_rad = c.mean_anomaly - c.theta;
  const auto s1 = elements_to_state(circular);
  const auto s2 = elements_to_state(eccentric);
  const auto d1 = satellite_diagnostics(s1.r, s1.v);
  const auto d2 = satellite_diagnostics(s2.r, s2.v);
  const auto pair = pair_diagnostics(s1.r, s1.v, d1, s2.r, d2);
  const double radial = -a * c.e * std::cos(c.mean_anomaly);
  const double along = a * (2.0 * c.e * std::sin(c.mean_anomaly) + c.theta);
  EXPECT_NEAR(pair.theta_rad, c.theta, 1e-14);
  EXPECT_NEAR(pair.etilde, c.e, 1e-14);
  return std::max({std::abs(pair.hill.x() - radial), std::abs(pair.hill.y() - along), std::abs(pair.hill.z())});
}

TEST(RelativeMotion, MatchesThePapersLinearTheory) {
  const double a = units::km_to_re(7000.0);
  const double e = 1e-3;
  double worst = 0.0;
  for (double theta : {-2 * e, -e, 0.0, e, 2 * e})
    for (int i = 0; i < 24; ++i)
      worst = std::max(worst, linear_theory_deviation({e, theta, i * units::two_pi / 24}, a));
  // The neglected terms are O(eps^2) a with eps = max(e, |theta|) = 2e-3, times a coefficient
  // of a few: allow 5 a eps^2 (0.14 km at 7000 km; the motion itself is ~14 km).
  EXPECT_LT(worst, 5.0 * a * (2 * e) * (2 * e));
  std::printf("max deviation from the linear theory: %.3g km (motion amplitude %.3g km)\n", units::re_to_km(worst),
              units::re_to_km(2 * a * e));
}

TEST(RelativeMotion, DeviationShrinksQuadratically) {
  // Halving e must divide the deviation by about four (second-order neglected terms).
  const double a = 1.1;
  double previous = 0.0;
  for (double e : {4e-3, 2e-3, 1e-3}) {
    double worst = 0.0;
    for (int i = 0; i < 24; ++i) worst = std::max(worst, linear_theory_deviation({e, e, i * units::two_pi / 24}, a));
    if (previous > 0.0) {
      EXPECT_NEAR(previous / worst, 4.0, 0.4);
    }
    previous = worst;
  }
}

TEST(RelativeMotion, DesignedToFailAWrongSignIsCaught) {
  // The same comparison with the radial sign flipped must show an O(e) deviation.
  const double a = 1.1, e = 1e-3;
  KeplerElements circular{a, 0.0, 0.5, 0.3, 0.0, 0.0};
  KeplerElements eccentric{a, e, 0.5, 0.3, 0.0, 0.0};
  const auto s1 = elements_to_state(circular);
  const auto s2 = elements_to_state(eccentric);
  const auto pair =
      pair_diagnostics(s1.r, s1.v, satellite_diagnostics(s1.r, s1.v), s2.r, satellite_diagnostics(s2.r, s2.v));
  const double wrong_radial = +a * e;  // M = 0: the truth is -a e
  EXPECT_GT(std::abs(pair.hill.x() - wrong_radial), 5.0 * a * (2 * e) * (2 * e));
}

TEST(RelativeMotion, HillFrameIsOrthonormalAndRightHanded) {
  const auto s = elements_to_state({1.2, 0.05, 1.0, 2.0, 3.0, 4.0});
  const auto f = HillFrame::of(s.r, s.v);
  EXPECT_NEAR(f.x_radial.dot(f.y_along_track), 0.0, 1e-15);
  EXPECT_NEAR(f.x_radial.cross(f.y_along_track).dot(f.z_cross_track), 1.0, 1e-15);
  EXPECT_GT(f.y_along_track.dot(s.v), 0.0);
}

}  // namespace
}  // namespace ff

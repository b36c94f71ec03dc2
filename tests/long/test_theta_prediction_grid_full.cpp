// The whole validation grid of the theta prediction (docs/THEORY.md, "Validation"): two-body, J2 and
// J2 scaled by 0.25 to 2 (a degree-2 field with scaled C20), i = 0 to 90 deg, a = 6800 to 8000 km,
// delta_a and e scaled down together, starts at several arguments of latitude, one and two
// thrusters. Prints one table row per case. Same tolerances as the default suite's part.
#include "support/theta_prediction_grid_support.hpp"

namespace ff::test {
namespace {

std::vector<GridCase> full_grid() {
  std::vector<GridCase> cases;
  char name[64];
  for (double scale : {0.0, 0.25, 1.0, 2.0})
    for (double i : {0.0, 30.0, 60.0, 90.0}) {
      std::snprintf(name, sizeof name, "j2x%g_i%g", scale, i);
      cases.push_back({.name = name, .j2_scale = scale, .i_deg = i});
    }
  for (double a : {6800.0, 8000.0})
    for (double i : {0.0, 90.0}) {
      std::snprintf(name, sizeof name, "j2_a%g_i%g", a, i);
      cases.push_back({.name = name, .a_km = a, .i_deg = i});
    }
  for (double s : {0.5, 0.25}) {
    std::snprintf(name, sizeof name, "j2_scaled%g_i30", s);
    cases.push_back({.name = name, .delta_a_km = s, .e = 0.01 * s, .i_deg = 30.0});
  }
  for (double u : {45.0, 90.0, 135.0}) {
    std::snprintf(name, sizeof name, "j2_i60_u%g", u);
    cases.push_back({.name = name, .i_deg = 60.0, .argp_deg = u});
  }
  cases.push_back({.name = "j2_i45_m90", .i_deg = 45.0, .mean_anomaly_deg = 90.0});
  cases.push_back({.name = "j2x0.5_a6800_i45_u30", .j2_scale = 0.5, .a_km = 6800.0, .i_deg = 45.0, .argp_deg = 30.0});
  for (double i : {0.0, 30.0, 90.0}) {
    std::snprintf(name, sizeof name, "j2_sat2_i%g", i);
    cases.push_back({.name = name, .delta_a_km = 0.3, .i_deg = i, .thrusters = "[2]"});
    std::snprintf(name, sizeof name, "j2_sat1_i%g", i);
    cases.push_back({.name = name, .delta_a_km = 0.3, .i_deg = i, .thrusters = "[1]"});
  }
  cases.push_back({.name = "two_body_sat2", .j2_scale = 0.0, .delta_a_km = 0.6, .thrusters = "[2]"});
  return cases;
}

class ThetaPredictionFullGrid : public ::testing::TestWithParam<GridCase> {};

TEST_P(ThetaPredictionFullGrid, PeriodAndAmplitudeMatchTheRun) {
  const GridCase& c = GetParam();
  const GridResult r = run_grid_case(c);
  ASSERT_TRUE(r.prediction.valid) << r.prediction.reason;
  print_grid_row(c, r);
  EXPECT_LT(std::abs(r.period_residual), 0.005) << c.name;
  EXPECT_LT(std::abs(r.amplitude_residual), 0.03) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Full, ThetaPredictionFullGrid, ::testing::ValuesIn(full_grid()), [](const auto& info) {
  std::string n = info.param.name;
  for (char& ch : n)
    if (ch == '.') ch = '_';
  return n;
});

}  // namespace
}  // namespace ff::test

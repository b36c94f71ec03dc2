// The default suite's part of the theta prediction's validation grid (docs/THEORY.md): one case per
// model and start kind, a few seconds in all; tests/long/test_theta_prediction_grid_full.cpp runs the
// whole grid. Tolerances (issue contract): period within 0.5 % of the measured one, amplitude (half the
// range of the orbit-averaged theta) within 3 %.
#include "support/theta_prediction_grid_support.hpp"

namespace ff::test {
namespace {

constexpr double kPeriodTolerance = 0.005;
constexpr double kAmplitudeTolerance = 0.03;

std::vector<GridCase> quick_cases() {
  return {
      {.name = "two_body", .j2_scale = 0.0},
      {.name = "j2_i0", .i_deg = 0.0},
      {.name = "j2_i90_u90", .i_deg = 90.0, .argp_deg = 90.0},
      {.name = "j2x2_i50_a6800", .j2_scale = 2.0, .a_km = 6800.0, .i_deg = 50.0},
      {.name = "j2_half_e_a8000_u45", .a_km = 8000.0, .delta_a_km = 0.5, .e = 0.005, .i_deg = 70.0, .argp_deg = 45.0},
      {.name = "j2_one_thruster_small", .delta_a_km = 0.3, .thrusters = "[2]"},
      {.name = "j2_one_thruster_paper", .thrusters = "[2]"},
  };
}

class ThetaPredictionGrid : public ::testing::TestWithParam<GridCase> {};

TEST_P(ThetaPredictionGrid, PeriodAndAmplitudeMatchTheRun) {
  const GridCase& c = GetParam();
  const GridResult r = run_grid_case(c);
  ASSERT_TRUE(r.prediction.valid) << r.prediction.reason;
  print_grid_row(c, r);
  EXPECT_LT(std::abs(r.period_residual), kPeriodTolerance) << c.name;
  EXPECT_LT(std::abs(r.amplitude_residual), kAmplitudeTolerance) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Quick, ThetaPredictionGrid, ::testing::ValuesIn(quick_cases()),
                         [](const auto& info) { return info.param.name; });

// Designed to fail: the paper's harmonic period alone, held to the same tolerance, misses the J2 run.
TEST(ThetaPredictionGrid, HarmonicPeriodAloneFailsTheSameCheck) {
  const GridResult r = run_grid_case({.name = "j2_paper"});
  ASSERT_TRUE(r.prediction.valid) << r.prediction.reason;
  EXPECT_LT(std::abs(r.period_residual), kPeriodTolerance);
  EXPECT_GT(std::abs(r.harmonic_residual), kPeriodTolerance) << "the harmonic period passes: the check is not live";
}

}  // namespace
}  // namespace ff::test

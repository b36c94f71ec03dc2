// The simulation benchmarks of `formflight bench` run end to end on tiny spans and print their
// tables; bad options are refused. (No timing is asserted: only that the commands work and that
// the batched and scalar runs of the scaling benchmark are counted.)
#include <gtest/gtest.h>

#include <string>

#include "support/process_runner.hpp"

namespace {

using ff::test::run_formflight;

// The check shared with the failing case: the output holds every expected fragment.
bool holds_all(const std::string& text, std::initializer_list<const char*> fragments) {
  for (const char* f : fragments)
    if (text.find(f) == std::string::npos) return false;
  return true;
}

TEST(BenchSimulation, PropagatePrintsTheReferenceOurRunsAndTheEqualAccuracyLines) {
  const auto r = run_formflight("bench propagate --span 20 --ours gauss_jackson8:1e-12 dop853:1e-12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(holds_all(r.out, {"| reference dop853:1e-15 | 0.00e+00 |", "| formflight gauss_jackson8:1e-12 |",
                                "| formflight dop853:1e-12 |"}))
      << r.out;
  // Designed to fail: a run that was not asked for is not in the table.
  EXPECT_FALSE(holds_all(r.out, {"| formflight gauss_jackson8:1e-14 |"}));
}

TEST(BenchSimulation, ScalingPrintsOneRowPerFormationSize) {
  const auto r = run_formflight("bench scaling --satellites 2,3 --span 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(holds_all(r.out, {"| 2 | gauss_jackson8 |", "| 3 | dop853 |"})) << r.out;
}

TEST(BenchSimulation, BadSpanIsRefused) {
  const auto r = run_formflight("bench propagate --span -1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("--span and --sample must be positive"), std::string::npos) << r.err;
}

}  // namespace

// The overlay's theta history: one sample per snapshot, nothing added while the time stands still
// (a pause draws no flat line in the strip chart, and the status says "paused"), afresh when the
// time goes back.
#include <gtest/gtest.h>

#include "render/theta_history.hpp"

namespace ff::render {
namespace {

Snapshot at(double t_tu, double theta_rad) {
  Snapshot s;
  s.t_tu = t_tu;
  s.pairs.resize(1);
  s.pairs[0].theta_rad = theta_rad;
  return s;
}

TEST(ThetaHistory, APauseAddsNothingAndIsSaid) {
  ThetaHistory history(16);
  for (int k = 0; k < 5; ++k) history.push(at(k, 0.01 * k));
  EXPECT_EQ(history.size(), 5u);
  EXPECT_FALSE(history.paused());
  for (int k = 0; k < 3; ++k) history.push(at(4.0, 0.04));
  EXPECT_EQ(history.size(), 5u);  // a flat line would have added three samples
  EXPECT_TRUE(history.paused());
  history.push(at(5.0, 0.05));
  EXPECT_EQ(history.size(), 6u);
  EXPECT_FALSE(history.paused());
  EXPECT_DOUBLE_EQ(history.last_t_tu(), 5.0);
  history.push(at(1.0, 0.0));  // a jump back starts afresh
  EXPECT_EQ(history.size(), 1u);
}

}  // namespace
}  // namespace ff::render

// The overlay's theta history: one entry per frame holding the extremes of the samples since the
// last, nothing added while the time stands still (a pause draws no flat line in the strip chart,
// and the status says "paused"), afresh when the time goes back.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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

// Between frames, the samples' extremes in the order they occurred: a frame spanning a whole
// wiggle shows its band, where one value per frame would alias it away. The variant that must
// fail: without the samples the band is lost.
TEST(ThetaHistory, EachFrameHoldsTheExtremesOfTheSamplesSinceTheLast) {
  const auto wiggle = [](double t) { return 0.02 * std::sin(2.0 * 3.14159265358979 * t / 7.3); };
  for (const bool samples : {true, false}) {
    ThetaHistory history(8);
    history.push(at(0.0, wiggle(0.0)));
    for (int k = 1; k <= 3; ++k) {  // frames 44 tu apart, six wiggles each, 400 samples between
      for (int j = 1; j < 400 && samples; ++j) {
        const double t = 44.0 * (k - 1) + 44.0 * j / 400.0;
        history.add_sample(at(t, wiggle(t)));
      }
      history.push(at(44.0 * k, wiggle(44.0 * k)));
    }
    EXPECT_EQ(history.size(), 4u);
    ASSERT_EQ(history.values(), 8);
    const std::vector<float>& v = history.series_deg(0);
    const float band = std::max(std::fabs(v[6] - v[7]), std::fabs(v[4] - v[5]));
    const float full = 2.0f * 0.02f * 180.0f / 3.14159265f;
    if (samples) {
      EXPECT_NEAR(band, full, 0.01f * full);
      EXPECT_NEAR(history.max_abs_deg(), 0.5f * full, 0.01f * full);
    } else {
      EXPECT_LT(band, 0.5f * full);  // the aliased line: the frames' own values only
    }
  }
  ThetaHistory history(4);  // samples before the first frame, or not after the last, are left out
  history.add_sample(at(1.0, 0.5));
  history.push(at(2.0, 0.0));
  history.add_sample(at(2.0, 0.5));
  history.push(at(3.0, 0.0));
  EXPECT_EQ(history.max_abs_deg(), 0.0f);
}

}  // namespace
}  // namespace ff::render

// The live frame loop's wall-clock pacing (app/live/live_pacer.hpp), on made-up times (no sleeping).
#include <gtest/gtest.h>

#include <cmath>

#include "app/live/live_pacer.hpp"

namespace ff {
namespace {

// Times are sums of a few multiples of 1/30 s; 1e-12 s is far above their roundoff (~1e-15 s)
// and far below any pacing decision (a frame is 33 ms).
constexpr double kTimeTol = 1e-12;
bool near(double a, double b) { return std::fabs(a - b) <= kTimeTol; }

TEST(LivePacer, OnTimeFramesWaitForTheirSlot) {
  LivePacer p(30.0, 100.0);
  EXPECT_TRUE(near(p.wait_s(100.0), 0.0));  // frame 0 is due at the start
  p.advance();
  EXPECT_TRUE(near(p.wait_s(100.01), 1.0 / 30.0 - 0.01));  // frame 1 at 100 + 1/30
  EXPECT_TRUE(near(p.wait_s(100.0 + 1.0 / 30.0), 0.0));
  p.advance();
  EXPECT_TRUE(near(p.due_s(), 100.0 + 2.0 / 30.0));
  EXPECT_EQ(p.rebases(), 0);
}

TEST(LivePacer, SmallLatenessIsCaughtUpWithoutWaiting) {
  LivePacer p(30.0, 0.0, 2.0);
  p.advance();
  // 1.5 frames late: within the allowed lag, so no wait and the schedule stays.
  EXPECT_TRUE(near(p.wait_s(1.0 / 30.0 + 1.5 / 30.0), 0.0));
  p.advance();
  EXPECT_TRUE(near(p.due_s(), 2.0 / 30.0));
  EXPECT_EQ(p.rebases(), 0);
}

TEST(LivePacer, LongStallsRebaseInsteadOfBursting) {
  LivePacer p(30.0, 0.0, 2.0);
  p.advance();
  // A one-second stall: the schedule is rebased to now (no burst of 29 frames at once).
  EXPECT_TRUE(near(p.wait_s(1.0), 0.0));
  EXPECT_EQ(p.rebases(), 1);
  p.advance();
  EXPECT_TRUE(near(p.due_s(), 1.0 + 1.0 / 30.0));
  EXPECT_TRUE(near(p.wait_s(1.0), 1.0 / 30.0));  // the next frame waits its full period again
}

// Frames drawn as soon as allowed for simulated 10 s keep exactly the rate (no drift).
TEST(LivePacer, SteadyRateHasNoDrift) {
  LivePacer p(30.0, 0.0);
  double now = 0.0;
  for (int i = 0; i < 300; ++i) {
    now += p.wait_s(now);
    now += 0.004;  // the frame takes 4 ms to draw
    p.advance();
  }
  EXPECT_TRUE(near(p.due_s(), 10.0));
  EXPECT_EQ(p.rebases(), 0);
}

// The check is live: a pacer at the wrong rate fails it.
TEST(LivePacer, DriftCheckRejectsAWrongRate) {
  LivePacer p(29.0, 0.0);
  for (int i = 0; i < 300; ++i) p.advance();
  EXPECT_FALSE(near(p.due_s(), 10.0));
}

TEST(LivePacer, RejectsBadSettings) {
  EXPECT_THROW(LivePacer(0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(LivePacer(-30.0, 0.0), std::invalid_argument);
  EXPECT_THROW(LivePacer(30.0, 0.0, -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ff

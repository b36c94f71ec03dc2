// The live simulation thread (app/live/live_producer.hpp): its lattice is SnapshotProducer's, a change
// lands at a frame boundary that SnapshotProducer can reproduce bit for bit, and a time-scale
// change sets the step from its frame on.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app/frames/render_pipeline.hpp"
#include "app/frames/snapshot_producer.hpp"
#include "app/io/state_hash.hpp"
#include "app/live/live_producer.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

constexpr double kFps = 30.0;
// One tu per frame: a few force evaluations per frame, so the test takes milliseconds.
const double kTimeScale = kFps * units::time_unit_s;

SimulationSetup tandem() {
  const auto dir = std::filesystem::path(FORMFLIGHT_ASSET_DIR);
  return simulation_setup(load_scenario(dir / "scenarios" / "tandem.toml", dir));
}

ParameterChange epsilon_change(double epsilon) {
  ParameterChange c;
  c.thrust_terms = std::vector<PowerTerm>{{1.0, epsilon}};
  return c;
}

// Frame hashes of the existing (fixed-lattice) producer, with optional changes at frame indices.
std::vector<std::uint64_t> reference_hashes(const SimulationSetup& setup, long long frames,
                                            const std::vector<std::pair<long long, ParameterChange>>& at_frame) {
  const double frame_tu = LiveProducer::frame_tu(kTimeScale, kFps);
  const long long sub = trail_snapshots_per_frame(setup.initial, frame_tu);
  std::vector<ScheduledChange> schedule;
  for (const auto& [q, c] : at_frame) schedule.push_back({q * sub, c});
  SnapshotProducer p(setup, frame_tu, sub, frames, 256, schedule);
  std::vector<std::uint64_t> hashes;
  for (long long k = 0; auto s = p.next(); ++k)
    if (k % sub == 0) hashes.push_back(state_hash(*s));
  return hashes;
}

// Consumes frames as the live session does; `during(q)` runs while frame q is "drawn" (where the
// session submits the overlay's changes), before finish_frame(q).
std::vector<LiveFrameSnapshots> live_frames(LiveProducer& p, long long frames,
                                            const std::function<void(long long)>& during = {}) {
  std::vector<LiveFrameSnapshots> out;
  for (long long q = 0; q < frames; ++q) {
    out.push_back(*p.next());
    EXPECT_EQ(out.back().frame, q);
    if (during) during(q);
    p.finish_frame(q);
  }
  return out;
}

bool same_hashes(const std::vector<LiveFrameSnapshots>& live, const std::vector<std::uint64_t>& reference) {
  if (live.size() != reference.size()) return false;
  for (std::size_t q = 0; q < live.size(); ++q)
    if (state_hash(live[q].snapshot) != reference[q]) return false;
  return true;
}

TEST(LiveProducer, UnchangedRunIsSnapshotProducersLattice) {
  const SimulationSetup setup = tandem();
  LiveProducer p(setup, kFps, kTimeScale);
  const auto live = live_frames(p, 12);
  EXPECT_TRUE(same_hashes(live, reference_hashes(setup, 12, {})));
  const long long sub = trail_snapshots_per_frame(setup.initial, LiveProducer::frame_tu(kTimeScale, kFps));
  EXPECT_TRUE(live[0].trail.empty());
  EXPECT_EQ(static_cast<long long>(live[1].trail.size()), sub - 1);
}

TEST(LiveProducer, ChangeLandsOnAFrameBoundaryThatReplaysBitForBit) {
  const SimulationSetup setup = tandem();
  LiveProducer p(setup, kFps, kTimeScale);
  // A change made while frame 4 is drawn lands on frame 5 (lockstep), whatever the thread timing.
  long long m = -1;
  const auto live = live_frames(p, 12, [&](long long q) {
    if (q == 4) m = p.submit(5, {epsilon_change(3e-6), std::nullopt});
  });
  EXPECT_EQ(m, 5);
  EXPECT_EQ(live[4].snapshot.thrust_terms[0].coefficient, 1e-6);
  EXPECT_EQ(live[5].snapshot.thrust_terms[0].coefficient, 3e-6);  // frame m carries the change
  EXPECT_TRUE(same_hashes(live, reference_hashes(setup, 12, {{5, epsilon_change(3e-6)}})));
  // A change asked for a frame already begun goes to the first one not begun.
  EXPECT_GT(p.submit(0, {epsilon_change(2e-6), std::nullopt}), 11);
}

// The check is live: the reference with the change one frame off differs.
TEST(LiveProducer, BoundaryCheckRejectsTheWrongFrame) {
  const SimulationSetup setup = tandem();
  LiveProducer p(setup, kFps, kTimeScale);
  const auto live = live_frames(p, 12, [&](long long q) {
    if (q == 4) p.submit(5, {epsilon_change(3e-6), std::nullopt});
  });
  EXPECT_FALSE(same_hashes(live, reference_hashes(setup, 12, {{6, epsilon_change(3e-6)}})));
}

TEST(LiveProducer, TimeScaleSetsTheStepFromItsFrameOn) {
  const SimulationSetup setup = tandem();
  LiveProducer p(setup, kFps, kTimeScale);
  long long m = -1;
  const auto live = live_frames(p, 8, [&](long long q) {
    if (q == 3) m = p.submit(4, {std::nullopt, 2.0 * kTimeScale});
  });
  EXPECT_EQ(m, 4);
  const double dt = LiveProducer::frame_tu(kTimeScale, kFps), dt2 = LiveProducer::frame_tu(2.0 * kTimeScale, kFps);
  EXPECT_EQ(live[4].snapshot.t_tu, 4.0 * dt);
  EXPECT_EQ(live[4].snapshot.time_scale, 2.0 * kTimeScale);
  EXPECT_EQ(live[3].snapshot.time_scale, kTimeScale);
  // t_q = t_4 + (q - 4) dt2, exactly as computed in double.
  for (long long q = 5; q < 8; ++q) EXPECT_EQ(live[q].snapshot.t_tu, 4.0 * dt + static_cast<double>(q - 4) * dt2);
}

TEST(LiveProducer, RejectsBadChangesBeforeScheduling) {
  const SimulationSetup setup = tandem();
  LiveProducer p(setup, kFps, kTimeScale);
  ParameterChange bad;
  bad.thrusters.push_back({7, false});  // tandem has two satellites
  EXPECT_THROW(p.submit(1, {bad, std::nullopt}), std::invalid_argument);
  EXPECT_THROW(p.submit(1, {std::nullopt, 0.0}), std::invalid_argument);
  EXPECT_THROW(LiveProducer(setup, 0.0, kTimeScale), std::invalid_argument);
}

}  // namespace
}  // namespace ff

// Parameter changes through the simulation thread (SnapshotProducer): a change scheduled at a
// lattice index is applied right after the state at that index and before advancing past it, so
// the trajectory is bitwise the same whatever the consumer's pace; submit_asap returns the index
// it used, and scheduling that index in a new run replays the live change bit for bit.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <random>
#include <thread>
#include <vector>

#include "app/frames/snapshot_producer.hpp"
#include "sim/units.hpp"
#include "support/integrator_test_support.hpp"
#include "support/temp_files.hpp"

namespace ff {
namespace {

constexpr double frame_tu = 0.5;
constexpr long long per_frame = 4, frames = 25;  // lattice indices 0..96, every 0.125 tu

// Two satellites near 7000 km under J2 with the paper's thrust (pairwise coupling, equal to the
// mean direction for two satellites); the default integrator for two
// satellites (gauss_jackson8), whose restarts re-run its start-up.
SimulationSetup setup_with_field(const std::string& field_path) {
  const double a = units::km_to_re(7000.0);
  SimulationSetup s;
  s.gravity.kind = GravityKind::j2;
  s.gravity.field_path = field_path;
  s.gravity.degree = s.gravity.order = 4;
  s.thrust.terms = {{1.0, 1e-6}};
  s.thrust.coupling = ThrustCoupling::pairwise;  // admits the power-2 law of the script
  s.initial =
      test::state_from_elements({{a, 0.01, 30.0 * units::deg, 0.0, 0.0, 0.0},
                                 {a + units::km_to_re(1.0), 0.01, 30.0 * units::deg, 0.0, units::pi, -units::pi}});
  s.options.output_step_tu = frame_tu / per_frame;
  return s;
}
SimulationSetup tandem_setup() {
  return setup_with_field(std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc");
}

ParameterChange thrust(double epsilon, double power = 1.0) {
  ParameterChange c;
  c.thrust_terms = std::vector<PowerTerm>{{power, epsilon}};
  return c;
}
ParameterChange thruster_off(std::size_t satellite) {
  ParameterChange c;
  c.thrusters = {{satellite, false}};
  return c;
}
ParameterChange gravity(GravityKind kind) {
  ParameterChange c;
  c.gravity = kind;
  return c;
}

// A script: changes at indices 13, 40 (two, in this order) and 41.
std::vector<ScheduledChange> script() {
  return {{13, thrust(3e-6)}, {40, thruster_off(1)}, {40, gravity(GravityKind::point)}, {41, thrust(1e-6, 2.0)}};
}

// The consumer's pace: none, or random sleeps of 0..max_sleep_us (seeded, so each run is the same
// kind of irregular).
std::vector<Snapshot> drain(SnapshotProducer& producer, int max_sleep_us = 0, unsigned seed = 1) {
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> sleep_us(0, std::max(max_sleep_us, 0));
  std::vector<Snapshot> out;
  while (auto s = producer.next()) {
    out.push_back(std::move(*s));
    if (max_sleep_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(sleep_us(random)));
  }
  return out;
}

bool same_terms(const std::vector<PowerTerm>& a, const std::vector<PowerTerm>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::memcmp(&a[k].power, &b[k].power, sizeof(double)) ||
        std::memcmp(&a[k].coefficient, &b[k].coefficient, sizeof(double)))
      return false;
  return true;
}

// The check shared by the tests and their designed-to-fail variant: the same snapshots, bit for
// bit (time, positions, velocities) with the same parameters in force.
bool same_run(const std::vector<Snapshot>& a, const std::vector<Snapshot>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const FormationState sa{a[k].t_tu, a[k].r, a[k].v}, sb{b[k].t_tu, b[k].r, b[k].v};
    if (!test::bitwise_equal(sa, sb) || !same_terms(a[k].thrust_terms, b[k].thrust_terms) ||
        a[k].has_thruster != b[k].has_thruster || a[k].gravity != b[k].gravity)
      return false;
  }
  return true;
}

TEST(OverlaySchedule, ScheduledChangesGiveTheSameRunWhateverTheConsumersPace) {
  SnapshotProducer fast_producer(tandem_setup(), frame_tu, per_frame, frames, 256, script());
  const std::vector<Snapshot> fast = drain(fast_producer);
  ASSERT_EQ(fast.size(), 97u);
  SnapshotProducer slow_producer(tandem_setup(), frame_tu, per_frame, frames, 256, script());
  const std::vector<Snapshot> slow = drain(slow_producer, 2000, 7);
  // A queue of one: the simulation waits for the consumer at every snapshot.
  SnapshotProducer tight_producer(tandem_setup(), frame_tu, per_frame, frames, 1, script());
  const std::vector<Snapshot> tight = drain(tight_producer, 1000, 11);
  EXPECT_TRUE(same_run(fast, slow));
  EXPECT_TRUE(same_run(fast, tight));

  // Snapshot k carries the parameters in force after index k.
  EXPECT_EQ(fast[12].thrust_terms[0].coefficient, 1e-6);
  EXPECT_EQ(fast[13].thrust_terms[0].coefficient, 3e-6);
  EXPECT_EQ(fast[39].gravity, GravityKind::j2);
  EXPECT_EQ(fast[40].gravity, GravityKind::point);
  EXPECT_EQ(fast[40].has_thruster, (std::vector<bool>{true, false}));
  EXPECT_EQ(fast[40].thrust_terms[0].power, 1.0);
  EXPECT_EQ(fast[41].thrust_terms[0].power, 2.0);
  EXPECT_TRUE(fast[41].harmonics_available);
}

TEST(OverlaySchedule, TheProducerAppliesChangesAsSimulationApplyAtTheIndex) {
  SnapshotProducer producer(tandem_setup(), frame_tu, per_frame, frames, 8, script());
  const std::vector<Snapshot> produced = drain(producer);
  // The same lattice driven by hand: advance to index k, apply what is scheduled at k.
  Simulation sim(tandem_setup());
  const std::vector<ScheduledChange> changes = script();
  ASSERT_EQ(produced.size(), 97u);
  for (long long k = 0; k < 97; ++k) {
    const double t =
        static_cast<double>(k / per_frame) * frame_tu + static_cast<double>(k % per_frame) * (frame_tu / per_frame);
    ASSERT_EQ(sim.advance_to(t), RunStatus::ok);
    for (const ScheduledChange& c : changes)
      if (c.index == k) sim.apply(c.change);
    EXPECT_TRUE(test::bitwise_equal(sim.state(), FormationState{produced[k].t_tu, produced[k].r, produced[k].v}))
        << "index " << k;
  }
}

// Designed to fail: the same change one index later is another trajectory, which same_run sees.
TEST(OverlaySchedule, DesignedToFailAChangeOneIndexLaterIsSeen) {
  SnapshotProducer a(tandem_setup(), frame_tu, per_frame, frames, 256, {{13, thrust(3e-6)}});
  SnapshotProducer b(tandem_setup(), frame_tu, per_frame, frames, 256, {{14, thrust(3e-6)}});
  const std::vector<Snapshot> ra = drain(a), rb = drain(b);
  EXPECT_FALSE(same_run(ra, rb));
  // Indices 0..12 agree entirely; at 13 the states agree (both computed before either change)
  // but only run a reports the new law; from 14 on the states differ.
  EXPECT_TRUE(same_run({ra.begin(), ra.begin() + 13}, {rb.begin(), rb.begin() + 13}));
  const auto state = [](const Snapshot& s) { return FormationState{s.t_tu, s.r, s.v}; };
  EXPECT_TRUE(test::bitwise_equal(state(ra[13]), state(rb[13])));
  EXPECT_NE(ra[13].thrust_terms[0].coefficient, rb[13].thrust_terms[0].coefficient);
  EXPECT_FALSE(test::bitwise_equal(state(ra[14]), state(rb[14])));
}

TEST(OverlaySchedule, SubmitAsapReturnsTheIndexAndAReplayAtThatIndexIsBitwiseTheSame) {
  constexpr std::size_t capacity = 4;
  SnapshotProducer live(tandem_setup(), frame_tu, per_frame, frames, capacity);
  std::vector<Snapshot> seen;
  for (int k = 0; k < 10; ++k) seen.push_back(*live.next());
  const long long index = live.submit_asap(thrust(5e-6));
  std::printf("submit_asap after 10 snapshots taken: applied at index %lld\n", index);
  // The simulation is ahead of the consumer by at most the queue and the snapshot in the making.
  EXPECT_GE(index, 10);
  EXPECT_LE(index, 10 + static_cast<long long>(capacity) + 1);
  for (const Snapshot& s : drain(live)) seen.push_back(s);
  ASSERT_EQ(seen.size(), 97u);
  EXPECT_EQ(seen[index - 1].thrust_terms[0].coefficient, 1e-6);
  EXPECT_EQ(seen[index].thrust_terms[0].coefficient, 5e-6);

  // Too late for a scheduled change at an index already passed; bad indices and changes refused.
  EXPECT_THROW(live.schedule(5, thrust(2e-6)), std::invalid_argument);
  EXPECT_THROW(live.schedule(-1, thrust(2e-6)), std::invalid_argument);
  EXPECT_THROW(live.submit_asap(thruster_off(2)), std::invalid_argument);  // no satellite 3

  SnapshotProducer replay(tandem_setup(), frame_tu, per_frame, frames, 256, {{index, thrust(5e-6)}});
  EXPECT_TRUE(same_run(seen, drain(replay, 500, 3)));
}

// A failure in the simulation thread reaches the consumer: the field file disappears after the
// change to harmonics was accepted and before the thread gets to it.
TEST(OverlaySchedule, AFailureOfTheSimulationThreadIsRethrownByNext) {
  test::TempDir dir;
  const std::filesystem::path field = dir / "field.gfc";
  std::filesystem::copy_file(std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc", field);
  SnapshotProducer producer(setup_with_field(field.string()), frame_tu, per_frame, frames, 1,
                            {{50, gravity(GravityKind::harmonics)}});
  std::filesystem::remove(field);  // the thread is held by the queue of one near index 1
  std::size_t delivered = 0;
  try {
    while (producer.next()) ++delivered;
    ADD_FAILURE() << "no error after " << delivered << " snapshots";
  } catch (const std::exception& e) {
    std::printf("after %zu snapshots: %s\n", delivered, e.what());
    EXPECT_EQ(delivered, 50u);  // indices 0..49; index 50 failed while applying the change
  }
}

}  // namespace
}  // namespace ff

// OEM export and import of a run (app/interchange): the written samples read back bit for bit,
// a written message re-written gives the same bytes, the interpolation the file names reproduces
// the run between its samples to the stated accuracy, and the frames convert back to the
// simulation's inertial frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/interchange/oem_import.hpp"
#include "app/interchange/oem_interpolation.hpp"
#include "app/interchange/oem_reader.hpp"
#include "app/interchange/oem_writer.hpp"
#include "app/interchange/trajectory_oem.hpp"
#include "app/scenario/scenario.hpp"
#include "app/scenario/scenario_setup.hpp"
#include "sim/ephemeris/epoch.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

// The tandem pair of the paper with J2 and thrust: 7000 km, e = 0.01, sampled every 0.5 tu.
const char* kScenario = R"(title = "OEM round trip"
[model]
gravity = "j2"
epoch = "2015-03-01T12:00:00"
[thrust]
epsilon = 1e-6
[formation]
satellites = 2
a_km = 7000.0
delta_a_km = 1.0
e = 0.01
i_deg = 30.0
[run]
duration_tu = 300
sample_tu = 0.5
)";

SimulationSetup setup_of(const std::string& text) {
  return simulation_setup(parse_scenario(text, "round_trip.toml", ".", FORMFLIGHT_ASSET_DIR));
}

// The run's samples, as the run command keeps them.
Trajectory sampled_run(double duration_tu, double sample_tu) {
  const SimulationSetup setup = setup_of(kScenario);
  Simulation sim(setup);
  Trajectory tr;
  tr.epoch = setup.gravity.epoch;
  for (long long k = 0;; ++k) {
    const double t = std::min(static_cast<double>(k) * sample_tu, duration_tu);
    sim.advance_to(t);
    tr.add(sim.state());
    if (t >= duration_tu) break;
  }
  return tr;
}

OemExportOptions options(OemFrame frame, const std::string& version = "2.0") {
  OemExportOptions o;
  o.frame = frame;
  o.version = version;
  o.creation_date = "2015-03-01T12:00:00";
  o.comments = {"title: OEM round trip"};
  return o;
}

TEST(OemRoundTrip, SamplesReadBackBitForBitAndRewriteGivesTheSameBytes) {
  const Trajectory tr = sampled_run(50.0, 0.5);
  for (const std::string version : {"2.0", "1.0"}) {
    for (const OemFrame frame : {OemFrame::gcrf, OemFrame::eme2000, OemFrame::itrf}) {
      const oem::Message written = trajectory_oem(tr, options(frame, version));
      const std::string text = oem::write_kvn(written);
      const oem::Message read = oem::read_kvn(text, "round_trip.oem");
      ASSERT_EQ(read.segments.size(), 2u);
      for (std::size_t k = 0; k < 2; ++k) {
        const auto& a = written.segments[k].samples;
        const auto& b = read.segments[k].samples;
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
          for (int axis = 0; axis < 3; ++axis) {
            ASSERT_EQ(a[i].r_km[axis], b[i].r_km[axis]);  // bit for bit: shortest round-trip decimals
            ASSERT_EQ(a[i].v_kmps[axis], b[i].v_kmps[axis]);
          }
          // The epochs are written to 1 us: read back within half of it.
          ASSERT_LE(std::abs(days_between(a[i].epoch, b[i].epoch)) * 86400.0, 0.5e-6);
        }
      }
      EXPECT_EQ(oem::write_kvn(read), text) << version << " " << oem_frame_name(frame);
    }
  }
}

TEST(OemRoundTrip, GcrfSamplesAreTheRunsStatesInKilometres) {
  const Trajectory tr = sampled_run(10.0, 0.5);
  const oem::Message m = oem::read_kvn(oem::write_kvn(trajectory_oem(tr, options(OemFrame::gcrf))), "x.oem");
  for (std::size_t i = 0; i < tr.samples(); ++i) {
    EXPECT_EQ(m.segments[1].samples[i].r_km.x(), tr.position(i, 1).x() * units::earth_radius_km);
    EXPECT_EQ(m.segments[1].samples[i].v_kmps.z(), tr.velocity(i, 1).z() * units::velocity_unit_kmps);
  }
  EXPECT_EQ(m.segments[0].object_name, "SAT1");
  EXPECT_EQ(m.segments[0].ref_frame, "GCRF");
  EXPECT_EQ(format_epoch_in(TimeScale::tt, m.segments[0].start_time, 6), "2015-03-01T12:00:00.000000");
}

// The largest position error (km) of the file's interpolation against the run's own dense state
// at times between the samples (a quarter, a half and three quarters into every 7th interval).
double interpolation_error_km(const oem::Segment& segment, std::size_t k, double duration_tu, double sample_tu) {
  const SimulationSetup setup = setup_of(kScenario);
  Simulation sim(setup);
  double worst = 0.0;
  for (double t0 = 0.0; t0 + sample_tu <= duration_tu; t0 += 7 * sample_tu) {
    for (const double f : {0.25, 0.5, 0.75}) {
      const double t = t0 + f * sample_tu;
      sim.advance_to(t);
      const StateVector x = oem::interpolate(segment, epoch_plus_tu(setup.gravity.epoch, t));
      worst = std::max(worst, (x.r - sim.state().r[k] * units::earth_radius_km).norm());
    }
  }
  return worst;
}

// Stated accuracy of the written interpolation: 1 cm (docs/INTERCHANGE.md). The writer aims at an
// estimated 1 mm; the epochs' 1 us rounding adds up to 4 mm of along-track motion; the run's own
// dense output is far more precise (tolerance 1e-12).
constexpr double kStatedAccuracyKm = 1e-5;
// Velocities are the interpolant's derivative: 0.1 mm/s (measured 1.5e-8 km/s).
constexpr double kStatedVelocityAccuracyKmps = 1e-7;

TEST(OemRoundTrip, WrittenInterpolationReproducesTheRunBetweenSamples) {
  const Trajectory tr = sampled_run(300.0, 0.5);
  const oem::Message m = oem::read_kvn(oem::write_kvn(trajectory_oem(tr, options(OemFrame::gcrf))), "x.oem");
  for (std::size_t k = 0; k < 2; ++k) {
    const oem::Segment& s = m.segments[k];
    ASSERT_EQ(s.interpolation, oem::Interpolation::hermite);
    const double error_km = interpolation_error_km(s, k, 300.0, 0.5);
    std::printf("SAT%zu: HERMITE degree %d, error %.3g km\n", k + 1, s.interpolation_degree, error_km);
    EXPECT_LE(error_km, kStatedAccuracyKm);
  }
}

TEST(OemRoundTrip, DesignedToFailTooLowADegreeMissesTheStatedAccuracy) {
  const Trajectory tr = sampled_run(100.0, 0.5);
  oem::Message m = oem::read_kvn(oem::write_kvn(trajectory_oem(tr, options(OemFrame::gcrf))), "x.oem");
  m.segments[0].interpolation_degree = 3;  // a perturbed input: the check must see it
  EXPECT_GT(interpolation_error_km(m.segments[0], 0, 100.0, 0.5), kStatedAccuracyKm);
}

TEST(OemRoundTrip, EveryFrameImportsBackToTheInertialState) {
  const Trajectory tr = sampled_run(20.0, 0.5);
  const double t_tu = 7.25;  // between samples
  const Epoch at = epoch_plus_tu(tr.epoch, t_tu);
  const oem::Message gcrf = oem::read_kvn(oem::write_kvn(trajectory_oem(tr, options(OemFrame::gcrf))), "g.oem");
  const StateVector reference = oem::inertial_state_at(gcrf, "g.oem", "SAT2", at);
  for (const OemFrame frame : {OemFrame::eme2000, OemFrame::itrf}) {
    const oem::Message m = oem::read_kvn(oem::write_kvn(trajectory_oem(tr, options(frame))), "f.oem");
    const StateVector x = oem::inertial_state_at(m, "f.oem", "SAT2", at);
    // Rotations and interpolation in another frame: agreement to the interpolation accuracy.
    EXPECT_LE((x.r - reference.r).norm(), kStatedAccuracyKm) << oem_frame_name(frame);
    EXPECT_LE((x.v - reference.v).norm(), kStatedVelocityAccuracyKmps) << oem_frame_name(frame);
    // The frames differ: the EME2000 position is ~1 m away (frame bias), the Earth-fixed one far.
    EXPECT_GT((m.segments[1].samples[3].r_km - gcrf.segments[1].samples[3].r_km).norm(), 1e-4);
  }
}

TEST(OemRoundTrip, ImportAtALaterEpochStartsFromTheRunsState) {
  const double t_tu = 123.3;  // between samples
  const Trajectory tr = sampled_run(200.0, 0.5);
  const oem::Message m = oem::read_kvn(oem::write_kvn(trajectory_oem(tr, options(OemFrame::eme2000))), "a.oem");
  const Epoch later = epoch_plus_tu(tr.epoch, t_tu);
  const StateVector x = oem::inertial_state_at(m, "a.oem", "SAT1", later);
  SimulationSetup setup = setup_of(kScenario);
  Simulation sim(setup);
  sim.advance_to(t_tu);
  EXPECT_LE((x.r - sim.state().r[0] * units::earth_radius_km).norm(), kStatedAccuracyKm);
  EXPECT_LE((x.v - sim.state().v[0] * units::velocity_unit_kmps).norm(), kStatedVelocityAccuracyKmps);
}

}  // namespace
}  // namespace ff

// write_czml's downsampling: of LAGRANGE through positions and HERMITE through positions and
// velocities, the smaller file whose interpolant (as Cesium builds it) stays within the bound at
// every run sample. Two-body orbits near 7000 km: at 0.5 tu per sample (14 samples an orbit) the
// velocities pay for themselves, at 0.05 tu positions alone are cheaper. Cesium itself checks the
// files in the interop label (tests/interop/interchange_interop.py).
#include <gtest/gtest.h>

#include <string>

#include "app/interchange/czml_writer.hpp"
#include "sim/units.hpp"
#include "support/integrator_test_support.hpp"

namespace ff {
namespace {

Trajectory kepler_pair(double sample_tu, double duration_tu) {
  const double a = units::km_to_re(7000.0);
  const KeplerElements first{a, 0.01, 30.0 * units::deg, 0.0, 0.0, 0.0};
  const KeplerElements second{a + units::km_to_re(1.0), 0.01, 30.0 * units::deg, 0.0, units::pi, -units::pi};
  Trajectory tr;
  for (double t = 0.0; t <= duration_tu; t += sample_tu) {
    const CartesianState s1 = test::kepler_after(first, t), s2 = test::kepler_after(second, t);
    tr.add(FormationState{t, {s1.r, s2.r}, {s1.v, s2.v}});
  }
  return tr;
}

std::size_t count(const std::string& text, const std::string& word) {
  std::size_t n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
  return n;
}

TEST(CzmlWriter, SparseSamplesAreDownsampledWithVelocities) {
  const Trajectory tr = kepler_pair(0.5, 400.0);
  CzmlReport report;
  const std::string czml = write_czml(tr, {"test", 0.1}, &report);
  EXPECT_GT(count(czml, "\"HERMITE\""), 0u);
  EXPECT_GT(count(czml, "cartesianVelocity"), 0u);
  EXPECT_LE(report.worst_error_km, 0.095);                           // the bound less the rounding's 5 m
  EXPECT_LT(report.samples_kept, tr.samples() * tr.satellites / 2);  // a stride of at least 2 kept
}

TEST(CzmlWriter, DenseSamplesAreDownsampledWithPositionsAlone) {
  const Trajectory tr = kepler_pair(0.05, 100.0);
  CzmlReport report;
  const std::string czml = write_czml(tr, {"test", 0.1}, &report);
  EXPECT_EQ(count(czml, "\"HERMITE\""), 0u);
  EXPECT_GT(count(czml, "\"LAGRANGE\""), 0u);
  EXPECT_LE(report.worst_error_km, 0.095);
  EXPECT_LT(report.samples_kept, tr.samples() * tr.satellites / 5);
}

TEST(CzmlWriter, ATighterBoundKeepsMoreSamples) {
  // The bound is live: ten times tighter, more samples, and the worst error under the new bound.
  const Trajectory tr = kepler_pair(0.5, 400.0);
  CzmlReport loose, tight;
  write_czml(tr, {"test", 0.1}, &loose);
  write_czml(tr, {"test", 0.01}, &tight);
  EXPECT_GT(tight.samples_kept, loose.samples_kept);
  EXPECT_LE(tight.worst_error_km, 0.005);
}

}  // namespace
}  // namespace ff

// The satellite-lane kernels of SphericalHarmonicGravity (one satellite per SIMD lane, AVX2 and
// AVX-512F) against its single-satellite path: the results must be bitwise equal, because each
// lane performs the scalar path's operations in the same order (spherical_harmonics_lanes.hpp),
// with IEEE lane-wise arithmetic and no fused multiply-add. Tolerance: zero (the claim is exact
// equality of bits, so any difference is a bug). A kernel the processor lacks is skipped.
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "sim/gravity/spherical_harmonics.hpp"

namespace {

using ff::GravityLanes;
using ff::SphericalHarmonicGravity;
using ff::Vec3;

const ff::GravityField& egm96() {
  static const ff::GravityField field = ff::read_gfc(std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc");
  return field;
}

// Points in the shell 1.0..1.3 R_E, uniform on the sphere, plus the exact poles and the equator.
std::vector<Vec3> points(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  const auto uniform = [&](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine() >> 11) * 0x1.0p-53;
  };
  std::vector<Vec3> p = {{0.0, 0.0, 1.1}, {0.0, 0.0, -1.02}, {1.05, 0.0, 0.0}};
  while (p.size() < count) {
    const double r = uniform(1.0, 1.3), sin_lat = uniform(-1.0, 1.0), lon = uniform(-3.14159, 3.14159);
    const double cos_lat = std::sqrt(1.0 - sin_lat * sin_lat);
    p.emplace_back(r * cos_lat * std::cos(lon), r * cos_lat * std::sin(lon), r * sin_lat);
  }
  p.resize(count);
  return p;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

// The check shared by the real tests and the perturbed-input test: every batched value has the
// bits of the single-satellite evaluation of the same point. Returns the number of mismatches.
std::size_t mismatches(const SphericalHarmonicGravity& model, const std::vector<Vec3>& single_points,
                       const std::vector<SphericalHarmonicGravity::FixedValue>& batched) {
  std::size_t bad = 0;
  for (std::size_t k = 0; k < single_points.size(); ++k) {
    const auto one = model.evaluate_fixed(single_points[k]);
    if (!same_bits(one.potential, batched[k].potential) || !same_bits(one.gradient, batched[k].gradient)) ++bad;
  }
  return bad;
}

std::vector<GravityLanes> lane_kernels() {
  std::vector<GravityLanes> kernels;
  for (GravityLanes lanes : {GravityLanes::avx2, GravityLanes::avx512})
    if (SphericalHarmonicGravity::lanes_supported(lanes)) kernels.push_back(lanes);
  return kernels;
}

TEST(GravityBatch, FixedFrameBatchHasTheBitsOfSingleEvaluations) {
  if (lane_kernels().empty()) GTEST_SKIP() << "no AVX2 on this processor";
  // Degrees: the paper's 36x36, an even and an odd truncation, a sectorial-limited order (M < N).
  const int fields[][2] = {{36, 36}, {8, 8}, {7, 7}, {36, 12}, {2, 0}, {3, 3}};
  for (const auto& [degree, order] : fields) {
    SphericalHarmonicGravity model(egm96(), degree, order, ff::EarthRotation(0.3, false));
    for (GravityLanes lanes : lane_kernels()) {
      model.set_lanes(lanes);
      // Group sizes around the lane counts: partial, full and several groups.
      for (std::size_t n : {1u, 2u, 3u, 4u, 5u, 7u, 8u, 9u, 17u, 96u}) {
        const auto p = points(n, 100 + n);
        std::vector<SphericalHarmonicGravity::FixedValue> out(n);
        model.evaluate_fixed_batch(p, out);
        EXPECT_EQ(mismatches(model, p, out), 0u)
            << "degree " << degree << " order " << order << " lanes " << model.lane_count() << " satellites " << n;
      }
    }
  }
}

// add_acceleration (frame rotation included) through the lane kernels equals the scalar path.
TEST(GravityBatch, AccelerationOfAFormationIsTheScalarPathsBitwise) {
  if (lane_kernels().empty()) GTEST_SKIP() << "no AVX2 on this processor";
  SphericalHarmonicGravity model(egm96(), 36, 36, ff::EarthRotation(1.234, true));
  for (GravityLanes lanes : lane_kernels()) {
    for (std::size_t n : {2u, 3u, 6u, 24u, 96u}) {
      const auto r = points(n, 7 * n);
      std::vector<Vec3> scalar(n, Vec3(1e-3, -2e-3, 3e-3)), batched = scalar;
      model.set_lanes(GravityLanes::scalar);
      model.add_acceleration(4321.5, r, scalar);
      model.set_lanes(lanes);
      const long before = ff::test::allocations();
      model.add_acceleration(4321.5, r, batched);
      EXPECT_EQ(ff::test::allocations(), before) << "the batched force evaluation allocated";
      std::size_t bad = 0;
      for (std::size_t k = 0; k < n; ++k) bad += same_bits(scalar[k], batched[k]) ? 0 : 1;
      EXPECT_EQ(bad, 0u) << n << " satellites, " << model.lane_count() << " lanes";
    }
  }
}

// Two satellites take the pair kernel (evaluate_two_*), which a single random pair rarely
// exposes: GCC's SLP vectorizer once contracted its per-satellite sums into vfmsubadd in the
// AVX-512 build, and 14 % of random pairs then differed from the scalar path in some bit. So
// many pairs here, anywhere in the shell, every kernel the processor has.
TEST(GravityBatch, EveryKernelGivesTheScalarBitsForManyPairs) {
  if (lane_kernels().empty()) GTEST_SKIP() << "no AVX2 on this processor";
  SphericalHarmonicGravity model(egm96(), 36, 36, ff::EarthRotation(0.0, false));
  for (GravityLanes lanes : lane_kernels()) {
    model.set_lanes(lanes);
    std::size_t bad = 0;
    for (std::uint64_t seed = 0; seed < 1000; ++seed) {
      const auto p = points(5, 1000 + seed);
      const std::vector<Vec3> pair = {p[3], p[4]};
      std::vector<SphericalHarmonicGravity::FixedValue> out(2);
      model.evaluate_fixed_batch(pair, out);
      bad += mismatches(model, pair, out);
    }
    EXPECT_EQ(bad, 0u) << model.lane_count() << " lanes: pairs whose bits differ from the scalar path";
  }
}

// Designed to fail: the batch is fed points that differ from the single evaluations' points by
// one ulp in one coordinate of one satellite per group; the check must see exactly those.
TEST(GravityBatch, PerturbedInputIsRejected) {
  if (lane_kernels().empty()) GTEST_SKIP() << "no AVX2 on this processor";
  SphericalHarmonicGravity model(egm96(), 36, 36, ff::EarthRotation(0.0, false));
  for (GravityLanes lanes : lane_kernels()) {
    model.set_lanes(lanes);
    const auto p = points(16, 5);
    auto nudged = p;
    nudged[3].x() = std::nextafter(nudged[3].x(), 2.0);
    nudged[12].z() = std::nextafter(nudged[12].z(), -2.0);
    std::vector<SphericalHarmonicGravity::FixedValue> out(p.size());
    model.evaluate_fixed_batch(nudged, out);
    EXPECT_EQ(mismatches(model, p, out), 2u);
  }
}

TEST(GravityBatch, UnsupportedKernelIsRefusedAndScalarAlwaysWorks) {
  SphericalHarmonicGravity model(egm96(), 8, 8, ff::EarthRotation(0.0, false));
  model.set_lanes(GravityLanes::scalar);
  EXPECT_EQ(model.lane_count(), 1);
  for (GravityLanes lanes : {GravityLanes::avx2, GravityLanes::avx512})
    if (!SphericalHarmonicGravity::lanes_supported(lanes)) {
      EXPECT_THROW(model.set_lanes(lanes), std::invalid_argument);
    }
  model.set_lanes(GravityLanes::automatic);
  EXPECT_GE(model.lane_count(), 1);
}

}  // namespace

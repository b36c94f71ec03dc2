// Speed of SphericalHarmonicGravity against GeographicLib's SphericalHarmonic (Clenshaw), both
// computing the EGM96 36x36 perturbation potential and gradient at the same Earth-fixed points.
// Before the timings it prints the agreement of the two on the benchmark points, and whether the
// satellite-lane (batched) kernels give the bits of the single-satellite path.
// Built as build/bench/bench_gravity; run it directly or via tools/bench_all.sh (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <GeographicLib/SphericalHarmonic.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "sim/gravity/spherical_harmonics.hpp"

namespace {

using ff::Vec3;

const ff::GravityField& egm96() {
  static const ff::GravityField field = ff::read_gfc(std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc");
  return field;
}

// 64 points in the LEO shell 1.0..1.3 R_E, uniform on the sphere.
const std::vector<Vec3>& points() {
  static const std::vector<Vec3> list = [] {
    std::vector<Vec3> p;
    std::mt19937_64 engine(42);
    const auto uniform = [&](double lo, double hi) {
      return lo + (hi - lo) * static_cast<double>(engine() >> 11) * 0x1.0p-53;
    };
    for (int k = 0; k < 64; ++k) {
      const double r = uniform(1.0, 1.3), sin_lat = uniform(-1.0, 1.0), lon = uniform(-3.14159, 3.14159);
      const double cos_lat = std::sqrt(1.0 - sin_lat * sin_lat);
      p.emplace_back(r * cos_lat * std::cos(lon), r * cos_lat * std::sin(lon), r * sin_lat);
    }
    return p;
  }();
  return list;
}

int bench_degree(const benchmark::State& state) { return static_cast<int>(state.range(0)); }

void BM_Ours_Single(benchmark::State& state) {
  const int n = bench_degree(state);
  const ff::SphericalHarmonicGravity model(egm96(), n, n, ff::EarthRotation(0.0, false));
  for (auto _ : state)
    for (const Vec3& p : points()) benchmark::DoNotOptimize(model.evaluate_fixed(p));
  state.SetItemsProcessed(state.iterations() * static_cast<long>(points().size()));
}

// add_acceleration over a formation of range(1) satellites (frame rotation included), per satellite.
void BM_Ours_Formation(benchmark::State& state) {
  const int n = bench_degree(state);
  const auto satellites = static_cast<std::size_t>(state.range(1));
  const ff::SphericalHarmonicGravity model(egm96(), n, n, ff::EarthRotation(0.0, true));
  std::vector<Vec3> a(satellites, Vec3::Zero());
  const std::span<const Vec3> all(points());
  for (auto _ : state)
    for (std::size_t first = 0; first + satellites <= all.size(); first += satellites) {
      model.add_acceleration(1.0, all.subspan(first, satellites), a);
      benchmark::ClobberMemory();
    }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(all.size() / satellites * satellites));
}

// add_acceleration of a formation of range(1) satellites through the kernel range(0)
// (0 scalar, 4 AVX2, 8 AVX-512F lanes), per satellite: the batched N-satellite force path.
void BM_Ours_Batch(benchmark::State& state) {
  const auto lanes = state.range(0) == 8   ? ff::GravityLanes::avx512
                     : state.range(0) == 4 ? ff::GravityLanes::avx2
                                           : ff::GravityLanes::scalar;
  if (!ff::SphericalHarmonicGravity::lanes_supported(lanes)) {
    state.SkipWithError("kernel not supported on this processor");
    return;
  }
  const auto satellites = static_cast<std::size_t>(state.range(1));
  ff::SphericalHarmonicGravity model(egm96(), 36, 36, ff::EarthRotation(0.0, true));
  model.set_lanes(lanes);
  std::vector<Vec3> r, a(satellites, Vec3::Zero());
  for (std::size_t k = 0; k < satellites; ++k) r.push_back(points()[k % points().size()]);
  for (auto _ : state) {
    model.add_acceleration(1.0, r, a);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(satellites));
}

// GeographicLib's SphericalHarmonic on our coefficients (degree >= 2, FULL normalization), with
// the radius in R_E: V = sum (a/r)^(n+1) ..., so our potential is (mu / a) V.
GeographicLib::SphericalHarmonic geographiclib_model(int n, std::vector<double>& c, std::vector<double>& s) {
  for (int m = 0; m <= n; ++m)
    for (int k = m; k <= n; ++k) {
      c.push_back(k >= 2 ? egm96().c_nm(k, m) : 0.0);
      if (m > 0) s.push_back(k >= 2 ? egm96().s_nm(k, m) : 0.0);
    }
  const ff::SphericalHarmonicGravity ours(egm96(), n, n, ff::EarthRotation(0.0, false));
  return GeographicLib::SphericalHarmonic(c, s, n, ours.radius(), GeographicLib::SphericalHarmonic::FULL);
}

void BM_GeographicLib(benchmark::State& state) {
  const int n = bench_degree(state);
  std::vector<double> c, s;
  const GeographicLib::SphericalHarmonic harmonic = geographiclib_model(n, c, s);
  for (auto _ : state)
    for (const Vec3& p : points()) {
      double gx, gy, gz;
      benchmark::DoNotOptimize(harmonic(p.x(), p.y(), p.z(), gx, gy, gz));
      benchmark::DoNotOptimize(gx + gy + gz);
    }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(points().size()));
}

BENCHMARK(BM_Ours_Single)->Arg(8)->Arg(36);
BENCHMARK(BM_Ours_Formation)->Args({36, 2})->Args({36, 8});
BENCHMARK(BM_Ours_Batch)->ArgsProduct({{0, 4, 8}, {2, 8, 96}});
BENCHMARK(BM_GeographicLib)->Arg(8)->Arg(36);

// Agreement on the benchmark points (36x36): gradient max |dg| / |g|; potential max |dU| over
// max |U| (U itself passes through zero, so a pointwise ratio would measure nothing).
void print_agreement() {
  std::vector<double> c, s;
  const GeographicLib::SphericalHarmonic harmonic = geographiclib_model(36, c, s);
  ff::SphericalHarmonicGravity model(egm96(), 36, 36, ff::EarthRotation(0.0, false));
  const double mu_over_a = model.mu() / model.radius();
  double max_dg = 0.0, max_du = 0.0, max_u = 0.0;
  for (const Vec3& p : points()) {
    double gx, gy, gz;
    const double v = mu_over_a * harmonic(p.x(), p.y(), p.z(), gx, gy, gz);
    const Vec3 g = mu_over_a * Vec3(gx, gy, gz);
    const auto ours = model.evaluate_fixed(p);
    max_dg = std::max(max_dg, (ours.gradient - g).norm() / g.norm());
    max_du = std::max(max_du, std::abs(ours.potential - v));
    max_u = std::max(max_u, std::abs(v));
  }
  std::printf(
      "agreement with GeographicLib (EGM96 36x36, %zu points, r = 1.0..1.3): gradient %.2e relative, "
      "potential %.2e of max |U|\n",
      points().size(), max_dg, max_du / max_u);
  for (const auto lanes : {ff::GravityLanes::avx2, ff::GravityLanes::avx512}) {
    if (!ff::SphericalHarmonicGravity::lanes_supported(lanes)) continue;
    model.set_lanes(lanes);
    std::vector<ff::SphericalHarmonicGravity::FixedValue> batch(points().size());
    model.evaluate_fixed_batch(points(), batch);
    std::size_t differ = 0;
    for (std::size_t k = 0; k < points().size(); ++k) {
      const auto one = model.evaluate_fixed(points()[k]);
      differ += std::memcmp(&one.potential, &batch[k].potential, sizeof(double)) != 0 ||
                std::memcmp(one.gradient.data(), batch[k].gradient.data(), 3 * sizeof(double)) != 0;
    }
    std::printf("%d-lane kernel: %zu of %zu points differ in any bit from the single-satellite path\n",
                model.lane_count(), differ, points().size());
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  print_agreement();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// Cost of one force evaluation of each model of the full run for formations of N satellites
// (Google Benchmark), per evaluation of all N: where the time of `formflight bench scaling` goes.
// The mean-direction thrust is also timed as the plain per-satellite loop (every pair from both
// ends, thrust.hpp's definition), the peer of its pair pass.
// Built as build/bench/bench_forces; run by tools/bench_all.sh (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sim/gravity/point_mass.hpp"
#include "sim/gravity/spherical_harmonics.hpp"
#include "sim/gravity/third_body.hpp"
#include "sim/thrust/thrust.hpp"

namespace {

using ff::Vec3;

// N satellites in a cloud ~20 km across at 1.1 R_E.
std::vector<Vec3> formation(std::size_t n) {
  std::mt19937_64 engine(n);
  const auto uniform = [&] { return static_cast<double>(engine() >> 11) * 0x1.0p-53 - 0.5; };
  std::vector<Vec3> r;
  for (std::size_t k = 0; k < n; ++k) r.emplace_back(1.1 + 3e-3 * uniform(), 3e-3 * uniform(), 3e-3 * uniform());
  return r;
}

void run(benchmark::State& state, const ff::ForceModel& model) {
  const auto r = formation(static_cast<std::size_t>(state.range(0)));
  std::vector<Vec3> a(r.size(), Vec3::Zero());
  double t = 0.0;
  for (auto _ : state) {
    model.add_acceleration(t, r, a);
    t += 1e-3;  // stays within one ephemeris piece
    benchmark::ClobberMemory();
  }
}

void BM_PointMass(benchmark::State& state) { run(state, ff::PointMass()); }

void BM_Harmonics36(benchmark::State& state) {
  static const ff::GravityField field = ff::read_gfc(std::string(FORMFLIGHT_ASSET_DIR) + "/gravity/egm96_to36.gfc");
  run(state, ff::SphericalHarmonicGravity(field, 36, 36, ff::EarthRotation(0.0, true)));
}

void BM_SunMoon(benchmark::State& state) {
  run(state, ff::ThirdBodyGravity(ff::ThirdBodySet{true, true}, ff::Epoch{}));
}

ff::ThrustConfig mean_direction() {
  ff::ThrustConfig config;
  config.terms = {{1.0, 1e-6}};
  config.coupling = ff::ThrustCoupling::mean_direction;
  return config;
}

void BM_ThrustMeanDirection(benchmark::State& state) {
  run(state, ff::ThrustForce(mean_direction(), static_cast<std::size_t>(state.range(0))));
}

// The per-satellite loop: each pair's unit vector computed from both ends.
void BM_ThrustMeanDirectionPlainLoop(benchmark::State& state) {
  const auto r = formation(static_cast<std::size_t>(state.range(0)));
  std::vector<Vec3> a(r.size(), Vec3::Zero());
  for (auto _ : state) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      Vec3 sum = Vec3::Zero();
      for (std::size_t j = 0; j < r.size(); ++j) {
        if (j == k) continue;
        const Vec3 away = r[k] - r[j];
        sum += away / away.norm();
      }
      a[k] += (1e-6 / sum.norm()) * sum;
    }
    benchmark::ClobberMemory();
  }
}

BENCHMARK(BM_PointMass)->Arg(2)->Arg(24)->Arg(96);
BENCHMARK(BM_Harmonics36)->Arg(2)->Arg(24)->Arg(96);
BENCHMARK(BM_SunMoon)->Arg(2)->Arg(24)->Arg(96);
BENCHMARK(BM_ThrustMeanDirection)->Arg(3)->Arg(24)->Arg(96);
BENCHMARK(BM_ThrustMeanDirectionPlainLoop)->Arg(3)->Arg(24)->Arg(96);

}  // namespace

BENCHMARK_MAIN();

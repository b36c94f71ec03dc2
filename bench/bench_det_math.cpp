// The cost of sim/det_math.hpp against glibc's libm (whose variants depend on the CPU), and of
// the Sun and Moon series (sim/ephemeris/solar_system_series.hpp) that use it. Results: docs/PERFORMANCE.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "sim/det_math.hpp"
#include "sim/ephemeris/solar_system_series.hpp"

namespace {

std::vector<double> arguments(double lo, double hi) {
  std::vector<double> v(1024);
  for (std::size_t k = 0; k < v.size(); ++k) v[k] = lo + (hi - lo) * static_cast<double>(k) / v.size();
  return v;
}

template <double (*F)(double)>
void unary(benchmark::State& state, double lo, double hi) {
  const auto x = arguments(lo, hi);
  for (auto _ : state) {
    double sum = 0.0;
    for (double v : x) sum += F(v);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long>(x.size()));
}

double libm_sin(double x) { return std::sin(x); }
double libm_cos(double x) { return std::cos(x); }
double libm_atan(double x) { return std::atan(x); }
double libm_exp(double x) { return std::exp(x); }
double libm_log(double x) { return std::log(x); }
double libm_pow(double x) { return std::pow(x, -1.37); }
double det_pow(double x) { return ff::det::pow(x, -1.37); }

void BM_DetSin(benchmark::State& s) { unary<ff::det::sin>(s, -10.0, 10.0); }
void BM_LibmSin(benchmark::State& s) { unary<libm_sin>(s, -10.0, 10.0); }
void BM_DetCos(benchmark::State& s) { unary<ff::det::cos>(s, -10.0, 10.0); }
void BM_LibmCos(benchmark::State& s) { unary<libm_cos>(s, -10.0, 10.0); }
void BM_DetAtan(benchmark::State& s) { unary<ff::det::atan>(s, -4.0, 4.0); }
void BM_LibmAtan(benchmark::State& s) { unary<libm_atan>(s, -4.0, 4.0); }
void BM_DetExp(benchmark::State& s) { unary<ff::det::exp>(s, -20.0, 20.0); }
void BM_LibmExp(benchmark::State& s) { unary<libm_exp>(s, -20.0, 20.0); }
void BM_DetLog(benchmark::State& s) { unary<ff::det::log>(s, 1e-3, 1e3); }
void BM_LibmLog(benchmark::State& s) { unary<libm_log>(s, 1e-3, 1e3); }
void BM_DetPow(benchmark::State& s) { unary<det_pow>(s, 1e-3, 1e3); }
void BM_LibmPow(benchmark::State& s) { unary<libm_pow>(s, 1e-3, 1e3); }
BENCHMARK(BM_DetSin);
BENCHMARK(BM_LibmSin);
BENCHMARK(BM_DetCos);
BENCHMARK(BM_LibmCos);
BENCHMARK(BM_DetAtan);
BENCHMARK(BM_LibmAtan);
BENCHMARK(BM_DetExp);
BENCHMARK(BM_LibmExp);
BENCHMARK(BM_DetLog);
BENCHMARK(BM_LibmLog);
BENCHMARK(BM_DetPow);
BENCHMARK(BM_LibmPow);

void BM_SunSeries(benchmark::State& state) {
  double jd = 2457023.5, p[3];
  for (auto _ : state) {
    ff::sun_geocentric_au(jd, 0.0, p);
    benchmark::DoNotOptimize(p);
    jd += 0.37;
  }
}
void BM_MoonSeries(benchmark::State& state) {
  double jd = 2457023.5, p[3];
  for (auto _ : state) {
    ff::moon_geocentric_au(jd, 0.0, p);
    benchmark::DoNotOptimize(p);
    jd += 0.37;
  }
}
BENCHMARK(BM_SunSeries);
BENCHMARK(BM_MoonSeries);

}  // namespace

BENCHMARK_MAIN();

// The theta-oscillation analysis on synthetic signals with known answers: a slow harmonic
// theta(t) = A sin(2 pi t / P) plus a once-per-orbit wiggle that the orbit average removes.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/diagnostics/theta_oscillation.hpp"
#include "sim/units.hpp"

namespace ff {
namespace {

struct Synthetic {
  double amplitude = 1e-3, period = 700.0, offset = 2e-4, wiggle = 5e-4, orbit = 7.2, sample = 0.5, duration = 7000.0;
};

ThetaOscillation::Result analyse(const Synthetic& s) {
  ThetaOscillation analysis(s.orbit);
  const auto n = static_cast<long long>(s.duration / s.sample);
  for (long long k = 0; k <= n; ++k) {
    const double t = k * s.sample;
    analysis.add(t, s.offset + s.amplitude * std::sin(units::two_pi * t / s.period) +
                        s.wiggle * std::sin(units::two_pi * t / s.orbit + 0.3));
  }
  return analysis.result();
}

// The moving average over W scales a sinusoid of period P by sinc(pi W / P).
double averaged_amplitude(const Synthetic& s) {
  const double x = units::pi * s.orbit / s.period;
  return s.amplitude * std::sin(x) / x;
}

bool period_matches(const ThetaOscillation::Result& r, double period) {
  // Crossings are located by linear interpolation between samples 0.5 tu apart on a curve of
  // period 700 tu: the interpolation error is far below 1e-4 of the period.
  return std::abs(r.period_tu - period) < 1e-4 * period;
}

TEST(ThetaOscillation, RecoversPeriodAmplitudeAndMean) {
  const Synthetic s;
  const auto r = analyse(s);
  EXPECT_TRUE(period_matches(r, s.period)) << r.period_tu;
  EXPECT_EQ(r.upward_crossings, 9);  // t = 700 ... 6300; the one at t = 0 precedes the first window
  // The wiggle averages out exactly for a continuous signal; the linear interpolant of samples
  // 0.5 tu apart leaves a residue of order wiggle * (2 pi sample / orbit)^2 / 12 ~ 1.6e-5 times the
  // wiggle. The mean over a whole number of slow periods is the offset to within the window edge.
  EXPECT_NEAR(r.amplitude_rad, averaged_amplitude(s), 2e-6);
  EXPECT_NEAR(r.mean_rad, s.offset, 2e-6);
}

TEST(ThetaOscillation, DesignedToFailWrongPeriodIsRejected) {
  const Synthetic s;
  EXPECT_FALSE(period_matches(analyse(s), s.period * 1.01));
}

TEST(ThetaOscillation, NoOscillationGivesNoPeriod) {
  Synthetic s;
  s.amplitude = 0.0;
  s.wiggle = 0.0;
  const auto r = analyse(s);
  EXPECT_TRUE(std::isnan(r.period_tu));
  EXPECT_NEAR(r.amplitude_rad, 0.0, 1e-15);  // the offset 2e-4 minus its mean: rounding only
}

TEST(ThetaOscillation, UnwrapsAcrossPi) {
  // theta circulating slowly through +-pi must not produce spurious jumps in the average.
  ThetaOscillation analysis(7.0);
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.5 * k;
    double theta = 3.0 + 1e-3 * t;  // passes pi at t ~ 142
    theta = std::remainder(theta, units::two_pi);
    analysis.add(t, theta);
  }
  const auto r = analysis.result();
  // A straight line has no upward crossings of itself minus its mean but one; amplitude is half
  // the span of the averaged line: 1e-3 * (1000 - 7) / 2.
  EXPECT_NEAR(r.amplitude_rad, 1e-3 * (1000.0 - 7.0) / 2.0, 1e-9);
}

}  // namespace
}  // namespace ff

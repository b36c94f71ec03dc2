// Both integrators with the J2 force: the secular node and perigee rates against the
// first-order theory, and gauss_jackson8 against dop853 (tight) on the paper's pair.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "support/integrator_j2_support.hpp"

namespace ff {
namespace {

// ---------------------------------------------------------------- secular rates
struct Rates {
  double node_rad_tu, perigee_rad_tu;
};

// First-order secular rates (e.g. Vallado, Fundamentals of Astrodynamics, ch. 9):
// dOmega/dt = -3/2 n J2 (R/p)^2 cos i,
// domega/dt = 3/4 n J2 (R/p)^2 (5 cos^2 i - 1), R = 1, mu = 1.
Rates first_order_rates(double a, double e, double i_rad, double j2) {
  const double n = std::sqrt(1.0 / (a * a * a)), p = a * (1.0 - e * e), k = n * j2 / (p * p);
  const double c = std::cos(i_rad);
  return {-1.5 * k * c, 0.75 * k * (5.0 * c * c - 1.0)};
}

struct MeanElements {
  double a, e, i_rad, node_rad, perigee_rad;
};

// Averages of the osculating elements over `revolutions` whole Keplerian periods from the
// integrator's current time, 64 samples per period (angles averaged as offsets from the
// first sample, so they do not wrap).
MeanElements average_over_revolutions(Integrator& integrator, double t0_tu, double period_tu, int revolutions) {
  const int samples = 64 * revolutions;
  MeanElements mean{0, 0, 0, 0, 0};
  double node0 = 0, perigee0 = 0;
  FormationState out;
  for (int j = 0; j < samples; ++j) {
    EXPECT_EQ(integrator.advance_to(t0_tu + (j + 0.5) * period_tu / 64.0, out), RunStatus::ok);
    const KeplerElements el = state_to_elements({out.r[0], out.v[0]});
    if (j == 0) {
      node0 = el.raan_rad;
      perigee0 = el.argp_rad;
    }
    mean.a += el.a / samples;
    mean.e += el.e / samples;
    mean.i_rad += el.i_rad / samples;
    mean.node_rad += wrap_pi(el.raan_rad - node0) / samples;
    mean.perigee_rad += wrap_pi(el.argp_rad - perigee0) / samples;
  }
  mean.node_rad += node0;
  mean.perigee_rad += perigee0;
  return mean;
}

// The measured rates agree with the first-order theory to `relative` of the rate. The
// tolerance 5e-3: the neglected second-order secular terms are O(J2) = 1e-3 relative, and
// evaluating the formulas with averaged osculating a, e, i instead of Brouwer mean elements
// is another O(J2) relative; the short-period terms average out over whole revolutions.
bool rates_match(const Rates& measured, const Rates& predicted, double relative = 5e-3) {
  return std::abs(measured.node_rad_tu - predicted.node_rad_tu) <= relative * std::abs(predicted.node_rad_tu) &&
         std::abs(measured.perigee_rad_tu - predicted.perigee_rad_tu) <= relative * std::abs(predicted.perigee_rad_tu);
}

Rates measure_rates(const std::string& method, MeanElements* start_out = nullptr) {
  KeplerElements el;
  el.a = units::km_to_re(7500.0);
  el.e = 0.05;
  el.i_rad = 50.0 * units::deg;
  el.raan_rad = 0.4;
  el.argp_rad = 1.1;
  const auto model = test::earth_j2();
  Acceleration f(*model);
  IntegratorOptions options;
  options.tolerance = 1e-12;
  auto integrator = make_integrator(method, f, test::state_from_elements({el}), options);
  const double period = test::period_tu(el.a);
  const int revolutions = 5;
  const double span_tu = units::days_to_tu(32.0);
  const MeanElements start = average_over_revolutions(*integrator, 0.0, period, revolutions);
  const MeanElements end = average_over_revolutions(*integrator, span_tu, period, revolutions);
  if (start_out) *start_out = start;
  return {wrap_pi(end.node_rad - start.node_rad) / span_tu, wrap_pi(end.perigee_rad - start.perigee_rad) / span_tu};
}

TEST(IntegratorJ2, SecularNodeAndPerigeeRatesOver32Days) {
  for (const std::string& method : integrator_names()) {
    MeanElements mean;
    const Rates measured = measure_rates(method, &mean);
    const Rates predicted = first_order_rates(mean.a, mean.e, mean.i_rad, units::j2_paper);
    std::printf("%s: node rate %.6e (theory %.6e, rel. diff %.2e), perigee rate %.6e (theory %.6e, rel. diff %.2e)\n",
                method.c_str(), measured.node_rad_tu, predicted.node_rad_tu,
                measured.node_rad_tu / predicted.node_rad_tu - 1.0, measured.perigee_rad_tu, predicted.perigee_rad_tu,
                measured.perigee_rad_tu / predicted.perigee_rad_tu - 1.0);
    EXPECT_TRUE(rates_match(measured, predicted)) << method;
  }
}

TEST(IntegratorJ2, FailingVariantRejectsRatesOfAWrongJ2) {
  MeanElements mean;
  const Rates measured = measure_rates("gauss_jackson8", &mean);
  EXPECT_FALSE(rates_match(measured, first_order_rates(mean.a, mean.e, mean.i_rad, 1.01 * units::j2_paper)));
}

// ---------------------------------------------------------------- fast method vs reference
// The paper's pair with J2 over 1e5 tu (2.6 years, 13850 revolutions). The reference is
// dop853 at 1e-15; its own accuracy is stated by comparing it with gauss_jackson8 at 400
// steps per revolution (an independent, still tighter solution).
bool agrees(const test::Agreement& a, double position_m, double separation_m) {
  return a.position_m < position_m && a.separation_m < separation_m;
}

TEST(IntegratorJ2, GaussJacksonAgreesWithTightDop853Over1e5Tu) {
  const double t = 1e5;
  std::uint64_t evals_ref = 0, evals_default = 0, evals_tight = 0;
  const FormationState reference = test::run_pair("dop853", 1e-15, t, &evals_ref);
  const FormationState fast_default = test::run_pair("gauss_jackson8", 1e-12, t, &evals_default);
  const FormationState fast_tight = test::run_pair("gauss_jackson8", 1e-13, t, &evals_tight);
  const FormationState check = test::run_pair("gauss_jackson8", 1e-12, t, nullptr, 400.0);
  ASSERT_FALSE(reference.r.empty() || fast_default.r.empty() || fast_tight.r.empty() || check.r.empty());
  const test::Agreement d = test::agreement(fast_default, reference), s = test::agreement(fast_tight, reference),
                        r = test::agreement(check, reference);
  const auto print = [](const char* what, const test::Agreement& a) {
    std::printf("%-42s position %.3g m, along-track %.3g m, separation %.3g m\n", what, a.position_m, a.along_track_m,
                a.separation_m);
  };
  print("gauss_jackson8 1e-12 vs dop853 1e-15", d);
  print("gauss_jackson8 1e-13 vs dop853 1e-15", s);
  print("gauss_jackson8 400 steps/rev vs dop853 1e-15", r);
  print("gauss_jackson8 1e-13 vs 400 steps/rev", test::agreement(fast_tight, check));
  std::printf("evaluations: dop853 1e-15 %llu, gauss_jackson8 1e-12 %llu, 1e-13 %llu\n",
              static_cast<unsigned long long>(evals_ref), static_cast<unsigned long long>(evals_default),
              static_cast<unsigned long long>(evals_tight));
  // Measured: tolerance 1e-12: 168 m position (all along-track: a phase error), 100 m
  // separation, for 2.2e6 evaluations; tolerance 1e-13: 0.8 m and 0.5 m for 8 times fewer
  // evaluations than the reference (1.9e7). Against the 400 steps/rev solution (error ~1 cm,
  // from the two-body tables) dop853 1e-15 is 1.2 m off and gauss_jackson8 1e-13 2.0 m: both
  // are at their roundoff/truncation floor of ~1e-7 relative after 2.6 years, and they agree
  // better than that. Bounds: about twice the measurements.
  EXPECT_TRUE(agrees(d, 350.0, 200.0));
  EXPECT_GT(d.along_track_m, 0.99 * d.position_m);  // the disagreement is a phase (along-track) error
  EXPECT_TRUE(agrees(s, 2.0, 1.5));
  EXPECT_TRUE(agrees(r, 2.5, 1.5));
  EXPECT_TRUE(agrees(test::agreement(fast_tight, check), 4.0, 3.0));
  // Failing variant: the same check rejects the tight run with satellite 2 moved 2 m along-track.
  FormationState moved = fast_tight;
  moved.r[1] += units::km_to_re(2e-3) * reference.v[1].normalized();
  EXPECT_FALSE(agrees(test::agreement(moved, reference), 2.0, 1.5));
}

}  // namespace
}  // namespace ff

// The contract of sim/integrators/integrator.hpp, for every method make_integrator knows: sampling does
// not change the trajectory, failures stop with the right status and the last good state,
// restart continues as a fresh start, requests go forward only.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/gravity/j2_gravity.hpp"
#include "sim/gravity/point_mass.hpp"
#include "sim/integrators/integrator_support.hpp"
#include "support/integrator_test_support.hpp"

namespace ff {
namespace {

// Earth point mass + J2: the forces of a typical run.
class EarthJ2 final : public ForceModel {
 public:
  std::string_view name() const override { return "earth_j2"; }
  std::string description() const override { return "point mass + J2"; }
  void add_acceleration(double t, std::span<const Vec3> r, std::span<Vec3> a) const override {
    central_.add_acceleration(t, r, a);
    j2_.add_acceleration(t, r, a);
  }

 private:
  PointMass central_;
  J2Gravity j2_;
};

// A force that turns into NaN after t_bad_tu (a model failure the integrator must report).
class NanAfter final : public ForceModel {
 public:
  explicit NanAfter(double t_bad_tu) : t_bad_tu_(t_bad_tu) {}
  std::string_view name() const override { return "nan_after"; }
  std::string description() const override { return "point mass, NaN after t_bad"; }
  void add_acceleration(double t, std::span<const Vec3> r, std::span<Vec3> a) const override {
    central_.add_acceleration(t, r, a);
    if (t > t_bad_tu_)
      for (Vec3& x : a) x.x() = std::numeric_limits<double>::quiet_NaN();
  }

 private:
  double t_bad_tu_;
  PointMass central_;
};

FormationState two_satellite_leo() {
  KeplerElements a, b;
  a.a = units::km_to_re(7000.0);
  a.e = 0.01;
  a.i_rad = 30.0 * units::deg;
  b = a;
  b.a = units::km_to_re(7001.0);
  b.argp_rad = units::pi;
  b.mean_anomaly_rad = -units::pi;
  return test::state_from_elements({a, b});
}

class Contract : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<Integrator> make(Acceleration& f, const FormationState& s, const IntegratorOptions& o = {}) const {
    return make_integrator(GetParam(), f, s, o);
  }
};

// ---------------------------------------------------------------- sampling
// Samples every 0.37 tu, every third of those, and only the last: bitwise the same states at
// the common times, and the same number of steps.
TEST_P(Contract, SamplingDoesNotChangeTheTrajectory) {
  const EarthJ2 model;
  const FormationState s = two_satellite_leo();
  const auto sampled = [&](int every, std::vector<FormationState>& states) {
    Acceleration f(model);
    auto integrator = make(f, s);
    FormationState out;
    for (int i = every; i <= 270; i += every) {  // up to 100 tu
      EXPECT_EQ(integrator->advance_to(i * 0.37, out), RunStatus::ok);
      if (i % 27 == 0) states.push_back(out);
    }
    return integrator->steps();
  };
  std::vector<FormationState> dense, sparse, once;
  const auto steps_dense = sampled(1, dense), steps_sparse = sampled(3, sparse), steps_once = sampled(270, once);
  ASSERT_EQ(dense.size(), 10u);
  ASSERT_EQ(sparse.size(), 10u);
  for (std::size_t i = 0; i < dense.size(); ++i)
    EXPECT_TRUE(test::bitwise_equal(dense[i], sparse[i])) << "sample " << i;
  EXPECT_TRUE(test::bitwise_equal(dense.back(), once.back()));
  EXPECT_EQ(steps_dense, steps_sparse);
  EXPECT_EQ(steps_dense, steps_once);
}

TEST(ContractChecks, FailingVariantBitwiseComparisonSeesOneUlp) {
  FormationState a = two_satellite_leo(), b = a;
  b.r[1].y() = std::nextafter(b.r[1].y(), 10.0);
  EXPECT_FALSE(test::bitwise_equal(a, b));
}

// ---------------------------------------------------------------- failures
// A failed run returns the last good state: the state a fresh run reaches at that state's
// own time, earlier than the request, and the same again on every later call.
bool is_last_good_state(const FormationState& out, double requested_tu, const FormationState& fresh_at_out_time) {
  return out.t_tu < requested_tu && test::bitwise_equal(out, fresh_at_out_time);
}

TEST_P(Contract, ImpactStopsAtTheLastGoodState) {
  KeplerElements el;
  el.a = 1.3;
  el.e = 0.3;  // perigee 0.91 R_E: inside the Earth
  el.i_rad = 0.5;
  el.mean_anomaly_rad = units::pi;  // start at apogee
  const FormationState s = test::state_from_elements({el});
  const PointMass model;
  Acceleration f(model);
  auto integrator = make(f, s);
  FormationState out;
  const double t = test::period_tu(el.a);
  ASSERT_EQ(integrator->advance_to(t, out), RunStatus::impact);
  EXPECT_GE(out.r[0].norm(), 1.0);
  EXPECT_LT(out.r[0].norm(), 1.05);  // stopped within a step of the surface
  EXPECT_TRUE(test::within(out.r[0], test::kepler_after(el, out.t_tu).r, 1e-9));
  Acceleration f2(model);
  auto fresh = make(f2, s);
  FormationState reference;
  ASSERT_EQ(fresh->advance_to(out.t_tu, reference), RunStatus::ok);
  EXPECT_TRUE(is_last_good_state(out, t, reference));
  FormationState again;
  EXPECT_EQ(integrator->advance_to(t + 1.0, again), RunStatus::impact);  // sticky
  EXPECT_TRUE(test::bitwise_equal(again, out));
}

TEST_P(Contract, FailingVariantLastGoodCheckRejectsTheInitialState) {
  KeplerElements el;
  el.a = 1.3;
  el.e = 0.3;
  el.mean_anomaly_rad = units::pi;
  const FormationState s = test::state_from_elements({el});
  const PointMass model;
  Acceleration f(model);
  auto integrator = make(f, s);
  FormationState out;
  ASSERT_EQ(integrator->advance_to(test::period_tu(el.a), out), RunStatus::impact);
  EXPECT_FALSE(is_last_good_state(out, test::period_tu(el.a), s));
}

TEST_P(Contract, NonFiniteForceStopsBeforeTheBadTime) {
  const NanAfter model(3.3);
  const FormationState s = two_satellite_leo();
  Acceleration f(model);
  auto integrator = make(f, s);
  FormationState out;
  ASSERT_EQ(integrator->advance_to(10.0, out), RunStatus::non_finite);
  EXPECT_LE(out.t_tu, 3.3);
  EXPECT_GT(out.t_tu, 2.5);  // it got as far as the force allowed, less a step or two
  EXPECT_TRUE(all_finite(out.r) && all_finite(out.v));
  FormationState again;
  EXPECT_EQ(integrator->advance_to(11.0, again), RunStatus::non_finite);
  EXPECT_TRUE(test::bitwise_equal(again, out));
}

TEST_P(Contract, StepBelowMinimumCollapses) {
  // The natural LEO step (~0.05-0.1 tu) is below min_step: the first step collapses and the
  // initial state is the last good one.
  const FormationState s = two_satellite_leo();
  const PointMass model;
  Acceleration f(model);
  IntegratorOptions options;
  options.min_step_tu = 0.5;
  auto integrator = make(f, s, options);
  FormationState out;
  ASSERT_EQ(integrator->advance_to(5.0, out), RunStatus::step_collapse);
  EXPECT_TRUE(test::bitwise_equal(out, s));
}

TEST(ContractDop853, StepCollapsesNearASingularity) {
  // A satellite falling straight onto a second point mass at (3, 0, 0): the adaptive step
  // shrinks without bound near the singularity, below min_step_tu.
  class Attractor final : public ForceModel {
   public:
    std::string_view name() const override { return "attractor"; }
    std::string description() const override { return "point mass at (3, 0, 0)"; }
    void add_acceleration(double, std::span<const Vec3> r, std::span<Vec3> a) const override {
      for (std::size_t k = 0; k < r.size(); ++k) {
        const Vec3 d = r[k] - Vec3(3.0, 0.0, 0.0);
        a[k] -= d / (d.squaredNorm() * d.norm());
      }
    }
  } model;
  const FormationState s = test::state_from({{Vec3(5.0, 0.0, 0.0), Vec3::Zero()}});
  Acceleration f(model);
  IntegratorOptions options;
  options.min_step_tu = 1e-6;
  auto integrator = make_integrator("dop853", f, s, options);
  FormationState out;
  ASSERT_EQ(integrator->advance_to(10.0, out), RunStatus::step_collapse);
  EXPECT_LT((out.r[0] - Vec3(3.0, 0.0, 0.0)).norm(), 1e-2);  // it got close first
  EXPECT_TRUE(all_finite(out.r) && all_finite(out.v));
}

TEST(ContractGaussJackson, RadialOrbitHasNoStepAndCollapses) {
  // No angular momentum: the time scale at perigee is zero, so no fixed step exists.
  const FormationState s = test::state_from({{Vec3(3.0, 0.0, 0.0), Vec3(0.1, 0.0, 0.0)}});
  const PointMass model;
  Acceleration f(model);
  auto integrator = make_integrator("gauss_jackson8", f, s, IntegratorOptions{});
  FormationState out;
  EXPECT_EQ(integrator->advance_to(1.0, out), RunStatus::step_collapse);
  EXPECT_TRUE(test::bitwise_equal(out, s));
}

TEST(ContractGaussJackson, StepTooLargeForTheCorrectorCollapses) {
  // Four steps per revolution: the start-up corrector cannot converge.
  KeplerElements el;
  el.a = 1.2;
  const FormationState s = test::state_from_elements({el});
  const PointMass model;
  Acceleration f(model);
  IntegratorOptions options;
  options.initial_step_tu = test::period_tu(el.a) / 4.0;
  options.max_step_tu = 100.0;
  auto integrator = make_integrator("gauss_jackson8", f, s, options);
  FormationState out;
  EXPECT_EQ(integrator->advance_to(10.0, out), RunStatus::step_collapse);
  EXPECT_TRUE(test::bitwise_equal(out, s));
}

// ---------------------------------------------------------------- restart
TEST_P(Contract, RestartContinuesExactlyLikeAFreshStart) {
  const EarthJ2 model;
  const FormationState s = two_satellite_leo();
  Acceleration f(model);
  auto integrator = make(f, s);
  FormationState mid;
  ASSERT_EQ(integrator->advance_to(10.3, mid), RunStatus::ok);
  FormationState kicked = mid;  // a discontinuity: a velocity kick of ~6 m/s
  kicked.v[0] += 1e-3 * kicked.v[0].normalized();
  integrator->restart(kicked);
  FormationState after_restart, after_fresh;
  ASSERT_EQ(integrator->advance_to(40.0, after_restart), RunStatus::ok);
  Acceleration f2(model);
  auto fresh = make(f2, kicked);
  ASSERT_EQ(fresh->advance_to(40.0, after_fresh), RunStatus::ok);
  EXPECT_TRUE(test::bitwise_equal(after_restart, after_fresh));
}

TEST_P(Contract, RestartClearsAFailure) {
  const NanAfter bad(3.3);
  const FormationState s = two_satellite_leo();
  Acceleration f(bad);
  auto integrator = make(f, s);
  FormationState out;
  ASSERT_EQ(integrator->advance_to(10.0, out), RunStatus::non_finite);
  const PointMass good;
  f.set_model(good);
  integrator->restart(out);
  EXPECT_EQ(integrator->advance_to(20.0, out), RunStatus::ok);
}

TEST_P(Contract, RequestsMustNotGoBackwards) {
  const PointMass model;
  Acceleration f(model);
  auto integrator = make(f, two_satellite_leo());
  FormationState out;
  ASSERT_EQ(integrator->advance_to(5.0, out), RunStatus::ok);
  EXPECT_THROW(integrator->advance_to(4.0, out), std::invalid_argument);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, Contract, ::testing::ValuesIn(integrator_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

// ---------------------------------------------------------------- registry
TEST(Registry, NamesTheDefaultFirstAndMakesEachMethod) {
  const std::vector<std::string> names = integrator_names();
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names.front(), "gauss_jackson8");
  const PointMass model;
  Acceleration f(model);
  for (const std::string& name : names) EXPECT_EQ(make_integrator(name, f, two_satellite_leo(), {})->name(), name);
  EXPECT_THROW(make_integrator("rk4", f, two_satellite_leo(), {}), std::invalid_argument);
}

}  // namespace
}  // namespace ff

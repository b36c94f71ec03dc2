// sim/det_math.hpp against two independent references and against its own committed bits.
// - Accuracy: the error in ulps of the double result, against glibc's x87 long double
//   functions (64-bit significands: their own error, ~1 ulp of long double, is 2^-11 ulp of a
//   double, negligible here), over 200000 arguments per function and range. Stated bound:
//   below 1 ulp (det_math.hpp); the assertion is the stated bound, the measured maximum is printed.
// - Agreement with glibc's double functions (themselves within 1 ulp): at most 1 ulp apart.
// - Bits: committed outputs for committed inputs (hexadecimal, exact), which must not change:
//   a change moves every trajectory and the committed replay hashes. They were produced by this
//   implementation; they are not a second reference for accuracy.
// - Special values: C99 Annex F.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "sim/det_math.hpp"

namespace {

using Unary = std::function<double(double)>;
using UnaryLong = std::function<long double(long double)>;

// |got - exact| in units of the spacing of doubles at the exact value.
double ulp_error(double got, long double exact) {
  if (std::isinf(exact) && got == exact) return 0.0;
  int exponent = 0;
  std::frexp(static_cast<double>(exact), &exponent);
  const long double ulp = std::ldexp(1.0L, std::max(exponent - 53, -1074));
  return static_cast<double>(std::fabs(static_cast<long double>(got) - exact) / ulp);
}

long long ulp_distance(double a, double b) {
  std::int64_t ia = 0, ib = 0;
  std::memcpy(&ia, &a, 8);
  std::memcpy(&ib, &b, 8);
  if (ia < 0) ia = std::numeric_limits<std::int64_t>::min() - ia;
  if (ib < 0) ib = std::numeric_limits<std::int64_t>::min() - ib;
  return ia > ib ? ia - ib : ib - ia;
}

struct Sweep {
  double max_error_ulp = 0.0;  // against long double
  long long max_libm_ulp = 0;  // against glibc double
  double libm_equal_fraction = 0.0;
};

Sweep sweep(const Unary& ours, const Unary& libm, const UnaryLong& exact, const std::vector<double>& args) {
  Sweep s;
  std::size_t equal = 0;
  for (double x : args) {
    const double got = ours(x);
    s.max_error_ulp = std::max(s.max_error_ulp, ulp_error(got, exact(x)));
    const long long d = ulp_distance(got, libm(x));
    s.max_libm_ulp = std::max(s.max_libm_ulp, d);
    equal += d == 0 ? 1 : 0;
  }
  s.libm_equal_fraction = static_cast<double>(equal) / static_cast<double>(args.size());
  return s;
}

std::vector<double> uniform(double lo, double hi, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 engine(seed);
  std::vector<double> v(n);
  for (auto& x : v) x = lo + (hi - lo) * static_cast<double>(engine() >> 11) * 0x1.0p-53;
  return v;
}

// Log-uniform magnitudes in [2^lo, 2^hi], both signs if `signed_values`.
std::vector<double> log_uniform(int lo, int hi, std::size_t n, std::uint64_t seed, bool signed_values) {
  std::mt19937_64 engine(seed);
  std::vector<double> v(n);
  for (auto& x : v) {
    const double e = lo + (hi - lo) * static_cast<double>(engine() >> 11) * 0x1.0p-53;
    x = std::exp2(e);
    if (signed_values && (engine() & 1)) x = -x;
  }
  return v;
}

void expect_accurate(const std::string& name, const Unary& ours, const Unary& libm, const UnaryLong& exact,
                     const std::vector<double>& args) {
  const Sweep s = sweep(ours, libm, exact, args);
  std::printf("%-28s max error %.3f ulp, max %lld ulp from glibc, %.4f%% equal to glibc\n", name.c_str(),
              s.max_error_ulp, s.max_libm_ulp, 100.0 * s.libm_equal_fraction);
  EXPECT_LT(s.max_error_ulp, 1.0) << name;
  EXPECT_LE(s.max_libm_ulp, 1) << name;
}

constexpr std::size_t kCount = 200000;

TEST(DetMath, SinCosWithinOneUlp) {
  const auto sinl_ = [](long double x) { return sinl(x); };
  const auto cosl_ = [](long double x) { return cosl(x); };
  const auto s = [](double x) { return ff::det::sin(x); };
  const auto c = [](double x) { return ff::det::cos(x); };
  const auto ls = [](double x) { return std::sin(x); };
  const auto lc = [](double x) { return std::cos(x); };
  for (const auto& [range, args] : {std::pair{std::string("[-pi, pi]"), uniform(-3.2, 3.2, kCount, 1)},
                                    std::pair{std::string("[-1e3, 1e3]"), uniform(-1e3, 1e3, kCount, 2)},
                                    std::pair{std::string("[-1.6e6, 1.6e6]"), uniform(-1.6e6, 1.6e6, kCount, 3)},
                                    std::pair{std::string("2^-30..2^20 log"), log_uniform(-30, 20, kCount, 4, true)}}) {
    expect_accurate("sin " + range, s, ls, sinl_, args);
    expect_accurate("cos " + range, c, lc, cosl_, args);
  }
  // Near multiples of pi/2, where the reduction cancels most bits.
  std::vector<double> near;
  for (int k = 1; k < 20000; ++k) {
    const double m = k * 1.5707963267948966;
    for (int u = -3; u <= 3; ++u) near.push_back(m + u * std::ldexp(1.0, std::ilogb(m) - 52));
  }
  expect_accurate("sin near k pi/2", s, ls, sinl_, near);
  expect_accurate("cos near k pi/2", c, lc, cosl_, near);
}

TEST(DetMath, SincosIsSinAndCos) {
  for (double x : uniform(-1e4, 1e4, 20000, 5)) {
    double s = 0.0, c = 0.0;
    ff::det::sincos(x, s, c);
    ASSERT_EQ(ulp_distance(s, ff::det::sin(x)), 0) << x;
    ASSERT_EQ(ulp_distance(c, ff::det::cos(x)), 0) << x;
  }
}

TEST(DetMath, AtanAtan2WithinOneUlp) {
  const auto at = [](double x) { return ff::det::atan(x); };
  const auto lat = [](double x) { return std::atan(x); };
  const auto atl = [](long double x) { return atanl(x); };
  expect_accurate("atan [-4, 4]", at, lat, atl, uniform(-4.0, 4.0, kCount, 6));
  expect_accurate("atan 2^-30..2^70 log", at, lat, atl, log_uniform(-30, 70, kCount, 7, true));
  // atan2 over points on circles of several radii (every quadrant) and with large ratios.
  std::mt19937_64 engine(8);
  std::vector<double> ys, xs;
  for (std::size_t k = 0; k < kCount; ++k) {
    const double a = static_cast<double>(engine() >> 11) * 0x1.0p-53 * 6.4 - 3.2;
    const double r = std::exp2(static_cast<double>(engine() >> 11) * 0x1.0p-53 * 40.0 - 20.0);
    ys.push_back(r * std::sin(a));
    xs.push_back(k % 7 == 0 ? r * std::cos(a) * 1e-25 : r * std::cos(a));
  }
  double max_error = 0.0;
  long long max_libm = 0;
  for (std::size_t index = 0; index < xs.size(); ++index) {
    const double got = ff::det::atan2(ys[index], xs[index]);
    max_error = std::max(max_error, ulp_error(got, atan2l(ys[index], xs[index])));
    max_libm = std::max(max_libm, ulp_distance(got, std::atan2(ys[index], xs[index])));
  }
  std::printf("%-28s max error %.3f ulp, max %lld ulp from glibc\n", "atan2 all quadrants", max_error, max_libm);
  EXPECT_LT(max_error, 1.0);
  EXPECT_LE(max_libm, 1);
}

TEST(DetMath, ExpLogWithinOneUlp) {
  const auto e = [](double x) { return ff::det::exp(x); };
  const auto le = [](double x) { return std::exp(x); };
  const auto el = [](long double x) { return expl(x); };
  expect_accurate("exp [-1, 1]", e, le, el, uniform(-1.0, 1.0, kCount, 9));
  expect_accurate("exp [-708, 709]", e, le, el, uniform(-708.0, 709.0, kCount, 10));
  const auto l = [](double x) { return ff::det::log(x); };
  const auto ll = [](double x) { return std::log(x); };
  const auto lol = [](long double x) { return logl(x); };
  expect_accurate("log [0.5, 2]", l, ll, lol, uniform(0.5, 2.0, kCount, 11));
  expect_accurate("log 2^-1000..2^1000 log", l, ll, lol, log_uniform(-1000, 1000, kCount, 12, false));
}

TEST(DetMath, PowWithinOneUlp) {
  std::mt19937_64 engine(13);
  const auto u = [&](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(engine() >> 11) * 0x1.0p-53; };
  double max_error = 0.0;
  long long max_libm = 0;
  for (std::size_t k = 0; k < kCount; ++k) {
    // Bases and exponents of the simulation (distances to powers of the force laws, step-size
    // control) and large results near overflow.
    const double x = k % 3 == 0 ? u(1e-6, 10.0) : k % 3 == 1 ? u(0.5, 2.0) : std::exp2(u(-30.0, 30.0));
    const double y = k % 3 == 2 ? u(-30.0, 30.0) : u(-10.0, 10.0);
    const double got = ff::det::pow(x, y);
    max_error = std::max(max_error, ulp_error(got, powl(x, y)));
    max_libm = std::max(max_libm, ulp_distance(got, std::pow(x, y)));
  }
  std::printf("%-28s max error %.3f ulp, max %lld ulp from glibc\n", "pow", max_error, max_libm);
  EXPECT_LT(max_error, 1.0);
  EXPECT_LE(max_libm, 1);
  // Exact cases stay exact.
  EXPECT_EQ(ff::det::pow(2.0, 10.0), 1024.0);
  EXPECT_EQ(ff::det::pow(9.0, 0.5), 3.0);
  EXPECT_EQ(ff::det::pow(-2.0, 3.0), -8.0);
  EXPECT_EQ(ff::det::pow(0.1, 1.0), 0.1);
}

struct CommittedValue {
  const char* function;
  double x, y, result;
};

const CommittedValue kCommitted[] = {
    {"sin", 0x1p-1, 0.0, 0x1.eaee8744b05fp-2},
    {"cos", 0x1p-1, 0.0, 0x1.c1528065b7d5p-1},
    {"atan", 0x1p-1, 0.0, 0x1.dac670561bb4fp-2},
    {"atan2", 0x1p-1, -0x1.9999999999998p-5, 0x1.aba397c7259ddp+0},
    {"exp", 0x1.999999999999ap-6, 0.0, 0x1.067b0d3ebf291p+0},
    {"log", 0x1p-1, 0.0, -0x1.62e42fefa39efp-1},
    {"pow", 0x1p-1, -0x1.5eb851eb851ecp+0, 0x1.4ad7a2967b268p+1},
    {"sin", 0x1p+0, 0.0, 0x1.aed548f090ceep-1},
    {"cos", 0x1p+0, 0.0, 0x1.14a280fb5068cp-1},
    {"atan", 0x1p+0, 0.0, 0x1.921fb54442d18p-1},
    {"atan2", 0x1p+0, -0x1.9999999999999p-3, 0x1.c4a83936311dap+0},
    {"exp", 0x1.999999999999ap-5, 0.0, 0x1.0d201a422a433p+0},
    {"log", 0x1p+0, 0.0, 0x0p+0},
    {"pow", 0x1p+0, -0x1.5eb851eb851ecp+0, 0x1p+0},
    {"sin", 0x1.4p+1, 0.0, 0x1.326af0dcfcab1p-1},
    {"cos", 0x1.4p+1, 0.0, -0x1.9a2f7ef858b7dp-1},
    {"atan", 0x1.4p+1, 0.0, 0x1.30b6d796a4da8p+0},
    {"atan2", 0x1.4p+1, -0x1.4cccccccccccdp-1, 0x1.d33df920e4f0dp+0},
    {"exp", 0x1p-3, 0.0, 0x1.2216045b6f5cdp+0},
    {"log", 0x1.4p+1, 0.0, 0x1.d5240f0e0e078p-1},
    {"pow", 0x1.4p+1, -0x1.5eb851eb851ecp+0, 0x1.23d323cfd6645p-2},
    {"sin", -0x1.8p+1, 0.0, -0x1.210386db6d55bp-3},
    {"cos", -0x1.8p+1, 0.0, -0x1.fae04be85e5d2p-1},
    {"atan", -0x1.8p+1, 0.0, -0x1.3fc176b7a856p+0},
    {"atan2", -0x1.8p+1, 0x1.fffffffffffffp-1, -0x1.3fc176b7a856p+0},
    {"exp", -0x1.3333333333333p-3, 0.0, 0x1.b8aeb7444dcep-1},
    {"sin", 0x1.4p+3, 0.0, -0x1.1689ef5f34f52p-1},
    {"cos", 0x1.4p+3, 0.0, -0x1.ad9ac890c6b1fp-1},
    {"atan", 0x1.4p+3, 0.0, 0x1.789bd2c160054p+0},
    {"atan2", 0x1.4p+3, -0x1.7333333333333p+1, 0x1.da61bb00b98b8p+0},
    {"exp", 0x1p-1, 0.0, 0x1.a61298e1e069cp+0},
    {"log", 0x1.4p+3, 0.0, 0x1.26bb1bbb55516p+1},
    {"pow", 0x1.4p+3, -0x1.5eb851eb851ecp+0, 0x1.5d743587ab039p-5},
    {"sin", 0x1.edd2f1a9fbe77p+6, 0.0, -0x1.9b9dadc41aeb6p-1},
    {"cos", 0x1.edd2f1a9fbe77p+6, 0.0, -0x1.307e5980a1558p-1},
    {"atan", 0x1.edd2f1a9fbe77p+6, 0.0, 0x1.900cdfeb560b4p+0},
    {"atan2", 0x1.edd2f1a9fbe77p+6, -0x1.277e90ff97247p+5, 0x1.dc8be888403bdp+0},
    {"exp", 0x1.8b0f27bb2fec6p+2, 0.0, 0x1.df86e32499612p+8},
    {"log", 0x1.edd2f1a9fbe77p+6, 0.0, 0x1.343774f3e2362p+2},
    {"pow", 0x1.edd2f1a9fbe77p+6, -0x1.5eb851eb851ecp+0, 0x1.656946ff31b67p-10},
    {"sin", -0x1.e46p+12, 0.0, -0x1.377aaee88dd16p-2},
    {"cos", -0x1.e46p+12, 0.0, -0x1.e7bd245a7af48p-1},
    {"atan", -0x1.e46p+12, 0.0, -0x1.92174076ef817p+0},
    {"atan2", -0x1.e46p+12, 0x1.22a3333333333p+11, -0x1.47820510e78bep+0},
    {"exp", -0x1.838p+8, 0.0, 0x1.f081ea825eb44p-560},
    {"sin", 0x1.2016p+19, 0.0, 0x1.00acd77b3b285p-1},
    {"cos", 0x1.2016p+19, 0.0, -0x1.bb03b7453116bp-1},
    {"atan", 0x1.2016p+19, 0.0, 0x1.921f98d4a7c9dp+0},
    {"atan2", 0x1.2016p+19, -0x1.59b3f33333333p+17, 0x1.dcbc9c40e2fdfp+0},
    {"log", 0x1.2016p+19, 0.0, 0x1.a9364b898e9d2p+3},
    {"pow", 0x1.2016p+19, -0x1.5eb851eb851ecp+0, 0x1.aa8ffacd1330cp-27},
    {"sin", 0x1.4f8b588e368f1p-17, 0.0, 0x1.4f8b588e1e8a2p-17},
    {"cos", 0x1.4f8b588e368f1p-17, 0.0, 0x1.ffffffff920c8p-1},
    {"atan", 0x1.4f8b588e368f1p-17, 0.0, 0x1.4f8b588e06854p-17},
    {"atan2", 0x1.4f8b588e368f1p-17, 0x1.9996744b2b778p-4, 0x1.a3716742dfbb4p-14},
    {"exp", 0x1.0c6f7a0b5ed8ep-21, 0.0, 0x1.000008637bf39p+0},
    {"log", 0x1.4f8b588e368f1p-17, 0.0, -0x1.7069e2aa2aa5bp+3},
    {"pow", 0x1.4f8b588e368f1p-17, -0x1.5eb851eb851ecp+0, 0x1.b018876017f4ep+22},
    {"sin", 0x1.921fb54442d18p-1, 0.0, 0x1.6a09e667f3bccp-1},
    {"cos", 0x1.921fb54442d18p-1, 0.0, 0x1.6a09e667f3bcdp-1},
    {"atan", 0x1.921fb54442d18p-1, 0.0, 0x1.54e04c05d06ap-1},
    {"atan2", 0x1.921fb54442d18p-1, -0x1.15bfa651e9c83p-3, 0x1.bde5b37305d06p+0},
    {"exp", 0x1.41b2f769cf0ep-5, 0.0, 0x1.0a40cb07df415p+0},
    {"log", 0x1.921fb54442d18p-1, 0.0, -0x1.eeb95b094c193p-3},
    {"pow", 0x1.921fb54442d18p-1, -0x1.5eb851eb851ecp+0, 0x1.646c853e02e7ap+0},
    {"sin", 0x1.921fb54442d18p+0, 0.0, 0x1p+0},
    {"cos", 0x1.921fb54442d18p+0, 0.0, 0x1.1a62633145c07p-54},
    {"atan", 0x1.921fb54442d18p+0, 0.0, 0x1.00fe987ed02ffp+0},
    {"atan2", 0x1.921fb54442d18p+0, -0x1.7c260cb8502eap-2, 0x1.cd894680b0f28p+0},
    {"exp", 0x1.41b2f769cf0ep-4, 0.0, 0x1.14eab65280e8dp+0},
    {"log", 0x1.921fb54442d18p+0, 0.0, 0x1.ce6bb25aa1315p-2},
    {"pow", 0x1.921fb54442d18p+0, -0x1.5eb851eb851ecp+0, 0x1.13cb69b1f6751p-1},
    {"sin", 0x1.921fb54442d18p+1, 0.0, 0x1.1a62633145c07p-53},
    {"cos", 0x1.921fb54442d18p+1, 0.0, -0x1p+0},
    {"atan", 0x1.921fb54442d18p+1, 0.0, 0x1.433b8a322ddd3p+0},
    {"atan2", 0x1.921fb54442d18p+1, -0x1.af593feb8361dp-1, 0x1.d5326edc07c06p+0},
    {"exp", 0x1.41b2f769cf0ep-3, 0.0, 0x1.2b8af053b6a31p+0},
    {"log", 0x1.921fb54442d18p+1, 0.0, 0x1.250d048e7a1bdp+0},
    {"pow", 0x1.921fb54442d18p+1, -0x1.5eb851eb851ecp+0, 0x1.aacf5ec47097fp-3},
};

double evaluate(const CommittedValue& v) {
  const std::string f = v.function;
  if (f == "sin") return ff::det::sin(v.x);
  if (f == "cos") return ff::det::cos(v.x);
  if (f == "atan") return ff::det::atan(v.x);
  if (f == "atan2") return ff::det::atan2(v.x, v.y);
  if (f == "exp") return ff::det::exp(v.x);
  if (f == "log") return ff::det::log(v.x);
  return ff::det::pow(v.x, v.y);
}

// The number of committed values whose bits differ from a fresh evaluation.
std::size_t changed_bits(const std::vector<CommittedValue>& values) {
  std::size_t changed = 0;
  for (const auto& v : values) {
    if (ulp_distance(evaluate(v), v.result) != 0) {
      std::printf("%s(%a, %a) = %a, committed %a\n", v.function, v.x, v.y, evaluate(v), v.result);
      ++changed;
    }
  }
  return changed;
}

TEST(DetMath, CommittedBitsHold) { EXPECT_EQ(changed_bits({std::begin(kCommitted), std::end(kCommitted)}), 0u); }

// Designed to fail: one committed value moved by one ulp must be seen.
TEST(DetMath, OneUlpChangeIsSeen) {
  std::vector<CommittedValue> values(std::begin(kCommitted), std::end(kCommitted));
  values[7].result = std::nextafter(values[7].result, 10.0);
  EXPECT_EQ(changed_bits(values), 1u);
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || ulp_distance(a, b) == 0; }

// C99 Annex F (F.9.1.4, F.9.4.4, F.9.1.3, F.9.3.1, F.9.3.7), signs of zeros included.
TEST(DetMath, SpecialValues) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double pi = 3.141592653589793, half_pi = 1.5707963267948966;
  for (double x : {0.0, -0.0, 1e-300, -4.9e-324}) {
    EXPECT_TRUE(same(ff::det::sin(x), x)) << x;
    EXPECT_TRUE(same(ff::det::atan(x), x)) << x;
    EXPECT_EQ(ff::det::cos(x), 1.0) << x;
  }
  for (double x : {inf, -inf, nan}) {
    EXPECT_TRUE(std::isnan(ff::det::sin(x)));
    EXPECT_TRUE(std::isnan(ff::det::cos(x)));
  }
  EXPECT_EQ(ff::det::atan(inf), half_pi);
  EXPECT_EQ(ff::det::atan(-inf), -half_pi);
  const double atan2_cases[][3] = {{0.0, 0.0, 0.0},
                                   {-0.0, 0.0, -0.0},
                                   {0.0, -0.0, pi},
                                   {-0.0, -0.0, -pi},
                                   {0.0, -1.0, pi},
                                   {-0.0, -1.0, -pi},
                                   {0.0, 1.0, 0.0},
                                   {-0.0, 1.0, -0.0},
                                   {1.0, 0.0, half_pi},
                                   {-1.0, -0.0, -half_pi},
                                   {1.0, -inf, pi},
                                   {-1.0, -inf, -pi},
                                   {1.0, inf, 0.0},
                                   {-1.0, inf, -0.0},
                                   {inf, 3.0, half_pi},
                                   {inf, inf, pi / 4.0},
                                   {-inf, -inf, -3.0 * pi / 4.0},
                                   {inf, -inf, 2.356194490192345}};
  for (const auto& c : atan2_cases)
    EXPECT_TRUE(same(ff::det::atan2(c[0], c[1]), c[2])) << "atan2(" << c[0] << ", " << c[1] << ")";
  EXPECT_TRUE(std::isnan(ff::det::atan2(nan, 1.0)));
  EXPECT_EQ(ff::det::exp(-inf), 0.0);
  EXPECT_EQ(ff::det::exp(inf), inf);
  EXPECT_EQ(ff::det::exp(710.0), inf);
  EXPECT_EQ(ff::det::exp(-746.0), 0.0);
  EXPECT_EQ(ff::det::exp(0.0), 1.0);
  EXPECT_EQ(ff::det::exp(-745.0), std::exp(-745.0));  // a subnormal result
  EXPECT_TRUE(std::isnan(ff::det::exp(nan)));
  EXPECT_EQ(ff::det::log(0.0), -inf);
  EXPECT_EQ(ff::det::log(-0.0), -inf);
  EXPECT_TRUE(std::isnan(ff::det::log(-1.0)));
  EXPECT_EQ(ff::det::log(inf), inf);
  EXPECT_TRUE(same(ff::det::log(1.0), 0.0));
  EXPECT_EQ(ff::det::log(4.9e-324), std::log(4.9e-324));
  // pow: every case of F.9.4.4.
  EXPECT_EQ(ff::det::pow(nan, 0.0), 1.0);
  EXPECT_EQ(ff::det::pow(1.0, nan), 1.0);
  EXPECT_TRUE(std::isnan(ff::det::pow(nan, 1.0)));
  EXPECT_TRUE(std::isnan(ff::det::pow(2.0, nan)));
  EXPECT_EQ(ff::det::pow(0.0, -3.0), inf);
  EXPECT_EQ(ff::det::pow(-0.0, -3.0), -inf);
  EXPECT_EQ(ff::det::pow(-0.0, -2.0), inf);
  EXPECT_EQ(ff::det::pow(-0.0, -0.5), inf);
  EXPECT_TRUE(same(ff::det::pow(-0.0, 3.0), -0.0));
  EXPECT_TRUE(same(ff::det::pow(-0.0, 2.0), 0.0));
  EXPECT_TRUE(same(ff::det::pow(-0.0, 0.5), 0.0));
  EXPECT_EQ(ff::det::pow(-1.0, inf), 1.0);
  EXPECT_EQ(ff::det::pow(-1.0, -inf), 1.0);
  EXPECT_EQ(ff::det::pow(0.5, -inf), inf);
  EXPECT_EQ(ff::det::pow(2.0, -inf), 0.0);
  EXPECT_EQ(ff::det::pow(0.5, inf), 0.0);
  EXPECT_EQ(ff::det::pow(-2.0, inf), inf);
  EXPECT_TRUE(same(ff::det::pow(-inf, -3.0), -0.0));
  EXPECT_TRUE(same(ff::det::pow(-inf, -2.0), 0.0));
  EXPECT_EQ(ff::det::pow(-inf, 3.0), -inf);
  EXPECT_EQ(ff::det::pow(-inf, 2.5), inf);
  EXPECT_TRUE(same(ff::det::pow(inf, -1.0), 0.0));
  EXPECT_EQ(ff::det::pow(inf, 0.1), inf);
  EXPECT_TRUE(std::isnan(ff::det::pow(-2.0, 0.5)));
  EXPECT_EQ(ff::det::pow(-2.0, 1e300), inf);  // |y| >= 2^53: an even integer
  EXPECT_EQ(ff::det::pow(10.0, 400.0), inf);
  EXPECT_EQ(ff::det::pow(10.0, -400.0), 0.0);
  EXPECT_TRUE(same(ff::det::pow(-10.0, -401.0), -0.0));
}

}  // namespace

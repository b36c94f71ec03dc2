// det_math.hpp: elementary functions from IEEE additions, multiplications and divisions alone.
// Double-double helpers after Dekker (1971) and Knuth (TAOCP vol. 2, 4.2.2); the series are the
// Taylor series of each function on a reduced interval, evaluated with their leading terms in
// double-double so that only the last rounding is large.
#include "sim/det_math.hpp"

#include <array>
#include <cmath>  // floor, fmod, frexp, ldexp, copysign, signbit: exact operations
#include <limits>

namespace ff::det {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A value hi + lo with |lo| <= ulp(hi) / 2.
struct DD {
  double hi, lo;
};

// s + e = a + b exactly (Knuth's two-sum, any magnitudes).
constexpr DD two_sum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

// s + e = a + b exactly when |a| >= |b| or a = 0 (Dekker's fast two-sum).
constexpr DD fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

// p + e = a * b exactly (Dekker's product with Veltkamp's 27-bit split; |a|, |b| < 2^995).
constexpr DD two_prod(double a, double b) {
  constexpr double kSplitter = 134217729.0;  // 2^27 + 1
  const double ca = kSplitter * a, cb = kSplitter * b;
  const double ah = ca - (ca - a), al = a - ah;
  const double bh = cb - (cb - b), bl = b - bh;
  const double p = a * b;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

constexpr DD neg(DD a) { return {-a.hi, -a.lo}; }

constexpr DD add(DD a, DD b) {
  DD s = two_sum(a.hi, b.hi);
  const DD t = two_sum(a.lo, b.lo);
  s = fast_two_sum(s.hi, s.lo + t.hi);
  return fast_two_sum(s.hi, s.lo + t.lo);
}

constexpr DD add(DD a, double b) {
  const DD s = two_sum(a.hi, b);
  return fast_two_sum(s.hi, s.lo + a.lo);
}

constexpr DD mul(DD a, DD b) {
  const DD p = two_prod(a.hi, b.hi);
  return fast_two_sum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
}

constexpr DD mul(DD a, double b) {
  const DD p = two_prod(a.hi, b);
  return fast_two_sum(p.hi, p.lo + a.lo * b);
}

constexpr DD div(DD a, DD b) {
  const double q1 = a.hi / b.hi;
  const DD r = add(a, neg(mul(b, q1)));
  return fast_two_sum(q1, r.hi / b.hi);
}

// 1/n to double-double accuracy.
constexpr DD reciprocal(double n) {
  const double hi = 1.0 / n;
  const DD p = two_prod(hi, n);
  return {hi, ((1.0 - p.hi) - p.lo) / n};
}

// Constants: the double-double values of the exact numbers, and splittings whose leading parts
// have few significant bits so that small integer multiples of them are exact (computed with
// 400-bit arithmetic; C99 hexadecimal literals give the bits exactly).
constexpr DD kPi = {0x1.921fb54442d18p+1, 0x1.1a62633145c07p-53};
constexpr DD kHalfPi = {0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54};
constexpr DD kQuarterPi = {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55};
constexpr DD kThreeQuarterPi = {0x1.2d97c7f3321d2p+1, 0x1.a79394c9e8a0ap-54};
constexpr DD kLn2 = {0x1.62e42fefa39efp-1, 0x1.abc9e3b39803fp-56};
// ln 2 = kLn2Part1 + kLn2Part2 + kLn2Part3 to 2^-140; the first two have 42 bits (k * part
// exact for |k| < 2^11, every exponent of a finite double).
constexpr double kLn2Part1 = 0x1.62e42fefa3800p-1;
constexpr double kLn2Part2 = 0x1.ef35793c76000p-45;
constexpr double kLn2Part3 = 0x1.cc01f97b57a08p-87;
constexpr double kInvLn2 = 0x1.71547652b82fep+0;
// pi/2 = sum of four parts to 2^-160; the first three have 33 bits.
constexpr double kHalfPiParts[4] = {0x1.921fb54400000p+0, 0x1.0b4611a600000p-34, 0x1.3198a2e000000p-69,
                                    0x1.b839a252049c1p-104};
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
// atan(i / 8), i = 0..8.
constexpr DD kAtanEighths[9] = {{0.0, 0.0},
                                {0x1.fd5ba9aac2f6ep-4, -0x1.cd37686760c17p-59},
                                {0x1.f5b75f92c80ddp-3, 0x1.8ab6e3cf7afbdp-57},
                                {0x1.6f61941e4def1p-2, -0x1.c63aae6f6e918p-56},
                                {0x1.dac670561bb4fp-2, 0x1.a2b7f222f65e2p-56},
                                {0x1.1e00babdefeb4p-1, -0x1.928df287a668fp-58},
                                {0x1.4978fa3269ee1p-1, 0x1.2419a87f2a458p-56},
                                {0x1.700a7c5784634p-1, -0x1.8c34d25aadef6p-56},
                                {0x1.921fb54442d18p-1, 0x1.1a62633145c07p-55}};

constexpr double round_dd(DD a) { return a.hi + a.lo; }

// Products n * part for |n| up to 2^1024: two_prod with n scaled into its safe range.
DD exact_product(double n, double part) {
  if (std::fabs(n) < 0x1p900) return two_prod(n, part);
  const DD p = two_prod(std::ldexp(n, -600), part);
  return {std::ldexp(p.hi, 600), std::ldexp(p.lo, 600)};
}

// x = n pi/2 + r; returns r (|r| <= pi/4 + tiny) and n mod 4. Exact products and double-double
// sums: the absolute error is about |x| 2^-152 (the accuracy of the four parts), far below an
// ulp of r for |x| < 2^20 pi/2 even at the worst cancellations of doubles.
DD reduce_half_pi(double x, int& quadrant) {
  const double n = std::floor(x * kTwoOverPi + 0.5);
  DD r = {x, 0.0};
  if (std::fabs(n) < 0x1p20) {
    // n times a 33-bit part is exact in double: no two-product needed.
    r = two_sum(x, -n * kHalfPiParts[0]);
    r = add(r, -n * kHalfPiParts[1]);
    r = add(r, -n * kHalfPiParts[2]);
    r = add(r, -n * kHalfPiParts[3]);
  } else {
    for (double part : kHalfPiParts) r = add(r, neg(exact_product(n, part)));
  }
  quadrant = static_cast<int>(n - 4.0 * std::floor(0.25 * n));
  return r;
}

// 1/n! for n = 0..23 (factorials exact in double up to 22!).
constexpr std::array<double, 24> kInverseFactorial = [] {
  std::array<double, 24> c{};
  double factorial = 1.0;
  for (int n = 0; n < 24; ++n) {
    if (n > 0) factorial *= n;
    c[n] = 1.0 / factorial;
  }
  return c;
}();

// Horner in z of sum over k = first..last of (-1)^k z^(k-first) / (2k + offset)!.
constexpr double alternating_factorial_series(double z, int first, int last, int offset) {
  double sum = 0.0;
  for (int k = last; k >= first; --k) sum = sum * z + ((k % 2 == 0) ? 1.0 : -1.0) * kInverseFactorial[2 * k + offset];
  return sum;
}

constexpr DD kSixth = reciprocal(6.0);
constexpr DD kTwentyFourth = reciprocal(24.0);
constexpr DD kTwoThirds = {2.0 * reciprocal(3.0).hi, 2.0 * reciprocal(3.0).lo};
constexpr DD kTwoFifths = {2.0 * reciprocal(5.0).hi, 2.0 * reciprocal(5.0).lo};

// sin(r) for |r| <= pi/4 + tiny: r - r^3/6 in double-double, the rest of the Taylor series
// (to r^21/21!, truncation < 2^-75) in double.
DD sin_kernel(DD r) {
  const DD z = mul(r, r);
  const double tail = alternating_factorial_series(z.hi, 2, 10, 1);  // 1/5! - z/7! + ... + z^8/21!
  const double x5 = z.hi * z.hi * r.hi;
  return add(add(r, neg(mul(mul(z, r), kSixth))), x5 * tail);
}

// cos(r) for |r| <= pi/4 + tiny: 1 - r^2/2 + r^4/24 in double-double, the rest (to r^20/20!)
// in double.
DD cos_kernel(DD r) {
  const DD z = mul(r, r);
  const double tail = alternating_factorial_series(z.hi, 3, 10, 0);  // -1/6! + z/8! - ... + z^7/20!
  const double z3 = z.hi * z.hi * z.hi;
  return add(add(add(DD{1.0, 0.0}, DD{-0.5 * z.hi, -0.5 * z.lo}), mul(mul(z, z), kTwentyFourth)), z3 * tail);
}

// atan(a) for 0 <= a <= 1 (double-double): atan(c) + atan(t), c = i/8 nearest to a,
// t = (a - c) / (1 + c a), |t| <= 1/16; t - t^3/3 + ... to t^17/17 (truncation < 2^-70).
DD atan_unit(DD a) {
  const double i = std::floor(8.0 * a.hi + 0.5);
  const double c = 0.125 * i;
  const DD t = div(add(a, -c), add(mul(a, c), 1.0));
  const double z = t.hi * t.hi;
  double tail = 0.0;
  for (int k = 8; k >= 1; --k) tail = tail * z + ((k % 2 == 0) ? 1.0 : -1.0) / (2.0 * k + 1.0);
  return add(add(kAtanEighths[static_cast<int>(i)], t), t.hi * z * tail);
}

// e^(x.hi + x.lo), rounded once (to within 2^-60 relative before the rounding).
double exp_dd(DD x) {
  if (x.hi > 710.0) return kInf;
  if (x.hi < -746.0) return 0.0;
  const double k = std::floor(x.hi * kInvLn2 + 0.5);
  DD r = two_sum(x.hi, -k * kLn2Part1);
  r = add(r, -k * kLn2Part2);
  r = add(r, x.lo - k * kLn2Part3);
  // e^r = 1 + r (1 + r (1/2 + r (1/6 + r (1/24 + r T)))), T = 1/120 + r/720 + ... + r^12/17!.
  double tail = 0.0;
  for (int n = 17; n >= 5; --n) tail = tail * r.hi + kInverseFactorial[n];
  DD e = add(mul(r, tail), kTwentyFourth);
  e = add(mul(e, r), kSixth);
  e = add(mul(e, r), 0.5);
  e = add(mul(e, r), 1.0);
  e = add(mul(e, r), 1.0);
  return std::ldexp(round_dd(e), static_cast<int>(k));
}

// log(x) for finite x > 0 as a double-double (relative error about 2^-70): x = 2^k m,
// m in [sqrt(1/2), sqrt(2)), log m = 2 atanh(s), s = (m - 1) / (m + 1), |s| <= 0.172.
DD log_dd(double x) {
  int k = 0;
  double m = std::frexp(x, &k);
  if (m < 0x1.6a09e667f3bcdp-1) {  // sqrt(1/2)
    m *= 2.0;
    --k;
  }
  const double f = m - 1.0;  // exact (Sterbenz)
  const DD s = div(DD{f, 0.0}, two_sum(2.0, f));
  const DD z = mul(s, s);
  // 2 atanh s = 2s + s z P(z), P = 2/3 + z (2/5 + z Q(z)), Q = 2/7 + 2z/9 + ... + 2z^11/29.
  double q = 0.0;
  for (int j = 11; j >= 0; --j) q = q * z.hi + 2.0 / (2.0 * j + 7.0);
  DD p = add(mul(z, q), kTwoFifths);
  p = add(mul(p, z), kTwoThirds);
  const DD log_m = add(DD{2.0 * s.hi, 2.0 * s.lo}, mul(mul(s, z), p));
  return add(mul(kLn2, static_cast<double>(k)), log_m);
}

bool is_odd_integer(double y) { return std::fabs(y) < 0x1p53 && std::floor(y) == y && std::fmod(y, 2.0) != 0.0; }

}  // namespace

double sin(double x) {
  if (!std::isfinite(x)) return kNaN;
  if (std::fabs(x) < 0x1p-27) return x;  // sin x = x (1 - x^2/6): the correction is below half an ulp
  int quadrant = 0;
  const DD r = reduce_half_pi(x, quadrant);
  switch (quadrant) {
    case 0: return round_dd(sin_kernel(r));
    case 1: return round_dd(cos_kernel(r));
    case 2: return -round_dd(sin_kernel(r));
    default: return -round_dd(cos_kernel(r));
  }
}

double cos(double x) {
  if (!std::isfinite(x)) return kNaN;
  if (std::fabs(x) < 0x1p-27) return 1.0;
  int quadrant = 0;
  const DD r = reduce_half_pi(x, quadrant);
  switch (quadrant) {
    case 0: return round_dd(cos_kernel(r));
    case 1: return -round_dd(sin_kernel(r));
    case 2: return -round_dd(cos_kernel(r));
    default: return round_dd(sin_kernel(r));
  }
}

void sincos(double x, double& sin_x, double& cos_x) {
  if (!std::isfinite(x)) {
    sin_x = cos_x = kNaN;
    return;
  }
  if (std::fabs(x) < 0x1p-27) {
    sin_x = x;
    cos_x = 1.0;
    return;
  }
  int quadrant = 0;
  const DD r = reduce_half_pi(x, quadrant);
  const double s = round_dd(sin_kernel(r)), c = round_dd(cos_kernel(r));
  switch (quadrant) {
    case 0: sin_x = s, cos_x = c; break;
    case 1: sin_x = c, cos_x = -s; break;
    case 2: sin_x = -s, cos_x = -c; break;
    default: sin_x = -c, cos_x = s; break;
  }
}

double atan(double x) {
  if (std::isnan(x)) return x;
  const double a = std::fabs(x);
  if (a < 0x1p-27) return x;                                   // atan x = x (1 - x^2/3): below half an ulp
  if (a > 0x1p60) return std::copysign(round_dd(kHalfPi), x);  // pi/2 - 1/x: 1/x below half an ulp
  const DD value = a <= 1.0 ? atan_unit(DD{a, 0.0}) : add(kHalfPi, neg(atan_unit(div(DD{1.0, 0.0}, DD{a, 0.0}))));
  return std::copysign(round_dd(value), x);
}

double atan2(double y, double x) {
  if (std::isnan(x) || std::isnan(y)) return kNaN;
  if (y == 0.0) return std::signbit(x) ? std::copysign(round_dd(kPi), y) : y;
  if (std::isinf(x)) {
    if (std::isinf(y)) return std::copysign(round_dd(x > 0.0 ? kQuarterPi : kThreeQuarterPi), y);
    return x > 0.0 ? std::copysign(0.0, y) : std::copysign(round_dd(kPi), y);
  }
  if (std::isinf(y) || x == 0.0) return std::copysign(round_dd(kHalfPi), y);
  int ex = 0, ey = 0;
  std::frexp(x, &ex);
  std::frexp(y, &ey);
  DD angle;  // atan(|y / x|)
  if (ey - ex > 60) {
    angle = kHalfPi;  // minus |x / y| < 2^-59: below half an ulp of pi/2 (and of pi - pi/2)
  } else if (ey - ex < -60) {
    const double q = std::fabs(y / x);  // atan q = q (1 - q^2/3): q alone, correctly rounded
    if (x > 0.0) return std::copysign(q, y);
    angle = DD{q, 0.0};
  } else {
    // Both scaled by 2^-ex (exact): the quotient in double-double without overflow.
    const DD q = div(DD{std::ldexp(std::fabs(y), -ex), 0.0}, DD{std::ldexp(std::fabs(x), -ex), 0.0});
    angle = q.hi <= 1.0 ? atan_unit(q) : add(kHalfPi, neg(atan_unit(div(DD{1.0, 0.0}, q))));
  }
  if (x < 0.0) angle = add(kPi, neg(angle));
  return std::copysign(round_dd(angle), y);
}

double exp(double x) {
  if (std::isnan(x)) return x;
  return exp_dd(DD{x, 0.0});
}

double log(double x) {
  if (std::isnan(x) || x < 0.0) return kNaN;
  if (x == 0.0) return -kInf;
  if (std::isinf(x)) return x;
  return round_dd(log_dd(x));
}

double pow(double x, double y) {
  if (y == 0.0 || x == 1.0) return 1.0;
  if (std::isnan(x) || std::isnan(y)) return kNaN;
  if (std::isinf(y)) {
    const double a = std::fabs(x);
    if (a == 1.0) return 1.0;
    return (a < 1.0) == (y > 0.0) ? 0.0 : kInf;
  }
  const bool odd = is_odd_integer(y);
  if (x == 0.0) {
    if (y < 0.0) return odd ? std::copysign(kInf, x) : kInf;
    return odd ? x : 0.0;
  }
  if (std::isinf(x)) {
    const double magnitude = y < 0.0 ? 0.0 : kInf;
    return x < 0.0 && odd ? -magnitude : magnitude;
  }
  double sign = 1.0;
  if (x < 0.0) {
    if (std::floor(y) != y) return kNaN;
    sign = odd ? -1.0 : 1.0;
    x = -x;
  }
  const DD l = log_dd(x);
  const double estimate = l.hi * y;
  if (estimate > 710.0) return sign * kInf;
  if (estimate < -746.0) return sign * 0.0;
  return sign * exp_dd(mul(l, y));
}

double acos(double x) {
  if (!(x >= -1.0 && x <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return atan2(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

double log1p(double x) {
  const double u = 1.0 + x;
  if (u == 1.0) return x;  // |x| below half an ulp of 1: log1p(x) = x to double precision
  if (!(u > 0.0) || u == std::numeric_limits<double>::infinity()) return log(u);
  return log(u) * (x / (u - 1.0));
}

double expm1(double x) {
  const double u = exp(x);
  if (u == 1.0) return x;
  const double um1 = u - 1.0;
  if (um1 == -1.0 || u == std::numeric_limits<double>::infinity()) return um1;
  return um1 * (x / log(u));
}

}  // namespace ff::det

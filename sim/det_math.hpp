#pragma once
// Elementary functions whose bits depend only on their arguments, for the simulation's arithmetic.
//
// Why: glibc's libm picks implementations at run time by CPU feature (FMA, AVX2 variants of sin,
// cos, atan2, exp, log, pow on x86-64), and those agree with each other in nearly all cases but
// not to the bit, so the same build on two x86-64 CPUs could integrate two different trajectories.
// These functions use only IEEE double additions, multiplications, divisions and square roots
// (correctly rounded everywhere, never fused: the project builds with -ffp-contract=off), plus
// exact operations (ldexp, frexp, floor), in a fixed order: the same inputs give the same bits on
// every IEEE-754 machine and with every compiler that honours the flags.
//
// How: double-double arithmetic (a value as an unevaluated sum hi + lo, about 106 bits) for the
// argument reductions and the leading terms of each series, so that the only large error is the
// final rounding to double.
//
// Accuracy (tests/sim/test_det_math.cpp, against the x87 long double functions over millions of
// arguments, and against glibc's double functions): every function below is within 1 ulp of the
// exact result, and in the measured worst case within 0.51 ulp (nearly always the correctly
// rounded double). sin, cos and sincos keep this accuracy for |x| < 2^20 pi/2 (about 1.6e6 rad;
// the simulation's largest argument, the Earth rotation angle after the longest accepted run,
// 1e7 tu, is 5.9e5 rad); beyond it the reduction keeps an absolute error below about
// |x| 2^-150 (still far below 1 ulp of the result up to |x| ~ 2^40), but no ulp bound is stated.
//
// Special values follow C99 Annex F (sin(+-0) = +-0, sin(inf) = NaN, atan2's signed zeros and
// infinities, pow's 24 special cases, exp overflow to inf and underflow to 0, log(0) = -inf,
// log(x < 0) = NaN). errno and the floating-point exception flags are not set.
//
// Cost (bench/bench_det_math.cpp, docs/PERFORMANCE.md): 4.5x glibc's for sin and cos, 7x for
// atan, 20-25x for exp, log and pow (double-double work against glibc's tables); the simulation
// calls them once per step (Earth rotation), per piece (ephemerides) or per setup (Kepler).
namespace ff::det {

double sin(double x);
double cos(double x);
void sincos(double x, double& sin_x, double& cos_x);
double atan(double x);
// The angle of (x, y) in [-pi, pi], as std::atan2(y, x).
double atan2(double y, double x);
double exp(double x);
double log(double x);
double pow(double x, double y);

// acos, log1p and expm1 from the functions above (within a few ulp): acos as the angle of
// (x, sqrt((1 - x)(1 + x))), log1p and expm1 with the classic corrections that cancel the
// rounding of 1 + x and of exp(x) (Goldberg, "What every computer scientist should know about
// floating-point arithmetic", 1991, and Kahan's expm1 identity).
double acos(double x);
double log1p(double x);
double expm1(double x);

}  // namespace ff::det

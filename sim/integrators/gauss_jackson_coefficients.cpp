#include "sim/integrators/gauss_jackson_coefficients.hpp"

namespace ff::gauss_jackson {

namespace {

using Real = long double;            // 64-bit mantissa: the weights come out correctly rounded to double
constexpr int kTerms = kPoints + 2;  // G is needed up to z^10 for H up to z^8
using Series = std::array<Real, kTerms>;

Real binomial(int n, int k) {
  Real value = 1;
  for (int j = 1; j <= k; ++j) value = value * (n - k + j) / j;
  return value;
}

// [(1 - z)^p s(z)] truncated to z^0..z^8, for p >= -1.
std::array<Real, kPoints> shifted(const std::array<Real, kPoints>& s, int p) {
  std::array<Real, kPoints> factor{};  // (1 - z)^p
  for (int j = 0; j < kPoints; ++j) factor[j] = p >= 0 ? (j <= p ? ((j % 2) ? -1 : 1) * binomial(p, j) : 0) : 1;
  std::array<Real, kPoints> out{};
  for (int i = 0; i < kPoints; ++i)
    for (int j = 0; j + i < kPoints; ++j) out[i + j] += s[i] * factor[j];
  return out;
}

// Weights of f_{e-8+m} for sum_k c_k nabla^k f_e, nabla^k f_e = sum_i (-1)^i C(k, i) f_{e-i}.
std::array<double, kPoints> ordinates(const std::array<Real, kPoints>& c) {
  std::array<double, kPoints> w{};
  for (int i = 0; i < kPoints; ++i) {
    Real sum = 0;
    for (int k = i; k < kPoints; ++k) sum += c[k] * binomial(k, i);
    w[kPoints - 1 - i] = static_cast<double>((i % 2) ? -sum : sum);
  }
  return w;
}

Coefficients derive() {
  // -ln(1 - z) / z = sum z^k / (k + 1); its reciprocal is g(z) = z / -ln(1 - z).
  Series log_series{}, g{}, big_g{};
  for (int k = 0; k < kTerms; ++k) log_series[k] = Real(1) / (k + 1);
  g[0] = 1;
  for (int k = 1; k < kTerms; ++k) {
    Real sum = 0;
    for (int j = 1; j <= k; ++j) sum += log_series[j] * g[k - j];
    g[k] = -sum;
  }
  for (int k = 0; k < kTerms; ++k)
    for (int j = 0; j <= k; ++j) big_g[k] += g[j] * g[k - j];

  std::array<Real, kPoints> h{}, kk{};
  for (int m = 0; m < kPoints; ++m) {
    h[m] = big_g[m + 2];  // G = 1 - z + z^2 H(z)
    kk[m] = g[m + 1];     // g = 1 + z K(z)
  }
  Coefficients c;
  for (int m = 0; m < kPoints; ++m) {
    c.h_series[m] = static_cast<double>(h[m]);
    c.k_series[m] = static_cast<double>(kk[m]);
  }
  for (int p = -1; p < kPoints; ++p) c.position[p + 1] = ordinates(shifted(h, p));
  for (int p = 0; p < kPoints; ++p) c.velocity[p] = ordinates(shifted(kk, p));
  return c;
}

}  // namespace

const Coefficients& coefficients() {
  static const Coefficients table = derive();
  return table;
}

}  // namespace ff::gauss_jackson

#include "sim/gravity/spherical_harmonics.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "sim/det_math.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

constexpr std::size_t kGroup = 8;  // the widest lane kernel (AVX-512F)

void check_arguments(const GravityField& field, int degree, int order) {
  const auto fail = [](const std::string& message) { throw std::invalid_argument("spherical harmonics: " + message); };
  if (degree < 2) fail("degree " + std::to_string(degree) + " must be >= 2 (degrees 0 and 1 are not perturbations)");
  if (degree > field.max_degree)
    fail("degree " + std::to_string(degree) + " exceeds the field's max_degree " + std::to_string(field.max_degree));
  if (degree > SphericalHarmonicGravity::kMaxDegree)
    fail("degree " + std::to_string(degree) + " exceeds the supported maximum " +
         std::to_string(SphericalHarmonicGravity::kMaxDegree));
  if (order < 0 || order > degree)
    fail("order " + std::to_string(order) + " must be in 0..degree (" + std::to_string(degree) + ")");
  if (!(field.gm_m3_s2 > 0.0) || !(field.radius_m > 0.0)) fail("the field's GM and radius must be positive");
  if (field.c.size() < GravityField::size_for_degree(degree) || field.s.size() < GravityField::size_for_degree(degree))
    fail("the field holds fewer coefficients than its max_degree needs");
}

// Ratio of the recursion factors, as exact integer products converted once (they are below 2^53
// for every supported degree), then one division and one square root: within 1 ulp.
double sqrt_ratio(double numerator, double denominator) { return std::sqrt(numerator / denominator); }

}  // namespace

SphericalHarmonicGravity::SphericalHarmonicGravity(const GravityField& field, int degree, int order,
                                                   EarthRotation rotation)
    : model_name_(field.model_name),
      degree_(degree),
      order_(order),
      last_column_(std::min(order + 1, degree)),
      mu_(field.gm_m3_s2 * 1e-9 / units::gm_earth_km3_s2),
      radius_(field.radius_m * 1e-3 / units::earth_radius_km),
      rotation_(rotation) {
  check_arguments(field, degree, order);
  const int big_n = degree_;

  // Ā_00 = 1, Ā_11 = sqrt(3), Ā_jj = sqrt((2j + 1) / (2j)) Ā_{j-1,j-1}: the normalized P̄_jj / cos^j.
  diagonal_.resize(static_cast<std::size_t>(last_column_) + 1);
  diagonal_[0] = 1.0;
  for (int j = 1; j <= last_column_; ++j)
    diagonal_[static_cast<std::size_t>(j)] =
        diagonal_[static_cast<std::size_t>(j) - 1] * (j == 1 ? std::sqrt(3.0) : sqrt_ratio(2.0 * j + 1.0, 2.0 * j));

  const auto coefficient = [&](const std::vector<double>& table, int n, int m) {
    return (n >= 2 && m <= order_) ? table[GravityField::index(n, m)] : 0.0;
  };
  pairs_ = (last_column_ + 2) / 2;
  rows_.reserve(static_cast<std::size_t>(pairs_) *
                (static_cast<std::size_t>(big_n) + 2 - static_cast<std::size_t>(pairs_)));
  for (int p = 0; p < pairs_; ++p) {
    for (int n = 2 * p; n <= big_n; ++n) {
      PairRow row{};
      for (int slot = 0; slot < 2; ++slot) {
        const int j = 2 * p + slot;
        if (j > last_column_ || n < j) continue;
        if (n > j) {
          const double dn = n, dj = j;
          row.alpha[slot] = sqrt_ratio((2.0 * dn + 1.0) * (2.0 * dn - 1.0), (dn - dj) * (dn + dj));
          row.beta[slot] = (n == j + 1) ? 0.0
                                        : sqrt_ratio((2.0 * dn + 1.0) * (dn + dj - 1.0) * (dn - dj - 1.0),
                                                     (dn - dj) * (dn + dj) * (2.0 * dn - 3.0));
        }
        row.c[slot] = coefficient(field.c, n, j);
        row.s[slot] = coefficient(field.s, n, j);
        if (j >= 1) {
          // dĀ_nm/du = k_nm Ā_{n,m+1}, k_nm = sqrt((n - m)(n + m + 1) / (1 + delta_m0)), here m = j - 1.
          const double m = j - 1;
          const double k = sqrt_ratio((n - m) * (n + m + 1.0), m == 0 ? 2.0 : 1.0);
          row.kc[slot] = k * coefficient(field.c, n, j - 1);
          row.ks[slot] = k * coefficient(field.s, n, j - 1);
        }
      }
      rows_.push_back(row);
    }
  }
  // Order j's rows n = j..N, read from its pair's slot (rows of a pair start at n = 2p).
  order_start_.resize(static_cast<std::size_t>(last_column_) + 1);
  for (int j = 0; j <= last_column_; ++j) {
    order_start_[static_cast<std::size_t>(j)] = order_rows_.size();
    const int p = j / 2, slot = j % 2;
    const PairRow* pair = pair_rows(p);
    for (int n = j; n <= big_n; ++n) {
      const PairRow& row = pair[n - 2 * p];
      order_rows_.push_back({row.alpha[slot], row.beta[slot], row.c[slot], row.s[slot], row.kc[slot], row.ks[slot]});
    }
  }
  set_lanes(GravityLanes::automatic);
}

bool SphericalHarmonicGravity::lanes_supported(GravityLanes lanes) {
  switch (lanes) {
    case GravityLanes::automatic:
    case GravityLanes::scalar: return true;
    case GravityLanes::avx2: return gravity_lanes::supports_avx2();
    case GravityLanes::avx512: return gravity_lanes::supports_avx512() && gravity_lanes::supports_avx2();
  }
  return false;
}

void SphericalHarmonicGravity::set_lanes(GravityLanes lanes) {
  if (lanes == GravityLanes::automatic) {
    lanes_ = lanes_supported(GravityLanes::avx512) ? GravityLanes::avx512
             : lanes_supported(GravityLanes::avx2) ? GravityLanes::avx2
                                                   : GravityLanes::scalar;
    return;
  }
  if (!lanes_supported(lanes))
    throw std::invalid_argument("spherical harmonics: this processor lacks the requested SIMD lanes");
  lanes_ = lanes;
}

std::string SphericalHarmonicGravity::description() const {
  return (model_name_.empty() ? std::string("gravity field") : model_name_) + " spherical harmonics, degree " +
         std::to_string(degree_) + " order " + std::to_string(order_) +
         " (terms n >= 2; Pines recursion, exact to rounding: 5e-15 relative), Earth-fixed frame " +
         (rotation_.rotating() ? "rotating at n_E" : "frozen at the epoch angle");
}

namespace {

// Two doubles in one SIMD register: GCC/Clang vector extensions apply each operation lane by lane
// with IEEE semantics (bitwise the scalar result) and keep the values in registers. 16 bytes is
// the SIMD width every x86-64 (SSE2) and AArch64 (NEON) target has.
typedef double Pack2 __attribute__((vector_size(2 * sizeof(double))));

template <class V>
inline V load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// One order j in progress: the two latest recursion values rho^n Ā_nj, the six sums, and the
// weight n + j + 1 of the latest row. V is double (one order) or Pack2 (two orders, one per
// lane); lanes holding satellites instead would take the same code with broadcast coefficients.
template <class V>
struct Chain {
  V q1, q2, gc, gs, rc, rs, dc, ds, w;
};

// Row n = j: the diagonal value q = rho^j Ā_jj starts the sums.
template <class V>
[[gnu::always_inline]] inline void seed(Chain<V>& c, V cn, V sn, V kc, V ks, V q, V w) {
  c.w = w;
  c.q1 = q;
  c.q2 = q * 0.0;
  c.gc = cn * q;
  c.gs = sn * q;
  c.rc = w * c.gc;
  c.rs = w * c.gs;
  c.dc = kc * q;
  c.ds = ks * q;
}

// Row n > j: rho^n Ā_nj by the three-term recursion, added to the sums.
template <class V>
[[gnu::always_inline]] inline void step(Chain<V>& c, V alpha, V beta, V cn, V sn, V kc, V ks, double rho_u,
                                        double rho2) {
  const V q = (alpha * rho_u) * c.q1 - (beta * rho2) * c.q2;
  c.q2 = c.q1;
  c.q1 = q;
  c.w += 1.0;
  const V cq = cn * q, sq = sn * q;
  c.gc += cq;
  c.gs += sq;
  c.rc += c.w * cq;
  c.rs += c.w * sq;
  c.dc += kc * q;
  c.ds += ks * q;
}

// The totals over orders: potential, d/ds, d/dt, d/du and the radial sum (weights n + m + 1),
// with (s + i t)^j and (s + i t)^(j-1) of the next order to add.
struct Totals {
  double zr = 1.0, zi = 0.0, zr1 = 0.0, zi1 = 0.0;
  double v = 0.0, ds = 0.0, dt = 0.0, du = 0.0, radial = 0.0;
};

// Order j's sums into the totals (its dc, ds belong to order j - 1), then advances the powers.
[[gnu::always_inline]] inline void add_order(Totals& total, const Chain<double>& c, int j, double s, double t) {
  const double dj = j;
  total.v += total.zr * c.gc + total.zi * c.gs;
  total.radial += total.zr * c.rc + total.zi * c.rs;
  total.ds += dj * (total.zr1 * c.gc + total.zi1 * c.gs);
  total.dt += dj * (total.zr1 * c.gs - total.zi1 * c.gc);
  total.du += total.zr1 * c.dc + total.zi1 * c.ds;
  const double next_r = total.zr * s - total.zi * t;
  const double next_i = total.zr * t + total.zi * s;
  total.zr1 = total.zr;
  total.zi1 = total.zi;
  total.zr = next_r;
  total.zi = next_i;
}

}  // namespace

// Pair p = orders j, j + 1: rows j and j + 1 are scalar (order j + 1 starts at row j + 1), then
// both orders advance together in the two lanes of a Pack2 for rows j + 2..N. Two full pairs are
// run side by side when available (independent chains: the recursion's latency is hidden).
void SphericalHarmonicGravity::evaluate_one(const double* r_fixed, double* potential, double* gradient) const {
  const double x = r_fixed[0], y = r_fixed[1], z = r_fixed[2];
  const double inv_r = 1.0 / std::sqrt(x * x + y * y + z * z);
  const double s = x * inv_r, t = y * inv_r, u = z * inv_r;
  const double rho = radius_ * inv_r;
  const double rho_u = rho * u, rho2 = rho * rho;
  Totals total;
  double rho_j = 1.0;  // rho^j of the latest order seeded

  using Chain1 = Chain<double>;
  using Chain2 = Chain<Pack2>;
  const auto seed1 = [&](Chain1& c, const PairRow& row, int slot, int j) {  // row n = j of order j
    if (j > 0) rho_j *= rho;
    seed(c, row.c[slot], row.s[slot], row.kc[slot], row.ks[slot], diagonal_[static_cast<std::size_t>(j)] * rho_j,
         2.0 * j + 1.0);
  };
  const auto step1 = [&](Chain1& c, const PairRow& row) {
    step(c, row.alpha[0], row.beta[0], row.c[0], row.s[0], row.kc[0], row.ks[0], rho_u, rho2);
  };
  const auto step2 = [&](Chain2& c, const PairRow& row) {
    step(c, load<Pack2>(row.alpha), load<Pack2>(row.beta), load<Pack2>(row.c), load<Pack2>(row.s), load<Pack2>(row.kc),
         load<Pack2>(row.ks), rho_u, rho2);
  };
  // Rows j and j + 1 of the full pair (j, j + 1), after which its two orders are packed.
  const auto start_pair = [&](const PairRow*& row, int j) {
    Chain1 a, b;
    seed1(a, row[0], 0, j);
    step1(a, row[1]);
    seed1(b, row[1], 1, j + 1);
    row += 2;
    return Chain2{{a.q1, b.q1}, {a.q2, b.q2}, {a.gc, b.gc}, {a.gs, b.gs}, {a.rc, b.rc},
                  {a.rs, b.rs}, {a.dc, b.dc}, {a.ds, b.ds}, {a.w, b.w}};
  };
  const auto add_pair = [&](const Chain2& c, int j) {
    for (int slot = 0; slot < 2; ++slot) {
      const Chain1 one{c.q1[slot], c.q2[slot], c.gc[slot], c.gs[slot], c.rc[slot],
                       c.rs[slot], c.dc[slot], c.ds[slot], c.w[slot]};
      add_order(total, one, j + slot, s, t);
    }
  };

  int p = 0;
  for (; 2 * p + 3 <= last_column_; p += 2) {  // pairs p and p + 1, both full: orders j..j + 3
    const int j = 2 * p;
    const PairRow* row_a = pair_rows(p);
    const PairRow* row_b = pair_rows(p + 1);
    Chain2 a = start_pair(row_a, j);
    step2(a, *row_a++);
    step2(a, *row_a++);
    Chain2 b = start_pair(row_b, j + 2);
    for (int n = j + 4; n <= degree_; ++n) {
      step2(a, *row_a++);
      step2(b, *row_b++);
    }
    add_pair(a, j);
    add_pair(b, j + 2);
  }
  for (; p < pairs_; ++p) {  // at most one full pair and one single order are left
    const int j = 2 * p;
    const PairRow* row = pair_rows(p);
    if (j + 1 <= last_column_) {
      Chain2 a = start_pair(row, j);
      for (int n = j + 2; n <= degree_; ++n) step2(a, *row++);
      add_pair(a, j);
    } else {
      Chain1 a;
      seed1(a, *row++, 0, j);
      for (int n = j + 1; n <= degree_; ++n) step1(a, *row++);
      add_order(total, a, j, s, t);
    }
  }

  // grad = (mu / r^2) [(d/ds, d/dt, d/du) - e (radial + u d/du)], e = (s, t, u).
  const double mu_over_r = mu_ * inv_r;
  const double scale = mu_over_r * inv_r;
  const double radial = total.radial + u * total.du;
  *potential = mu_over_r * total.v;
  gradient[0] = scale * (total.ds - s * radial);
  gradient[1] = scale * (total.dt - t * radial);
  gradient[2] = scale * (total.du - u * radial);
}

void SphericalHarmonicGravity::evaluate_group(std::size_t count, double* x, double* y, double* z, double* potential,
                                              double* gx, double* gy, double* gz) const {
  // Measured per group (bench_gravity, BM_Ours_Batch): two satellites are cheapest in the
  // single-satellite layout with both satellites in one AVX2 register (evaluate_two_avx2), one
  // alone; three or four fill the 4-lane kernel best, more the 8-lane one. Every choice gives the
  // same bits.
  if (count == 2) {  // lanes_ is avx2 or avx512 here
    const double r0[3] = {x[0], y[0], z[0]}, r1[3] = {x[1], y[1], z[1]};
    double gradient[6];
    const gravity_lanes::PairTables tables{degree_, last_column_, pairs_, mu_, radius_, diagonal_.data(), rows_.data()};
    if (lanes_ == GravityLanes::avx512) gravity_lanes::evaluate_two_avx512(tables, r0, r1, potential, gradient);
    else gravity_lanes::evaluate_two_avx2(tables, r0, r1, potential, gradient);
    for (std::size_t i = 0; i < 2; ++i) {
      gx[i] = gradient[3 * i];
      gy[i] = gradient[3 * i + 1];
      gz[i] = gradient[3 * i + 2];
    }
    return;
  }
  if (count <= 2) {
    for (std::size_t i = 0; i < count; ++i) {
      const double r_fixed[3] = {x[i], y[i], z[i]};
      double gradient[3];
      evaluate_one(r_fixed, &potential[i], gradient);
      gx[i] = gradient[0];
      gy[i] = gradient[1];
      gz[i] = gradient[2];
    }
    return;
  }
  const bool four = count <= 4 && lanes_supported(GravityLanes::avx2);
  const std::size_t lanes = four ? 4 : static_cast<std::size_t>(lane_count());
  for (std::size_t i = count; i < lanes; ++i) {  // pad with the last point: a valid input, result unused
    x[i] = x[count - 1];
    y[i] = y[count - 1];
    z[i] = z[count - 1];
  }
  const gravity_lanes::Tables tables{
      degree_, last_column_, mu_, radius_, diagonal_.data(), order_rows_.data(), order_start_.data()};
  if (!four && lanes_ == GravityLanes::avx512) gravity_lanes::evaluate_avx512(tables, x, y, z, potential, gx, gy, gz);
  else gravity_lanes::evaluate_avx2(tables, x, y, z, potential, gx, gy, gz);
}

void SphericalHarmonicGravity::evaluate_fixed_batch(std::span<const Vec3> r_fixed, std::span<FixedValue> out) const {
  if (lanes_ == GravityLanes::scalar) {
    for (std::size_t k = 0; k < r_fixed.size(); ++k) out[k] = evaluate_fixed(r_fixed[k]);
    return;
  }
  const auto lanes = static_cast<std::size_t>(lane_count());
  for (std::size_t first = 0; first < r_fixed.size(); first += lanes) {
    const std::size_t count = std::min(lanes, r_fixed.size() - first);
    double x[kGroup], y[kGroup], z[kGroup], v[kGroup], gx[kGroup], gy[kGroup], gz[kGroup];
    for (std::size_t i = 0; i < count; ++i) {
      x[i] = r_fixed[first + i].x();
      y[i] = r_fixed[first + i].y();
      z[i] = r_fixed[first + i].z();
    }
    evaluate_group(count, x, y, z, v, gx, gy, gz);
    for (std::size_t i = 0; i < count; ++i) out[first + i] = FixedValue{v[i], Vec3(gx[i], gy[i], gz[i])};
  }
}

SphericalHarmonicGravity::FixedValue SphericalHarmonicGravity::evaluate_fixed(const Vec3& r_fixed) const {
  FixedValue value;
  evaluate_one(r_fixed.data(), &value.potential, value.gradient.data());
  return value;
}

double SphericalHarmonicGravity::potential(double t_tu, const Vec3& r_inertial) const {
  const double eta = rotation_.angle_rad(t_tu);
  const double ce = det::cos(eta), se = det::sin(eta);
  const Vec3 r_fixed(ce * r_inertial.x() + se * r_inertial.y(), ce * r_inertial.y() - se * r_inertial.x(),
                     r_inertial.z());
  return evaluate_fixed(r_fixed).potential;
}

void SphericalHarmonicGravity::add_acceleration(double t_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const {
  const double eta = rotation_.angle_rad(t_tu);
  const double ce = det::cos(eta), se = det::sin(eta);
  // Rz(-eta): inertial to Earth-fixed; Rz(eta): the gradient back to inertial.
  const auto to_fixed = [&](const Vec3& p, double& x, double& y, double& z) {
    x = ce * p.x() + se * p.y();
    y = ce * p.y() - se * p.x();
    z = p.z();
  };
  const auto add_inertial = [&](Vec3& a, double gx, double gy, double gz) {
    a.x() += ce * gx - se * gy;
    a.y() += se * gx + ce * gy;
    a.z() += gz;
  };
  if (lanes_ == GravityLanes::scalar) {
    for (std::size_t k = 0; k < r.size(); ++k) {
      double fixed[3], potential, gradient[3];
      to_fixed(r[k], fixed[0], fixed[1], fixed[2]);
      evaluate_one(fixed, &potential, gradient);
      add_inertial(a_tu2[k], gradient[0], gradient[1], gradient[2]);
    }
    return;
  }
  // All satellites in groups of lane_count(), one satellite per SIMD lane.
  const auto lanes = static_cast<std::size_t>(lane_count());
  for (std::size_t first = 0; first < r.size(); first += lanes) {
    const std::size_t count = std::min(lanes, r.size() - first);
    double x[kGroup], y[kGroup], z[kGroup], v[kGroup], gx[kGroup], gy[kGroup], gz[kGroup];
    for (std::size_t i = 0; i < count; ++i) to_fixed(r[first + i], x[i], y[i], z[i]);
    evaluate_group(count, x, y, z, v, gx, gy, gz);
    for (std::size_t i = 0; i < count; ++i) add_inertial(a_tu2[first + i], gx[i], gy[i], gz[i]);
  }
}

}  // namespace ff

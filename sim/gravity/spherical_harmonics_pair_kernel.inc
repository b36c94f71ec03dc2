// The two-satellite kernel (spherical_harmonics_lanes.hpp, evaluate_two_*): the scalar path's
// layout (two orders j, j + 1 of a pair side by side, two pairs in flight) for two satellites at
// once in the four lanes of a 32-byte register, lanes (satellite 0: order j, j + 1; satellite 1:
// order j, j + 1). Included by spherical_harmonics_lanes_avx2.cpp and _avx512.cpp after their target
// pragma, with FF_PAIR_FUNCTION defined (AVX-512VL gives it 32 registers: no spills); it
// includes nothing (<immintrin.h> comes before the pragma). Each lane repeats SphericalHarmonicGravity::evaluate_one
// operation for operation (spherical_harmonics.cpp): the first rows of each pair, the last single order and the sums
// over orders are done per satellite (lanes = satellites, or scalar) exactly as there.

namespace {

typedef double Two __attribute__((vector_size(2 * sizeof(double))));   // lanes: satellites 0, 1
typedef double Four __attribute__((vector_size(4 * sizeof(double))));  // lanes: (sat 0: j, j+1), (sat 1: j, j+1)

// (p[0], p[1], p[0], p[1]): one 16-byte broadcast load (a shuffle would contend for one port).
inline Four both(const double* p) {
  return reinterpret_cast<Four>(_mm256_broadcast_pd(reinterpret_cast<const __m128d*>(p)));
}

// One order, the two satellites in the lanes (the scalar path's Chain<double>, twice).
struct SatChain {
  Two q1, q2, gc, gs, rc, rs, dc, ds;
  double w;
};

// A pair of orders for both satellites (the scalar path's Chain<Pack2>, twice).
struct PairChain {
  Four q1, q2, gc, gs, rc, rs, dc, ds, w;
};

inline void sat_seed(SatChain& c, double cn, double sn, double kc, double ks, Two q, double w) {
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

inline void sat_step(SatChain& c, const ff::gravity_lanes::PairRow& row, Two rho_u, Two rho2) {
  const Two q = (row.alpha[0] * rho_u) * c.q1 - (row.beta[0] * rho2) * c.q2;
  c.q2 = c.q1;
  c.q1 = q;
  c.w += 1.0;
  const Two cq = row.c[0] * q, sq = row.s[0] * q;
  c.gc += cq;
  c.gs += sq;
  c.rc += c.w * cq;
  c.rs += c.w * sq;
  c.dc += row.kc[0] * q;
  c.ds += row.ks[0] * q;
}

inline void pair_step(PairChain& c, const ff::gravity_lanes::PairRow& row, Four rho_u, Four rho2) {
  const Four q = (both(row.alpha) * rho_u) * c.q1 - (both(row.beta) * rho2) * c.q2;
  c.q2 = c.q1;
  c.q1 = q;
  c.w += 1.0;
  const Four cq = both(row.c) * q, sq = both(row.s) * q;
  c.gc += cq;
  c.gs += sq;
  c.rc += c.w * cq;
  c.rs += c.w * sq;
  c.dc += both(row.kc) * q;
  c.ds += both(row.ks) * q;
}

struct SatTotals {
  double zr = 1.0, zi = 0.0, zr1 = 0.0, zi1 = 0.0;
  double v = 0.0, ds = 0.0, dt = 0.0, du = 0.0, radial = 0.0;
};

inline void sat_add_order(SatTotals& total, double gc, double gs, double rc, double rs, double dc, double ds, int j,
                          double s, double t) {
  const double dj = j;
  total.v += total.zr * gc + total.zi * gs;
  total.radial += total.zr * rc + total.zi * rs;
  total.ds += dj * (total.zr1 * gc + total.zi1 * gs);
  total.dt += dj * (total.zr1 * gs - total.zi1 * gc);
  total.du += total.zr1 * dc + total.zi1 * ds;
  const double next_r = total.zr * s - total.zi * t;
  const double next_i = total.zr * t + total.zi * s;
  total.zr1 = total.zr;
  total.zi1 = total.zi;
  total.zr = next_r;
  total.zi = next_i;
}

inline Four mix(Two x, Two y) { return Four{x[0], y[0], x[1], y[1]}; }

// The per-evaluation state shared by the steps below (member functions rather than lambdas: GCC
// does not give lambdas the target of the enclosing pragma).
struct PairKernel {
  const ff::gravity_lanes::PairTables& tab;
  Two rho, rho_u, rho2;
  Two rho_j;  // rho^j of the latest order seeded, per satellite
  double s[2], t[2];
  SatTotals* total;

  const ff::gravity_lanes::PairRow* pair_rows(int p) const {
    return tab.rows + static_cast<long>(p) * (tab.degree + 2 - p);
  }
  void seed_order(SatChain& c, const ff::gravity_lanes::PairRow& row, int slot, int j) {
    if (j > 0) rho_j *= rho;
    sat_seed(c, row.c[slot], row.s[slot], row.kc[slot], row.ks[slot], tab.diagonal[j] * rho_j, 2.0 * j + 1.0);
  }
  // Rows j and j + 1 of the pair (j, j + 1) per satellite, after which its two orders are packed.
  PairChain start_pair(const ff::gravity_lanes::PairRow*& row, int j) {
    SatChain a, b;
    seed_order(a, row[0], 0, j);
    sat_step(a, row[1], rho_u, rho2);
    seed_order(b, row[1], 1, j + 1);
    row += 2;
    return PairChain{mix(a.q1, b.q1), mix(a.q2, b.q2), mix(a.gc, b.gc), mix(a.gs, b.gs),         mix(a.rc, b.rc),
                     mix(a.rs, b.rs), mix(a.dc, b.dc), mix(a.ds, b.ds), Four{a.w, b.w, a.w, b.w}};
  }
  void add_pair(const PairChain& c, int j) {
    for (int k = 0; k < 2; ++k)
      for (int slot = 0; slot < 2; ++slot) {
        const int lane = 2 * k + slot;
        sat_add_order(total[k], c.gc[lane], c.gs[lane], c.rc[lane], c.rs[lane], c.dc[lane], c.ds[lane], j + slot, s[k],
                      t[k]);
      }
  }
};

}  // namespace

namespace ff::gravity_lanes {

void FF_PAIR_FUNCTION(const PairTables& tab, const double* r0, const double* r1, double* potential, double* gradient) {
  const double* r[2] = {r0, r1};
  double s[2], t[2], u[2], inv_r[2], rho[2], rho_u[2], rho2[2];
  for (int k = 0; k < 2; ++k) {
    const double x = r[k][0], y = r[k][1], z = r[k][2];
    inv_r[k] = 1.0 / __builtin_sqrt(x * x + y * y + z * z);
    s[k] = x * inv_r[k];
    t[k] = y * inv_r[k];
    u[k] = z * inv_r[k];
    rho[k] = tab.radius * inv_r[k];
    rho_u[k] = rho[k] * u[k];
    rho2[k] = rho[k] * rho[k];
  }
  const Two rho_2{rho[0], rho[1]}, rho_u2{rho_u[0], rho_u[1]}, rho2_2{rho2[0], rho2[1]};
  const Four rho_u4{rho_u[0], rho_u[0], rho_u[1], rho_u[1]}, rho2_4{rho2[0], rho2[0], rho2[1], rho2[1]};
  SatTotals total[2];
  const int big_n = tab.degree;
  PairKernel kernel{tab, rho_2, rho_u2, rho2_2, Two{1.0, 1.0}, {s[0], s[1]}, {t[0], t[1]}, total};
  int p = 0;
  for (; 2 * p + 3 <= tab.last_column; p += 2) {
    const int j = 2 * p;
    const PairRow* row_a = kernel.pair_rows(p);
    const PairRow* row_b = kernel.pair_rows(p + 1);
    PairChain a = kernel.start_pair(row_a, j);
    pair_step(a, *row_a++, rho_u4, rho2_4);
    pair_step(a, *row_a++, rho_u4, rho2_4);
    PairChain b = kernel.start_pair(row_b, j + 2);
    for (int n = j + 4; n <= big_n; ++n) {
      pair_step(a, *row_a++, rho_u4, rho2_4);
      pair_step(b, *row_b++, rho_u4, rho2_4);
    }
    kernel.add_pair(a, j);
    kernel.add_pair(b, j + 2);
  }
  for (; p < tab.pairs; ++p) {
    const int j = 2 * p;
    const PairRow* row = kernel.pair_rows(p);
    if (j + 1 <= tab.last_column) {
      PairChain a = kernel.start_pair(row, j);
      for (int n = j + 2; n <= big_n; ++n) pair_step(a, *row++, rho_u4, rho2_4);
      kernel.add_pair(a, j);
    } else {
      SatChain a;
      kernel.seed_order(a, *row++, 0, j);
      for (int n = j + 1; n <= big_n; ++n) sat_step(a, *row++, rho_u2, rho2_2);
      for (int k = 0; k < 2; ++k)
        sat_add_order(total[k], a.gc[k], a.gs[k], a.rc[k], a.rs[k], a.dc[k], a.ds[k], j, s[k], t[k]);
    }
  }

  for (int k = 0; k < 2; ++k) {
    const double mu_over_r = tab.mu * inv_r[k];
    const double scale = mu_over_r * inv_r[k];
    const double radial = total[k].radial + u[k] * total[k].du;
    potential[k] = mu_over_r * total[k].v;
    gradient[3 * k + 0] = scale * (total[k].ds - s[k] * radial);
    gradient[3 * k + 1] = scale * (total[k].dt - t[k] * radial);
    gradient[3 * k + 2] = scale * (total[k].du - u[k] * radial);
  }
}

}  // namespace ff::gravity_lanes

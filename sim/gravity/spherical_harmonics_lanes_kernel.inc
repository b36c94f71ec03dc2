// The body of the satellite-lane kernels (spherical_harmonics_lanes.hpp), included by each
// target-specific translation unit after its target pragma (GCC) or attribute (clang), with FF_LANES (the lane count)
// and FF_LANES_FUNCTION (the function name) defined. It includes nothing: every function it
// defines is compiled for that target only, and lives in an anonymous namespace, so no inline
// function built for AVX can be merged into code that runs on other processors.
//
// Each lane repeats SphericalHarmonicGravity::evaluate_one operation for operation (see
// spherical_harmonics.cpp): the same products in the same association, the same summation order
// over rows and orders. The recursion weight w = n + j + 1 is the same for every lane, so it
// stays a scalar (broadcast in each product, which does not change the product).

namespace {

typedef double Lanes __attribute__((vector_size(FF_LANES * sizeof(double))));

inline Lanes load_lanes(const double* p) {
  Lanes v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline void store_lanes(double* p, Lanes v) { __builtin_memcpy(p, &v, sizeof v); }

struct LaneChain {
  Lanes q1, q2, gc, gs, rc, rs, dc, ds;
  double w;
};

inline void lane_seed(LaneChain& c, const ff::gravity_lanes::OrderRow& row, Lanes q, double w) {
  c.w = w;
  c.q1 = q;
  c.q2 = q * 0.0;
  c.gc = row.c * q;
  c.gs = row.s * q;
  c.rc = w * c.gc;
  c.rs = w * c.gs;
  c.dc = row.kc * q;
  c.ds = row.ks * q;
}

inline void lane_step(LaneChain& c, const ff::gravity_lanes::OrderRow& row, Lanes rho_u, Lanes rho2) {
  const Lanes q = (row.alpha * rho_u) * c.q1 - (row.beta * rho2) * c.q2;
  c.q2 = c.q1;
  c.q1 = q;
  c.w += 1.0;
  const Lanes cq = row.c * q, sq = row.s * q;
  c.gc += cq;
  c.gs += sq;
  c.rc += c.w * cq;
  c.rs += c.w * sq;
  c.dc += row.kc * q;
  c.ds += row.ks * q;
}

// Row n = j of order j (no lambda: GCC does not give lambdas the target of the enclosing pragma).
inline void lane_seed_order(const ff::gravity_lanes::Tables& tab, LaneChain& c, int j, Lanes rho, Lanes& rho_j) {
  if (j > 0) rho_j *= rho;
  lane_seed(c, tab.rows[tab.order_start[j]], tab.diagonal[j] * rho_j, 2.0 * j + 1.0);
}

struct LaneTotals {
  Lanes zr, zi, zr1, zi1, v, ds, dt, du, radial;
};

inline void lane_add_order(LaneTotals& t, const LaneChain& c, int j, Lanes s, Lanes tt) {
  const double dj = j;
  t.v += t.zr * c.gc + t.zi * c.gs;
  t.radial += t.zr * c.rc + t.zi * c.rs;
  t.ds += dj * (t.zr1 * c.gc + t.zi1 * c.gs);
  t.dt += dj * (t.zr1 * c.gs - t.zi1 * c.gc);
  t.du += t.zr1 * c.dc + t.zi1 * c.ds;
  const Lanes next_r = t.zr * s - t.zi * tt;
  const Lanes next_i = t.zr * tt + t.zi * s;
  t.zr1 = t.zr;
  t.zi1 = t.zi;
  t.zr = next_r;
  t.zi = next_i;
}

}  // namespace

namespace ff::gravity_lanes {

void FF_LANES_FUNCTION(const Tables& tab, const double* x, const double* y, const double* z, double* potential,
                       double* gx, double* gy, double* gz) {
  // Per-lane set-up exactly as evaluate_one: inv_r = 1 / sqrt(x^2 + y^2 + z^2).
  double inv_r_lane[FF_LANES];
  for (int i = 0; i < FF_LANES; ++i) inv_r_lane[i] = 1.0 / __builtin_sqrt(x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
  const Lanes inv_r = load_lanes(inv_r_lane);
  const Lanes s = load_lanes(x) * inv_r, t = load_lanes(y) * inv_r, u = load_lanes(z) * inv_r;
  const Lanes rho = tab.radius * inv_r;
  const Lanes rho_u = rho * u, rho2 = rho * rho;
  const Lanes zero = {}, one = zero + 1.0;
  LaneTotals total{one, zero, zero, zero, zero, zero, zero, zero, zero};
  Lanes rho_j = one;  // rho^j of the latest order seeded
  const int big_n = tab.degree;

  int j = 0;
  for (; j + 1 <= tab.last_column; j += 2) {  // orders j and j + 1 side by side (independent chains)
    const OrderRow* row_a = tab.rows + tab.order_start[j];
    const OrderRow* row_b = tab.rows + tab.order_start[j + 1];
    LaneChain a, b;
    lane_seed_order(tab, a, j, rho, rho_j);
    lane_step(a, row_a[1], rho_u, rho2);
    lane_seed_order(tab, b, j + 1, rho, rho_j);
    for (int n = j + 2; n <= big_n; ++n) {
      lane_step(a, row_a[n - j], rho_u, rho2);
      lane_step(b, row_b[n - j - 1], rho_u, rho2);
    }
    lane_add_order(total, a, j, s, t);
    lane_add_order(total, b, j + 1, s, t);
  }
  if (j <= tab.last_column) {  // a last single order
    const OrderRow* row = tab.rows + tab.order_start[j];
    LaneChain a;
    lane_seed_order(tab, a, j, rho, rho_j);
    for (int n = j + 1; n <= big_n; ++n) lane_step(a, row[n - j], rho_u, rho2);
    lane_add_order(total, a, j, s, t);
  }

  const Lanes mu_over_r = tab.mu * inv_r;
  const Lanes scale = mu_over_r * inv_r;
  const Lanes radial = total.radial + u * total.du;
  store_lanes(potential, mu_over_r * total.v);
  store_lanes(gx, scale * (total.ds - s * radial));
  store_lanes(gy, scale * (total.dt - t * radial));
  store_lanes(gz, scale * (total.du - u * radial));
}

}  // namespace ff::gravity_lanes

#include "sim/integrators/gauss_jackson.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>

#include "sim/det_math.hpp"
#include "sim/integrators/integrator_support.hpp"
#include "sim/units.hpp"

namespace ff {

namespace {

constexpr int kMaxCorrections = 8;         // corrector passes per step
constexpr int kMaxStartupIterations = 40;  // start-up corrector passes
// The corrector has converged when a pass moves no position component by more than
// kConvergence times the first correction |r_C - r_P| (which is about 30 times the local
// truncation error, by Milne's estimate), or by a few units of roundoff of max|r|.
constexpr double kConvergence = 1e-2;
constexpr double kRoundoff = 4.0 * std::numeric_limits<double>::epsilon();
// Forces are resolvable when they vary no faster than over kResolvedSteps grid steps: a 9-node
// polynomial then follows a change of time scale tau with a relative error ~ (h / tau)^9 <= 4e-6
// of the (small) varying force. Measured on the three-satellite case: with the factor 4 the
// results converge with the tolerance like DOP853's (tests/sim/test_three_satellite_convergence.cpp).
constexpr double kResolvedSteps = 4.0;

// 5-point Gauss-Legendre rule on [-1, 1] (Abramowitz & Stegun 25.4.30): exact for degree 9,
// which is the degree of (sigma - tau) L_m(tau) in the interpolation integrals.
constexpr std::array<double, 5> kGaussNodes = {0.0, -0.5384693101056830910363144, 0.5384693101056830910363144,
                                               -0.9061798459386639927976269, 0.9061798459386639927976269};
constexpr std::array<double, 5> kGaussWeights = {128.0 / 225.0, 0.4786286704993664680412915,
                                                 0.4786286704993664680412915, 0.2369268850561890875142640,
                                                 0.2369268850561890875142640};

// hi + lo += x without losing the rounding error of hi + x (Knuth's two-sum, exact).
void two_sum_add(Vec3& hi, Vec3& lo, const Vec3& x) {
  const Vec3 sum = hi + x;
  const Vec3 x_part = sum - hi;
  lo += (hi - (sum - x_part)) + (x - x_part);
  hi = sum;
}

void check_options(const FormationState& initial, const IntegratorOptions& options) {
  if (initial.r.empty() || initial.v.size() != initial.r.size())
    throw std::invalid_argument("gauss_jackson8: need r and v for at least one satellite");
  if (!(options.tolerance > 0.0)) throw std::invalid_argument("gauss_jackson8: tolerance must be > 0");
  if (!(options.max_step_tu > 0.0)) throw std::invalid_argument("gauss_jackson8: max_step_tu must be > 0");
}

IntegratorOptions starter_options(const IntegratorOptions& options) {
  IntegratorOptions o = options;
  o.tolerance = std::min(options.tolerance * 1e-3, 1e-14);
  o.initial_step_tu = 0.0;
  o.output_step_tu = 0.0;
  return o;
}

}  // namespace

double GaussJackson8::steps_per_revolution(double tolerance) {
  // Calibration, measured with bench/integrator_accuracy.cpp (two-body, a = 7000 km, e = 0.01;
  // N steps per revolution): the relative position error after one revolution is
  //   6.3e-14 (100 / N)^10.9   for 24 <= N <= 128 (below ~5e-15 it reaches the roundoff floor).
  // Solving it for the tolerance makes the error after one revolution about the tolerance.
  // Two measured facts shape the result further:
  //  * From about 155 steps per revolution on, the predictor is already within roundoff of the
  //    corrector, so a step costs one force evaluation instead of two. N = 160 is therefore both
  //    cheaper and more accurate than any N between 80 and 160: those are raised to 160.
  //  * Below 24 steps per revolution the start-up and the corrector converge slowly (16 is
  //    the least that still works for LEO): N never goes below 24.
  constexpr double kReferenceSteps = 100.0, kReferenceError = 6.3e-14, kOrder = 10.9;
  constexpr double kConvergedPredictorSteps = 160.0, kMinimumSteps = 24.0;
  double n = kReferenceSteps * det::pow(kReferenceError / tolerance, 1.0 / kOrder);
  if (2.0 * n >= kConvergedPredictorSteps) n = std::max(n, kConvergedPredictorSteps);
  return std::max(n, kMinimumSteps);
}

double GaussJackson8::automatic_step_tu(const FormationState& s, double tolerance) {
  // tau = sqrt(r_p^3 / (mu (1 + e))) is 1/(angular rate) at perigee; for a circle it is 1/n.
  // With steps of 2 pi tau / N the error per revolution still grows with e (measured, a = 2.5,
  // N fixed: x10 at e = 0.05, x40 at 0.1, x600 at 0.3, x3000 at 0.5 relative to e = 0.01);
  // the factor (1 + 2 e^0.6), normalised to the calibration orbit e = 0.01, compensates that
  // to within a factor ~2 for e <= 0.5 (fitted to those measurements).
  const auto eccentricity_factor = [](double e) {
    return (1.0 + 2.0 * det::pow(e, 0.6)) / (1.0 + 2.0 * det::pow(0.01, 0.6));
  };
  double h_min = std::numeric_limits<double>::infinity();
  const double n = steps_per_revolution(tolerance);
  for (std::size_t k = 0; k < s.r.size(); ++k) {
    const Vec3& r = s.r[k];
    const Vec3& v = s.v[k];
    const Vec3 h = r.cross(v);
    const double e = (v.cross(h) - r / r.norm()).norm();  // mu = 1
    const double r_p = h.squaredNorm() / (1.0 + e);
    const double tau = std::sqrt(r_p * r_p * r_p / (1.0 + e));
    h_min = std::min(h_min, units::two_pi * tau / (n * eccentricity_factor(e)));
  }
  return h_min;
}

GaussJackson8::GaussJackson8(Acceleration& f, const FormationState& initial, const IntegratorOptions& options)
    : f_(&f), options_(options), n_sat_(initial.r.size()), c_(&gauss_jackson::coefficients()) {
  check_options(initial, options);
  const std::vector<Vec3> zero(n_sat_, Vec3::Zero());
  for (int i = 0; i < kPoints; ++i) r_[i] = v_[i] = a_[i] = zero;
  s1_ = s2_ = s1_next_ = s2_next_ = s1_lo_ = s2_lo_ = s1_next_lo_ = s2_next_lo_ = r_trial_ = r_previous_ = zero;
  scratch_.r = scratch_.v = reversed_start_.r = reversed_start_.v = zero;
  forward_starter_ = std::make_unique<Dop853>(f, initial, starter_options(options));
  reversed_.set(f.model(), initial.t_tu);
  backward_starter_ = std::make_unique<Dop853>(reversed_f_, initial, starter_options(options));
  bridge_ = std::make_unique<Dop853>(f, initial, starter_options(options));
  restart(initial);
}

std::string GaussJackson8::description() const {
  return "Gauss-Jackson 8th order (summed Stormer-Cowell PECE with corrector iteration), fixed step " +
         std::to_string(h_) + " tu, tolerance " + std::to_string(options_.tolerance);
}

void GaussJackson8::restart(const FormationState& s) {
  if (s.r.size() != n_sat_ || s.v.size() != n_sat_)
    throw std::invalid_argument("gauss_jackson8: restart with a different number of satellites");
  start_ = s;
  t_start_ = s.t_tu;
  last_request_tu_ = s.t_tu;
  newest_ = -1;
  bridging_ = false;
  event_.reset();
  status_ = check_state(s.r, s.v);
  if (status_ != RunStatus::ok) return;
  double h = options_.initial_step_tu > 0.0 ? options_.initial_step_tu : automatic_step_tu(s, options_.tolerance);
  h = std::min(h, options_.max_step_tu);
  // Put the grid on the sampling lattice t_start + q dt: h = dt / m when dt >= h, else
  // h = k dt (every node is then a sample; shrinking h to dt would cost h/dt more steps).
  const double dt = options_.output_step_tu;
  nodes_per_sample_ = samples_per_node_ = 1;
  lattice_tu_ = h;
  if (dt > 0.0 && std::isfinite(h) && h > 0.0) {
    lattice_tu_ = dt;
    if (h <= dt) {
      nodes_per_sample_ = static_cast<std::int64_t>(std::ceil(dt / h));
      h = dt / static_cast<double>(nodes_per_sample_);
    } else {
      samples_per_node_ = static_cast<std::int64_t>(std::floor(h / dt));
      h = dt * static_cast<double>(samples_per_node_);
    }
  }
  h_ = h;
  if (!(h_ >= options_.min_step_tu)) status_ = RunStatus::step_collapse;
}

double GaussJackson8::node_time(std::int64_t j) const {
  // Node j = q m + i lies i steps after the lattice point q (floor division for j < 0), so
  // that nodes on the lattice get exactly the times t_start + q dt a caller computes.
  std::int64_t q = j / nodes_per_sample_, i = j % nodes_per_sample_;
  if (i < 0) {
    --q;
    i += nodes_per_sample_;
  }
  return t_start_ + (static_cast<double>(q * samples_per_node_) * lattice_tu_ + static_cast<double>(i) * h_);
}

void GaussJackson8::evaluate(std::int64_t j, const std::vector<Vec3>& r, std::vector<Vec3>& a) {
  (*f_)(node_time(j), std::span<const Vec3>(r), std::span<Vec3>(a));
}

double GaussJackson8::roundoff_threshold(const std::vector<Vec3>& r) const {
  double scale = 0.0;
  for (const Vec3& p : r) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  return kRoundoff * scale;
}

RunStatus GaussJackson8::start_up() {
  const auto& c = *c_;
  const double h = h_, h2 = h_ * h_;
  // Node 0 is s; nodes 1..4 from DOP853 forward, nodes -1..-4 from DOP853 in reversed time.
  r_[slot(0)] = start_.r;
  v_[slot(0)] = start_.v;
  evaluate(0, r_[slot(0)], a_[slot(0)]);
  if (!all_finite(a_[slot(0)])) return RunStatus::non_finite;
  forward_starter_->restart(start_);
  reversed_start_.t_tu = start_.t_tu;
  reversed_start_.r = start_.r;
  for (std::size_t k = 0; k < n_sat_; ++k) reversed_start_.v[k] = -start_.v[k];
  reversed_.set(f_->model(), t_start_);
  reversed_f_.set_evaluations(0);
  backward_starter_->restart(reversed_start_);
  for (int j = 1; j <= kHalf; ++j) {
    RunStatus status = forward_starter_->advance_to(node_time(j), scratch_);
    if (status != RunStatus::ok) return status;
    r_[slot(j)] = scratch_.r;
    v_[slot(j)] = scratch_.v;
    evaluate(j, r_[slot(j)], a_[slot(j)]);
    status = backward_starter_->advance_to(2.0 * t_start_ - node_time(-j), scratch_);  // u = 2 t_start - t
    if (status != RunStatus::ok) return status;
    r_[slot(-j)] = scratch_.r;
    for (std::size_t k = 0; k < n_sat_; ++k) v_[slot(-j)][k] = -scratch_.v[k];
    evaluate(-j, r_[slot(-j)], a_[slot(-j)]);
  }
  f_->set_evaluations(f_->evaluations() + reversed_f_.evaluations());
  // Start-up corrector: S1_0, S2_0 from v_0, r_0 with the central formulas, the sums at the
  // other nodes from the recurrences, then nodes +-1..4 from the mid-window formulas, until
  // the nodes are self-consistent. Window node m is grid node m - kHalf.
  const auto f_at = [&](int m, std::size_t k) -> const Vec3& { return a_[slot(m - kHalf)][k]; };
  bool converged = false;
  double previous_change = std::numeric_limits<double>::infinity();
  for (int iteration = 0; iteration < kMaxStartupIterations && !converged; ++iteration) {
    const double threshold = roundoff_threshold(r_[slot(0)]);
    double change = 0.0;
    for (std::size_t k = 0; k < n_sat_; ++k) {
      Vec3 s1_0 = v_[slot(0)][k] / h, s2_0 = r_[slot(0)][k] / h2;
      for (int m = 0; m < kPoints; ++m) {
        s1_0 -= c.velocity[kHalf][m] * f_at(m, k);
        s2_0 -= c.position[kHalf + 1][m] * f_at(m, k);
      }
      const auto correct_node = [&](int j, const Vec3& s1, const Vec3& s2) {
        const int p = kHalf - j;  // offset from the window's newest node
        Vec3 sum_r = s2, sum_v = s1;
        for (int m = 0; m < kPoints; ++m) {
          sum_r += c.position[p + 1][m] * f_at(m, k);
          sum_v += c.velocity[p][m] * f_at(m, k);
        }
        const Vec3 r_new = h2 * sum_r;
        change = std::max(change, (r_new - r_[slot(j)][k]).cwiseAbs().maxCoeff());
        r_[slot(j)][k] = r_new;
        v_[slot(j)][k] = h * sum_v;
      };
      Vec3 s1 = s1_0, s2 = s2_0;
      for (int j = 1; j <= kHalf; ++j) {
        s2 += s1;              // S2_j = S2_{j-1} + S1_{j-1}
        s1 += a_[slot(j)][k];  // S1_j = S1_{j-1} + f_j
        correct_node(j, s1, s2);
      }
      s1_[k] = s1;
      s2_[k] = s2;
      s1_lo_[k].setZero();
      s2_lo_[k].setZero();
      s1 = s1_0;
      s2 = s2_0;
      for (int j = -1; j >= -kHalf; --j) {
        s1 -= a_[slot(j + 1)][k];  // S1_j = S1_{j+1} - f_{j+1}
        s2 -= s1;                  // S2_j = S2_{j+1} - S1_j
        correct_node(j, s1, s2);
      }
    }
    if (!std::isfinite(change)) return RunStatus::non_finite;
    // Converged at roundoff, or stalled just above it (no longer contracting near the noise).
    converged = change <= threshold || (change <= 64.0 * threshold && change >= 0.5 * previous_change);
    previous_change = change;
    if (!converged)
      for (int j = -kHalf; j <= kHalf; ++j)
        if (j != 0) evaluate(j, r_[slot(j)], a_[slot(j)]);
  }
  if (!converged) return RunStatus::step_collapse;
  for (int j = 1; j <= kHalf; ++j) {
    const RunStatus status = check_state(r_[slot(j)], v_[slot(j)], locator_ == nullptr);
    if (status != RunStatus::ok) return status;
  }
  newest_ = kHalf;
  steps_ += kHalf;
  return RunStatus::ok;
}

RunStatus GaussJackson8::step() {
  const auto& c = *c_;
  const double h = h_, h2 = h_ * h_;
  const std::int64_t n = newest_, next = n + 1;
  // Predictor on nodes n-8..n (slot(next) still holds node n-8 here).
  for (std::size_t k = 0; k < n_sat_; ++k) {
    s2_next_[k] = s2_[k];
    s2_next_lo_[k] = s2_lo_[k] + s1_lo_[k];
    two_sum_add(s2_next_[k], s2_next_lo_[k], s1_[k]);  // S2_{n+1} = S2_n + S1_n
    Vec3 sum = Vec3::Zero();
    for (int m = 0; m < kPoints; ++m) sum += c.position[0][m] * a_[slot(n - 8 + m)][k];
    r_trial_[k] = h2 * (s2_next_[k] + (s2_next_lo_[k] + sum));
  }
  std::vector<Vec3>& a_next = a_[slot(next)];
  evaluate(next, r_trial_, a_next);
  // Corrector on nodes n-7..n+1, iterated.
  bool converged = false;
  double threshold = roundoff_threshold(r_trial_);
  for (int pass = 0; pass < kMaxCorrections; ++pass) {
    std::swap(r_previous_, r_trial_);
    double change = 0.0;
    for (std::size_t k = 0; k < n_sat_; ++k) {
      s1_next_[k] = s1_[k];
      s1_next_lo_[k] = s1_lo_[k];
      two_sum_add(s1_next_[k], s1_next_lo_[k], a_next[k]);  // S1_{n+1} = S1_n + f_{n+1}
      Vec3 sum = Vec3::Zero();
      for (int m = 0; m < kPoints; ++m) sum += c.position[1][m] * a_[slot(n - 7 + m)][k];
      r_trial_[k] = h2 * (s2_next_[k] + (s2_next_lo_[k] + sum));
      change = std::max(change, (r_trial_[k] - r_previous_[k]).cwiseAbs().maxCoeff());
    }
    if (!std::isfinite(change)) return RunStatus::non_finite;
    if (change <= threshold) {
      converged = true;
      break;
    }
    if (pass == 0) threshold = std::max(threshold, kConvergence * change);
    evaluate(next, r_trial_, a_next);
  }
  if (!converged) return RunStatus::step_collapse;
  // Velocity (summed Adams-Moulton) with the accelerations the corrector used.
  for (std::size_t k = 0; k < n_sat_; ++k) {
    Vec3 sum = Vec3::Zero();
    for (int m = 0; m < kPoints; ++m) sum += c.velocity[0][m] * a_[slot(n - 7 + m)][k];
    scratch_.v[k] = h * (s1_next_[k] + (s1_next_lo_[k] + sum));
  }
  const RunStatus status = check_state(r_trial_, scratch_.v, locator_ == nullptr);
  if (status != RunStatus::ok) return status;
  // Commit node n + 1 (slot(next) held node n-8, which is no longer needed).
  r_[slot(next)] = r_trial_;
  v_[slot(next)] = scratch_.v;
  std::swap(s1_, s1_next_);
  std::swap(s2_, s2_next_);
  std::swap(s1_lo_, s1_next_lo_);
  std::swap(s2_lo_, s2_next_lo_);
  newest_ = next;
  ++steps_;
  return RunStatus::ok;
}

void GaussJackson8::write_node(std::int64_t j, FormationState& out) const {
  out.t_tu = node_time(j);
  out.r = r_[slot(j)];
  out.v = v_[slot(j)];
}

void GaussJackson8::interpolate(std::int64_t j, double sigma, double t_tu, FormationState& out) const {
  // r(t_j + sigma h) = r_j + sigma h v_j + h^2 int_0^sigma (sigma - tau) P(j + tau) dtau, with P
  // the Lagrange polynomial through the window's 9 accelerations (nodes u = -8..0 relative to
  // the newest node) and the anchor j at u = anchor.
  const double anchor = static_cast<double>(j - newest_);
  std::array<double, kPoints> w_r{}, w_v{};
  for (std::size_t q = 0; q < kGaussNodes.size(); ++q) {
    const double tau = 0.5 * sigma * (1.0 + kGaussNodes[q]);
    const double weight = 0.5 * sigma * kGaussWeights[q];
    const double u = anchor + tau;
    for (int m = 0; m < kPoints; ++m) {
      double basis = 1.0;
      for (int i = 0; i < kPoints; ++i)
        if (i != m) basis *= (u - (i - 8)) / static_cast<double>(m - i);
      w_r[m] += weight * (sigma - tau) * basis;
      w_v[m] += weight * basis;
    }
  }
  const double h = h_;
  out.t_tu = t_tu;
  out.r.resize(n_sat_);
  out.v.resize(n_sat_);
  const std::vector<Vec3>& r_j = r_[slot(j)];
  const std::vector<Vec3>& v_j = v_[slot(j)];
  for (std::size_t k = 0; k < n_sat_; ++k) {
    Vec3 sum_r = Vec3::Zero(), sum_v = Vec3::Zero();
    for (int m = 0; m < kPoints; ++m) {
      const Vec3& a = a_[slot(newest_ - 8 + m)][k];
      sum_r += w_r[m] * a;
      sum_v += w_v[m] * a;
    }
    out.r[k] = r_j[k] + (sigma * h) * v_j[k] + (h * h) * sum_r;
    out.v[k] = v_j[k] + h * sum_v;
  }
}

bool GaussJackson8::unresolved(const FormationState& s) const {
  return f_->model().variation_time_tu(s.t_tu, s.r, s.v) < kResolvedSteps * h_ ||
         coupling_ratio(f_->model(), s.r) > kStrongCoupling;
}

void GaussJackson8::set_event_locator(const EventLocator* locator) {
  locator_ = locator;
  forward_starter_->set_event_locator(locator);
  bridge_->set_event_locator(locator);
}

bool GaussJackson8::locate_grid_event(std::int64_t j) {
  write_node(j - 1, step_start_);
  write_node(j, step_end_);
  event_ = locator_->locate(step_start_, step_end_, [this, j](double t, FormationState& out) {
    if (t == node_time(j)) write_node(j, out);
    else interpolate(j, (t - node_time(j)) / h_, t, out);
  });
  if (event_) status_ = event_->event.status;
  return event_.has_value();
}

void GaussJackson8::begin_bridge(const FormationState& s) {
  // Node 0 of the current grid is s when the bridge starts before the start-up; else the newest node.
  bridge_node_ = newest_ < 0 ? 0 : newest_;
  bridge_->restart(s);
  bridge_state_ = s;
  resolved_nodes_ = 0;
  bridging_ = true;
  ++bridges_;
}

RunStatus GaussJackson8::advance_bridge(double t_tu, FormationState& out) {
  // Node by node until t_tu is covered or the grid can take over again.
  while (bridging_) {
    const double t_next = node_time(bridge_node_ + 1);
    if (t_tu <= t_next) return bridge_->advance_to(t_tu, out);
    const RunStatus status = bridge_->advance_to(t_next, bridge_state_);
    if (status != RunStatus::ok) {
      out = bridge_state_;
      start_ = bridge_state_;  // the last good state, for later calls
      newest_ = -1;
      bridging_ = false;
      return status;
    }
    ++bridge_node_;
    resolved_nodes_ = unresolved(bridge_state_) ? 0 : resolved_nodes_ + 1;
    if (resolved_nodes_ >= kPoints && bridge_node_ % nodes_per_sample_ == 0) {
      const double requested = last_request_tu_;
      restart(bridge_state_);  // also ends the bridge
      last_request_tu_ = requested;
    }
  }
  return RunStatus::ok;
}

RunStatus GaussJackson8::advance_to(double t_tu, FormationState& out) {
  if (!(t_tu >= last_request_tu_)) throw std::invalid_argument("gauss_jackson8: advance_to needs non-decreasing times");
  last_request_tu_ = t_tu;
  while (status_ == RunStatus::ok) {
    if (bridging_) {
      const bool covered = t_tu <= node_time(bridge_node_ + 1);
      status_ = advance_bridge(t_tu, out);
      if (status_ != RunStatus::ok && bridge_->event() != nullptr) event_ = *bridge_->event();
      if (status_ != RunStatus::ok || covered || bridging_) return status_;
      continue;  // the grid restarted inside the bridge: go on with it
    }
    if (newest_ < 0) {
      if (unresolved(start_)) {
        begin_bridge(start_);
        continue;
      }
      status_ = start_up();
      if (status_ != RunStatus::ok && forward_starter_->event() != nullptr) {
        // An event inside the start-up window: DOP853 carries the solution to it node by node.
        status_ = RunStatus::ok;
        begin_bridge(start_);
        continue;
      }
      if (status_ == RunStatus::ok && locator_ != nullptr) {
        std::int64_t j = 1;  // the start-up window's intervals, in order
        while (j <= kHalf && !locate_grid_event(j)) ++j;
      }
      continue;
    }
    if (node_time(newest_) >= t_tu) break;
    write_node(newest_, scratch_);
    if (unresolved(scratch_)) {
      begin_bridge(scratch_);
      continue;
    }
    status_ = step();
    if (status_ == RunStatus::ok && locator_ != nullptr) locate_grid_event(newest_);
  }
  if (status_ != RunStatus::ok) {
    if (event_ && (t_tu >= event_->event.t_tu || newest_ < 0)) {
      out = event_->state;
      return status_;
    }
    if (!event_) {
      if (newest_ < 0) out = start_;
      else write_node(newest_, out);
      return status_;
    }
    // Before a located event, inside its grid interval: the grid's interpolant, as below.
  }
  // The node that ends the grid interval containing t_tu (t_{j-1} < t_tu <= t_j); j < newest_
  // only for times inside the start-up window (newest_ = 4, the window ends at node 4).
  std::int64_t j = newest_;
  while (j > 0 && node_time(j - 1) >= t_tu) --j;
  if (node_time(j) == t_tu) {
    write_node(j, out);
    return RunStatus::ok;
  }
  interpolate(j, (t_tu - node_time(j)) / h_, t_tu, out);
  return RunStatus::ok;
}

void GaussJackson8::save(StateWriter& out) const {
  out.tag("gauss_jackson8");
  out.state(start_);
  out.f64(t_start_);
  out.f64(h_);
  out.f64(lattice_tu_);
  out.i64(nodes_per_sample_);
  out.i64(samples_per_node_);
  out.i64(newest_);
  for (const auto* ring : {&r_, &v_, &a_})
    for (const std::vector<Vec3>& x : *ring) out.vectors(x);
  for (const std::vector<Vec3>* x : {&s1_, &s2_, &s1_lo_, &s2_lo_}) out.vectors(*x);
  bridge_->save(out);
  out.flag(bridging_);
  out.i64(bridge_node_);
  // Empty until the first bridge.
  out.flag(!bridge_state_.r.empty());
  if (!bridge_state_.r.empty()) out.state(bridge_state_);
  out.i64(resolved_nodes_);
  out.u64(bridges_);
  out.f64(last_request_tu_);
  save_status(out, status_);
  out.u64(steps_);
  save_event(out, event_);
}

void GaussJackson8::load(StateReader& in) {
  in.tag("gauss_jackson8");
  in.state(start_, n_sat_);
  t_start_ = in.f64();
  h_ = in.f64();
  lattice_tu_ = in.f64();
  nodes_per_sample_ = in.i64();
  samples_per_node_ = in.i64();
  if (nodes_per_sample_ < 1 || samples_per_node_ < 1) throw StateFormatError("checkpoint: bad gauss_jackson8 lattice");
  newest_ = in.i64();
  for (auto* ring : {&r_, &v_, &a_})
    for (std::vector<Vec3>& x : *ring) in.vectors(x, n_sat_);
  for (std::vector<Vec3>* x : {&s1_, &s2_, &s1_lo_, &s2_lo_}) in.vectors(*x, n_sat_);
  bridge_->load(in);
  bridging_ = in.flag();
  bridge_node_ = in.i64();
  if (in.flag()) in.state(bridge_state_, n_sat_);
  else bridge_state_ = FormationState{};
  const std::int64_t resolved = in.i64();
  if (resolved < 0 || resolved > std::numeric_limits<int>::max())
    throw StateFormatError("checkpoint: bad gauss_jackson8 bridge counter");
  resolved_nodes_ = static_cast<int>(resolved);
  bridges_ = in.u64();
  last_request_tu_ = in.f64();
  status_ = load_status(in);
  steps_ = in.u64();
  load_event(in, event_, n_sat_);
}

}  // namespace ff

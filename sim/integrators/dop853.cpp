#include "sim/integrators/dop853.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/det_math.hpp"
#include "sim/integrators/dop853_coefficients.hpp"

namespace ff {

namespace {

namespace tab = dop853_tableau;

// Step-size controller constants of Hairer's dop853.f: safety factor, bounds on the ratio
// h_new / h, and the Lund stabilisation exponent (the code allows 0..0.2; 0.04 is the value
// recommended in Hairer-Norsett-Wanner IV.2 for a PI controller).
constexpr double kSafety = 0.9;
constexpr double kMinFactor = 0.333;  // h_new >= kMinFactor h
constexpr double kMaxFactor = 6.0;    // h_new <= kMaxFactor h
constexpr double kBeta = 0.04;
constexpr double kExponent = 1.0 / 8.0 - 0.2 * kBeta;
constexpr double kUnitRoundoff = std::numeric_limits<double>::epsilon();
constexpr int kFsal = tab::kStages;  // index of the stage at the new point (stage 13)

double square(double x) { return x * x; }

}  // namespace

Dop853::Dop853(Acceleration& f, const FormationState& initial, const IntegratorOptions& options)
    : f_(&f), options_(options), n_(initial.r.size()), last_request_tu_(initial.t_tu) {
  if (n_ == 0 || initial.v.size() != n_) throw std::invalid_argument("dop853: need r and v for at least one satellite");
  if (!(options.tolerance > 0.0)) throw std::invalid_argument("dop853: tolerance must be > 0");
  if (!(options.max_step_tu > 0.0)) throw std::invalid_argument("dop853: max_step_tu must be > 0");
  const Vectors zero(n_, Vec3::Zero());
  r_ = v_ = r_old_ = v_old_ = r_new_ = v_new_ = r_stage_ = zero;
  dv_.assign(tab::kDenseStages, zero);
  acc_.assign(tab::kDenseStages, zero);
  cont_r_.assign(8, zero);
  cont_v_.assign(8, zero);
  rows_.resize(tab::kDenseStages);
  for (int i = 0; i < tab::kDenseStages; ++i)
    for (int j = 0; j < i; ++j)
      if (tab::kA[i][j] != 0.0) rows_[i].push_back({j, tab::kA[i][j]});
  restart(initial);
}

std::string Dop853::description() const {
  return "Dormand-Prince 8(5,3) explicit Runge-Kutta, adaptive steps, 7th-order dense output, tolerance " +
         std::to_string(options_.tolerance);
}

void Dop853::restart(const FormationState& s) {
  if (s.r.size() != n_ || s.v.size() != n_)
    throw std::invalid_argument("dop853: restart with a different number of satellites");
  r_ = s.r;
  v_ = s.v;
  t_ = CompensatedTime(s.t_tu);
  t_old_ = t_;
  last_request_tu_ = s.t_tu;
  h_last_ = 0.0;
  err_old_ = 1e-4;
  reject_ = fsal_pending_ = dense_ready_ = false;
  event_.reset();
  status_ = check_state(s.r, s.v);
  if (status_ != RunStatus::ok) return;
  for (Vec3& d : dv_[0]) d.setZero();
  (*f_)(s.t_tu, r_, acc_[0]);
  if (!all_finite(acc_[0])) {
    status_ = RunStatus::non_finite;
    return;
  }
  h_ = options_.initial_step_tu > 0.0 ? std::min(options_.initial_step_tu, options_.max_step_tu) : initial_step();
}

void Dop853::compute_stage(int s, const Vectors& r, const Vectors& v, double h, const CompensatedTime& t) {
  const std::vector<Term>& row = rows_[s];
  const double c = tab::kC[s];
  for (std::size_t k = 0; k < n_; ++k) {
    Vec3 sum_a = Vec3::Zero(), sum_dv = Vec3::Zero();
    for (const Term& term : row) {
      sum_a += term.a * acc_[term.stage][k];
      sum_dv += term.a * dv_[term.stage][k];
    }
    dv_[s][k] = h * sum_a;
    r_stage_[k] = r[k] + h * (c * v[k] + sum_dv);
  }
  (*f_)(t.plus(c * h), r_stage_, acc_[s]);
}

double Dop853::initial_step() {
  // Hairer's HINIT on y = (r, v), y' = (v, a): a first guess from |y| / |y'|, one explicit
  // Euler step to estimate y'', then h^8 max(|y'|, |y''|) = 0.01 in the scaled norm.
  const double tol = options_.tolerance;
  double dnf = 0.0, dny = 0.0;
  for (std::size_t k = 0; k < n_; ++k)
    for (int d = 0; d < 3; ++d) {
      const double sk_r = tol + tol * std::abs(r_[k][d]), sk_v = tol + tol * std::abs(v_[k][d]);
      dnf += square(v_[k][d] / sk_r) + square(acc_[0][k][d] / sk_v);
      dny += square(r_[k][d] / sk_r) + square(v_[k][d] / sk_v);
    }
  double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : std::sqrt(dny / dnf) * 0.01;
  h = std::min(h, options_.max_step_tu);
  for (std::size_t k = 0; k < n_; ++k) r_stage_[k] = r_[k] + h * v_[k];
  (*f_)(t_.plus(h), r_stage_, acc_[1]);
  // y'(t + h) - y'(t) = (h a_0, a_1 - a_0).
  double der2 = 0.0;
  for (std::size_t k = 0; k < n_; ++k)
    for (int d = 0; d < 3; ++d) {
      const double sk_r = tol + tol * std::abs(r_[k][d]), sk_v = tol + tol * std::abs(v_[k][d]);
      der2 += square(h * acc_[0][k][d] / sk_r) + square((acc_[1][k][d] - acc_[0][k][d]) / sk_v);
    }
  der2 = std::sqrt(der2) / h;
  const double der12 = std::max(std::abs(der2), std::sqrt(dnf));
  const double h1 = der12 <= 1e-15 ? std::max(1e-6, h * 1e-3) : det::pow(0.01 / der12, 1.0 / 8.0);
  const double chosen = std::min({100.0 * h, h1, options_.max_step_tu});
  return std::isfinite(chosen) ? chosen : 0.0;  // a non-finite guess collapses at the first step
}

RunStatus Dop853::take_step() {
  if (fsal_pending_) {
    // First same as last: f at the new point starts the next step (dV = 0 at the base).
    std::swap(acc_[0], acc_[kFsal]);
    for (Vec3& d : dv_[0]) d.setZero();
    fsal_pending_ = false;
  }
  dense_ready_ = false;
  const double tol = options_.tolerance;
  const double n_components = static_cast<double>(6 * n_);
  for (;;) {
    const double h = h_;
    // A step below min_step_tu, or one that no longer changes t (Hairer's test), has collapsed.
    if (!(h >= options_.min_step_tu) || 0.1 * h <= std::abs(t_.value()) * kUnitRoundoff)
      return RunStatus::step_collapse;
    for (int s = 1; s < tab::kStages; ++s) compute_stage(s, r_, v_, h, t_);
    double err5 = 0.0, err3 = 0.0;
    for (std::size_t k = 0; k < n_; ++k) {
      // Increments sum b_j k_j for (r, v): (v + sum b_j dV_j, sum b_j A_j), since sum b_j = 1.
      Vec3 inc_dv = Vec3::Zero(), inc_a = Vec3::Zero();
      for (const Term& term : rows_[kFsal]) {
        inc_dv += term.a * dv_[term.stage][k];
        inc_a += term.a * acc_[term.stage][k];
      }
      // Error estimates; their weights sum to zero, so the base velocity drops out.
      Vec3 e5_r = Vec3::Zero(), e5_v = Vec3::Zero();
      for (int j = 0; j < tab::kStages; ++j)
        if (tab::kE5[j] != 0.0) {
          e5_r += tab::kE5[j] * dv_[j][k];
          e5_v += tab::kE5[j] * acc_[j][k];
        }
      const Vec3 e3_r = inc_dv - (tab::kBhh1 * dv_[0][k] + tab::kBhh2 * dv_[8][k] + tab::kBhh3 * dv_[11][k]);
      const Vec3 e3_v = inc_a - (tab::kBhh1 * acc_[0][k] + tab::kBhh2 * acc_[8][k] + tab::kBhh3 * acc_[11][k]);
      const Vec3 delta_v = h * inc_a;
      r_new_[k] = r_[k] + h * (v_[k] + inc_dv);
      v_new_[k] = v_[k] + delta_v;
      dv_[kFsal][k] = delta_v;  // V_13 - v: the new velocity relative to this step's base
      for (int d = 0; d < 3; ++d) {
        const double sk_r = tol + tol * std::max(std::abs(r_[k][d]), std::abs(r_new_[k][d]));
        const double sk_v = tol + tol * std::max(std::abs(v_[k][d]), std::abs(v_new_[k][d]));
        err5 += square(e5_r[d] / sk_r) + square(e5_v[d] / sk_v);
        err3 += square(e3_r[d] / sk_r) + square(e3_v[d] / sk_v);
      }
    }
    double deno = err5 + 0.01 * err3;
    if (deno <= 0.0) deno = 1.0;
    const double err = h * err5 * std::sqrt(1.0 / (n_components * deno));
    if (!std::isfinite(err) || !all_finite(r_new_) || !all_finite(v_new_)) return RunStatus::non_finite;

    const double fac11 = det::pow(err, kExponent);
    if (err <= 1.0) {
      const RunStatus state_status = check_state(r_new_, v_new_, locator_ == nullptr);
      if (state_status != RunStatus::ok) return state_status;
      (*f_)(t_.plus(h), r_new_, acc_[kFsal]);
      if (!all_finite(acc_[kFsal])) return RunStatus::non_finite;
      const double fac = std::clamp(fac11 / det::pow(err_old_, kBeta) / kSafety, 1.0 / kMaxFactor, 1.0 / kMinFactor);
      double h_new = std::min(h / fac, options_.max_step_tu);
      if (reject_) h_new = std::min(h_new, h);
      err_old_ = std::max(err, 1e-4);
      std::swap(r_old_, r_);
      std::swap(v_old_, v_);
      std::swap(r_, r_new_);
      std::swap(v_, v_new_);
      t_old_ = t_;
      t_.add(h);
      h_last_ = h;
      h_ = h_new;
      reject_ = false;
      fsal_pending_ = true;
      ++accepted_steps_;
      return RunStatus::ok;
    }
    h_ = h / std::min(1.0 / kMinFactor, fac11 / kSafety);
    reject_ = true;
    ++rejected_steps_;
  }
}

void Dop853::prepare_dense_output() {
  // The three extra stages (14-16) of the continuous extension, from the start of the step.
  const double h = h_last_;
  for (int s = kFsal + 1; s < tab::kDenseStages; ++s) compute_stage(s, r_old_, v_old_, h, t_old_);
  for (std::size_t k = 0; k < n_; ++k) {
    // Hairer's coefficients on y = (r, v) with stage derivatives k_j = (v_old + dV_j, A_j).
    const Vec3 r_diff = r_[k] - r_old_[k], v_diff = v_[k] - v_old_[k];
    const Vec3 r_bspl = h * v_old_[k] - r_diff, v_bspl = h * acc_[0][k] - v_diff;
    cont_r_[0][k] = r_old_[k];
    cont_v_[0][k] = v_old_[k];
    cont_r_[1][k] = r_diff;
    cont_v_[1][k] = v_diff;
    cont_r_[2][k] = r_bspl;
    cont_v_[2][k] = v_bspl;
    cont_r_[3][k] = r_diff - h * v_[k] - r_bspl;
    cont_v_[3][k] = v_diff - h * acc_[kFsal][k] - v_bspl;
    for (int row = 0; row < 4; ++row) {
      // The weights of each row sum to zero, so v_old drops out of the position part.
      Vec3 sum_r = Vec3::Zero(), sum_v = Vec3::Zero();
      for (int j = 0; j < tab::kDenseStages; ++j)
        if (tab::kD[row][j] != 0.0) {
          sum_r += tab::kD[row][j] * dv_[j][k];
          sum_v += tab::kD[row][j] * acc_[j][k];
        }
      cont_r_[4 + row][k] = h * sum_r;
      cont_v_[4 + row][k] = h * sum_v;
    }
  }
  dense_ready_ = true;
}

void Dop853::write_state(double t_tu, FormationState& out) const {
  out.t_tu = t_tu;
  out.r = r_;
  out.v = v_;
}

void Dop853::dense_state(double t_tu, FormationState& out) {
  out.t_tu = t_tu;
  out.r.resize(n_);
  out.v.resize(n_);
  if (t_tu == t_.value()) {
    out.r = r_;
    out.v = v_;
    return;
  }
  const double behind_tu = t_.offset_of(t_tu);  // <= 0 (to rounding): t_tu lies in the last step
  if (!dense_ready_) prepare_dense_output();
  // Hairer's CONTD8 polynomial in s = (t - t_old) / h.
  const double s = 1.0 + behind_tu / h_last_;
  const double s1 = 1.0 - s;
  const auto evaluate = [s, s1](const std::vector<Vectors>& c, std::size_t k) {
    const Vec3 conpar = c[4][k] + s * (c[5][k] + s1 * (c[6][k] + s * c[7][k]));
    return Vec3(c[0][k] + s * (c[1][k] + s1 * (c[2][k] + s * (c[3][k] + s1 * conpar))));
  };
  for (std::size_t k = 0; k < n_; ++k) {
    out.r[k] = evaluate(cont_r_, k);
    out.v[k] = evaluate(cont_v_, k);
  }
}

bool Dop853::locate_event() {
  step_start_.t_tu = t_old_.value();
  step_start_.r = r_old_;
  step_start_.v = v_old_;
  write_state(t_.value(), step_end_);
  event_ = locator_->locate(step_start_, step_end_, [this](double t, FormationState& out) { dense_state(t, out); });
  return event_.has_value();
}

RunStatus Dop853::advance_to(double t_tu, FormationState& out) {
  if (!(t_tu >= last_request_tu_)) throw std::invalid_argument("dop853: advance_to needs non-decreasing times");
  last_request_tu_ = t_tu;
  if (status_ != RunStatus::ok) {
    if (!event_) {
      write_state(t_.value(), out);
      return status_;
    }
    if (t_tu >= event_->event.t_tu) {
      out = event_->state;
      return status_;
    }
    dense_state(t_tu, out);  // before the event, inside its step
    return RunStatus::ok;
  }
  // Step until the solution covers t_tu. "Covered" compares with the rounded time, the one
  // reported in out.t_tu, so that asking for a reported time returns that very state.
  while (t_.value() < t_tu) {
    const RunStatus status = take_step();
    if (status != RunStatus::ok) {
      status_ = status;
      write_state(t_.value(), out);
      return status;
    }
    if (locator_ != nullptr && locate_event()) {
      status_ = event_->event.status;
      return advance_to(t_tu, out);  // the event's state, or the state before it
    }
  }
  dense_state(t_tu, out);
  return RunStatus::ok;
}

void Dop853::save(StateWriter& out) const {
  // Everything a later step or dense output reads: the last step's stages feed the lazily
  // built continuous extension, so they are saved too (not only the solution).
  out.tag("dop853");
  for (const Vectors* x : {&r_, &v_, &r_old_, &v_old_, &r_new_, &v_new_, &r_stage_}) out.vectors(*x);
  for (const auto* group : {&dv_, &acc_, &cont_r_, &cont_v_})
    for (const Vectors& x : *group) out.vectors(x);
  t_.save(out);
  t_old_.save(out);
  out.f64(h_last_);
  out.f64(h_);
  out.f64(err_old_);
  out.f64(last_request_tu_);
  out.flag(reject_);
  out.flag(fsal_pending_);
  out.flag(dense_ready_);
  save_status(out, status_);
  out.u64(accepted_steps_);
  out.u64(rejected_steps_);
  save_event(out, event_);
}

void Dop853::load(StateReader& in) {
  in.tag("dop853");
  for (Vectors* x : {&r_, &v_, &r_old_, &v_old_, &r_new_, &v_new_, &r_stage_}) in.vectors(*x, n_);
  for (auto* group : {&dv_, &acc_, &cont_r_, &cont_v_})
    for (Vectors& x : *group) in.vectors(x, n_);
  t_.load(in);
  t_old_.load(in);
  h_last_ = in.f64();
  h_ = in.f64();
  err_old_ = in.f64();
  last_request_tu_ = in.f64();
  reject_ = in.flag();
  fsal_pending_ = in.flag();
  dense_ready_ = in.flag();
  status_ = load_status(in);
  accepted_steps_ = in.u64();
  rejected_steps_ = in.u64();
  load_event(in, event_, n_);
}

}  // namespace ff

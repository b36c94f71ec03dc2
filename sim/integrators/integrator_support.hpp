#pragma once
// Small pieces shared by the integrators: a drift-free time accumulator and the per-step
// state checks of the integrator contract (sim/integrators/integrator.hpp).
#include <cmath>
#include <span>

#include "sim/integrators/integrator.hpp"
#include "sim/state_stream.hpp"
#include "sim/vec3.hpp"

namespace ff {

// A time kept as an unevaluated sum hi + lo (Neumaier's compensated summation), so that
// adding millions of variable steps loses nothing: the error of the sum stays at the
// rounding of the final value (about 1e-11 tu at t = 1e5 tu) instead of growing with the
// number of steps.
class CompensatedTime {
 public:
  CompensatedTime() = default;
  explicit CompensatedTime(double t_tu) : hi_(t_tu) {}

  void add(double dt_tu) {
    const double sum = hi_ + dt_tu;
    // The exact rounding error of hi_ + dt_tu (Neumaier's branch on the larger magnitude).
    lo_ += std::abs(hi_) >= std::abs(dt_tu) ? (hi_ - sum) + dt_tu : (dt_tu - sum) + hi_;
    hi_ = sum;
  }
  double value() const { return hi_ + lo_; }
  // t_tu - (this time), evaluated without first rounding this time to one double.
  double offset_of(double t_tu) const { return (t_tu - hi_) - lo_; }
  // (this time) + fraction_dt_tu, the time of a stage inside a step.
  double plus(double fraction_dt_tu) const { return hi_ + (lo_ + fraction_dt_tu); }
  // Both parts, exactly (checkpoints).
  void save(StateWriter& out) const {
    out.f64(hi_);
    out.f64(lo_);
  }
  void load(StateReader& in) {
    hi_ = in.f64();
    lo_ = in.f64();
  }

 private:
  double hi_ = 0.0;
  double lo_ = 0.0;
};

// A RunStatus in a checkpoint.
inline void save_status(StateWriter& out, RunStatus status) { out.u64(static_cast<std::uint64_t>(status)); }
inline RunStatus load_status(StateReader& in) {
  const std::uint64_t x = in.u64();
  if (x > static_cast<std::uint64_t>(RunStatus::hyperbolic)) throw StateFormatError("checkpoint: bad run status");
  return static_cast<RunStatus>(x);
}

// True when every component of every vector is finite.
inline bool all_finite(std::span<const Vec3> values) {
  for (const Vec3& x : values)
    if (!std::isfinite(x.x()) || !std::isfinite(x.y()) || !std::isfinite(x.z())) return false;
  return true;
}

// The contract's checks on an accepted state: non-finite first (a NaN position also fails
// the impact test), then, unless a locator finds impacts inside the steps (`impact` false),
// impact (|r_k| < 1 R_E for any satellite k).
inline RunStatus check_state(std::span<const Vec3> r, std::span<const Vec3> v, bool impact = true) {
  if (!all_finite(r) || !all_finite(v)) return RunStatus::non_finite;
  if (!impact) return RunStatus::ok;
  for (const Vec3& p : r)
    if (p.squaredNorm() < 1.0) return RunStatus::impact;
  return RunStatus::ok;
}

}  // namespace ff

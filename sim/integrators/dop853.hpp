#pragma once
// DOP853: the explicit Runge-Kutta method of order 8 of Dormand & Prince with adaptive steps
// (Hairer, Norsett & Wanner, Solving ODEs I, section II.10). This is the accuracy reference
// of formflight.
//
// What it computes: the first-order system (r, v)' = (v, f(t, r)) for all satellites at once.
//  * Local error control: the combined 5th/3rd-order estimate of Hairer's code,
//      err = |h| E5^2 / sqrt(n (E5^2 + 0.01 E3^2)),
//    E5^2 and E3^2 the sums of squares of the two estimates over the n = 6 N components, each
//    component scaled by sk = tol + tol max(|y_i|, |y_new_i|): the tolerance acts as both the
//    relative and the absolute error target, over positions and velocities. Accepted: err <= 1.
//  * Step control: Hairer's formula with Lund (PI) stabilisation, beta = 0.04:
//      h_new = h / clamp(err^(1/8 - 0.2 beta) / err_old^beta / 0.9, 1/6, 1/0.333),
//    no increase right after a rejection, |h| <= max_step_tu. First step: Hairer's HINIT.
//  * Output: the step sequence depends only on the initial state and the options. advance_to
//    steps past the requested time and evaluates the 7th-order continuous extension (three
//    extra force evaluations, only for steps that contain an output time).
//  * Roundoff: the stage velocities are kept as increments dV_j = V_j - v (the usual device for
//    second-order systems), so that the large, cancelling weights of the method multiply small
//    numbers. This cuts the roundoff floor of the plain first-order form (a systematic energy
//    drift of about 5e-16 per revolution) by a factor of 4.
//  * Events (sim/integrators/event_locator.hpp): located on the continuous extension of each accepted step.
//  * Time is a compensated sum (CompensatedTime), so it does not drift over 1e5 tu.
// Accuracy: the global error is roughly proportional to the tolerance; measured numbers for
// LEO orbits are in docs/PERFORMANCE.md.
#include <cstdint>
#include <vector>

#include "sim/integrators/integrator.hpp"
#include "sim/integrators/integrator_support.hpp"

namespace ff {

class Dop853 final : public Integrator {
 public:
  // Uses options.tolerance (> 0), initial_step_tu (0 = automatic), max_step_tu, min_step_tu;
  // output_step_tu is ignored. Throws std::invalid_argument for an empty formation, mismatched
  // r/v sizes or non-positive tolerance / max_step.
  Dop853(Acceleration& f, const FormationState& initial, const IntegratorOptions& options);

  std::string_view name() const override { return "dop853"; }
  std::string description() const override;
  RunStatus advance_to(double t_tu, FormationState& out) override;
  void restart(const FormationState& s) override;
  // Accepted steps, summed over restarts.
  std::uint64_t steps() const override { return accepted_steps_; }
  void save(StateWriter& out) const override;
  void load(StateReader& in) override;

  std::uint64_t rejected_steps() const { return rejected_steps_; }
  // Time reached by the step sequence (the end of the last accepted step).
  double time_tu() const { return t_.value(); }
  // The step the controller proposes next.
  double next_step_tu() const { return h_; }

 private:
  using Vectors = std::vector<Vec3>;
  RunStatus take_step();
  // Stage s from the base point (r, v): dV_s = h sum a_sl A_l, R_s = r + h (c_s v + sum a_sl dV_l),
  // then A_s = f(t_s, R_s).
  void compute_stage(int s, const Vectors& r, const Vectors& v, double h, const CompensatedTime& t);
  double initial_step();
  void prepare_dense_output();
  void write_state(double t_tu, FormationState& out) const;
  // The solution at t_tu inside the last accepted step (its end, or the continuous extension).
  void dense_state(double t_tu, FormationState& out);
  // Runs the locator over the last accepted step; true (and event_ set) when it found one.
  bool locate_event();

  Acceleration* f_;
  IntegratorOptions options_;
  std::size_t n_;  // satellites

  Vectors r_, v_;          // solution at t_ (end of the last accepted step)
  Vectors r_old_, v_old_;  // solution at the start of the last accepted step
  Vectors r_new_, v_new_;  // candidate of the step being attempted
  Vectors r_stage_;
  std::vector<Vectors> dv_;               // dV_s for the 16 stages (relative to the step's base v)
  std::vector<Vectors> acc_;              // A_s for the 16 stages
  std::vector<Vectors> cont_r_, cont_v_;  // 8 coefficient vectors of the dense output each
  FormationState step_start_, step_end_;  // the last step's end states, for the event locator

  CompensatedTime t_;
  CompensatedTime t_old_;      // start of the last accepted step
  double h_last_ = 0.0;        // size of the last accepted step
  double h_ = 0.0;             // next step to try
  double err_old_ = 1e-4;      // previous accepted error (PI control)
  double last_request_tu_;     // time of the previous advance_to
  bool reject_ = false;        // the previous attempt was rejected
  bool fsal_pending_ = false;  // stage 12 holds f(t_, r_) and becomes stage 0 of the next step
  bool dense_ready_ = false;   // cont_ is valid for the last accepted step
  RunStatus status_ = RunStatus::ok;
  std::uint64_t accepted_steps_ = 0;
  std::uint64_t rejected_steps_ = 0;
  // Nonzero entries of the tableau rows, so that stage sums skip the zeros.
  struct Term {
    int stage;
    double a;
  };
  std::vector<std::vector<Term>> rows_;
};

}  // namespace ff

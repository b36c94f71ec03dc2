#pragma once
// Gauss-Jackson of order 8: a fixed-step multistep method for r'' = f(t, r) in summed form
// (Berry & Healy, J. Astronaut. Sci. 52, 331-357, 2004), for long arcs of near-circular orbits.
//
// What it computes, per step from node n to n + 1 (all satellites as one state):
//  * predict r_{n+1} from S2_{n+1} and f_{n-8..n} (summed Stormer), evaluate f_{n+1};
//  * correct r_{n+1} from S2_{n+1} and f_{n-7..n+1} (summed Cowell), re-evaluating f_{n+1}
//    until a pass changes r by less than 1e-2 of the first correction (Milne: about a third of
//    the local truncation error) or by roundoff, at most 8 passes. Two evaluations per step in
//    all, one when the predictor is already converged (from about 155 steps per revolution);
//  * v_{n+1} from the summed Adams-Moulton formula. Coefficients: gauss_jackson_coefficients.hpp.
// Start-up (on the first advance_to and after restart(s)), as Berry & Healy: the window is
// centred on s (nodes -4..4, s at node 0), so that the start-up formulas are the central ones
// with the smallest error constants. Nodes +-1..4 come from DOP853 at a tolerance 1e-3 times
// tighter (at most 1e-14), integrated forward and, in reversed time, backward from s (the new
// force law extended smoothly before s); then the start-up corrector iterates the mid-window
// formulas with r_0, v_0 fixed until the nodes stop changing.
// Step: the least over the satellites of h = 2 pi tau / (N g(e)), with tau = sqrt(r_p^3 /
// (mu (1 + e))) the time per radian at perigee (1/n for a circular orbit), N steps per
// revolution from steps_per_revolution(tolerance) and g(e) a measured eccentricity factor
// (calibration: see gauss_jackson.cpp); then capped by
// max_step_tu. When output_step_tu = dt is set, h becomes dt / m (the largest such step not
// above h) or, for dt < h, k dt (the largest such multiple): sampling times t_start + q dt
// fall on grid nodes, and node times are computed on that lattice so that they are bitwise
// the caller's t_start + q dt. options.initial_step_tu > 0 sets h directly instead.
// Output between nodes: the 9-node interpolating polynomial of f integrated twice from the
// node that ends the interval (exact for polynomial f of degree 8), so that output never
// touches the grid.
// Events (sim/integrators/event_locator.hpp): located on that interpolant over each grid interval, on the
// DOP853 dense output inside bridges; an event inside the start-up window is reached by a bridge.
// Node times come from the node counter (t_start + q dt + i h, see above): no drift.
// Failures (contract): non-finite
// values or |r_k| < 1 -> non_finite / impact; h < min_step_tu, or a corrector (or start-up)
// that does not converge -> step_collapse (the fixed step cannot resolve the dynamics).
// Accuracy: the tolerance is the relative position error after one revolution (for
// tolerances that give N = 160 the error is smaller); the global error converges with the
// 10th to 11th power of h in the measurements (9 nodes, local error O(h^11); Berry & Healy's
// "8th order" counts the differences). Measured errors and costs are in docs/PERFORMANCE.md.
// Built for smooth forces and near-circular orbits (calibrated for e <= 0.5): the fixed step
// is set by perigee, so eccentric orbits cost more steps per revolution.
// Forces the grid cannot resolve (ForceModel::variation_time_tu below kResolvedSteps steps: the
// thrust direction turning within seconds as two satellites pass close) and strong coupling
// (coupling_ratio above kStrongCoupling: thrust no longer small against gravity) are bridged: from the
// last node, DOP853 at the start-up tolerance carries the solution node by node (outputs from its
// dense output) until the forces have been resolvable for a whole start-up window and the node
// is a sampling-lattice point, and the grid restarts there. Bridging depends only on the
// trajectory, never on the sampling, so the result stays independent of the outputs asked for.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/integrators/dop853.hpp"
#include "sim/integrators/gauss_jackson_coefficients.hpp"
#include "sim/integrators/integrator.hpp"

namespace ff {

class GaussJackson8 final : public Integrator {
 public:
  // Throws std::invalid_argument for an empty formation, mismatched r/v sizes or a
  // non-positive tolerance / max_step.
  GaussJackson8(Acceleration& f, const FormationState& initial, const IntegratorOptions& options);

  std::string_view name() const override { return "gauss_jackson8"; }
  std::string description() const override;
  RunStatus advance_to(double t_tu, FormationState& out) override;
  void restart(const FormationState& s) override;
  // Grid steps taken after s (the 4 forward start-up nodes included), summed over restarts,
  // plus the DOP853 steps of the bridges.
  std::uint64_t steps() const override { return steps_ + bridge_->steps(); }
  // The grid (lattice, node ring, compensated sums), the bridge with its DOP853, the counters.
  // The start-up integrators are not saved: every start-up restarts them from its own state.
  void save(StateWriter& out) const override;
  void load(StateReader& in) override;
  // Also for the start-up and bridge DOP853s (the backward start-up runs in reversed time: none).
  void set_event_locator(const EventLocator* locator) override;
  // How many times the grid handed over to DOP853 (see the header comment).
  std::uint64_t bridges() const { return bridges_; }

  // The fixed step of the current grid.
  double step_tu() const { return h_; }
  // Steps per revolution that the calibration assigns to a tolerance.
  static double steps_per_revolution(double tolerance);
  // The automatic step for a state (see the header comment).
  static double automatic_step_tu(const FormationState& s, double tolerance);

 private:
  static constexpr int kPoints = gauss_jackson::kPoints;
  RunStatus start_up();
  RunStatus step();
  double node_time(std::int64_t j) const;
  int slot(std::int64_t j) const { return static_cast<int>(((j % kPoints) + kPoints) % kPoints); }
  void evaluate(std::int64_t j, const std::vector<Vec3>& r, std::vector<Vec3>& a);
  double roundoff_threshold(const std::vector<Vec3>& r) const;
  void write_node(std::int64_t j, FormationState& out) const;
  void interpolate(std::int64_t j, double sigma, double t_tu, FormationState& out) const;
  bool unresolved(const FormationState& s) const;
  // Runs the locator over the grid interval that ends at node j; true (event_ and status_ set) on an event.
  bool locate_grid_event(std::int64_t j);
  void begin_bridge(const FormationState& s);
  RunStatus advance_bridge(double t_tu, FormationState& out);

  Acceleration* f_;
  IntegratorOptions options_;
  std::size_t n_sat_;
  const gauss_jackson::Coefficients* c_;
  // The force in reversed time u = 2 t_start - t, for the backward half of the start-up.
  class ReversedTime final : public ForceModel {
   public:
    std::string_view name() const override { return "reversed_time"; }
    std::string description() const override { return "a force model evaluated at t = 2 t_0 - u"; }
    void add_acceleration(double u_tu, std::span<const Vec3> r, std::span<Vec3> a_tu2) const override {
      model_->add_acceleration(2.0 * t0_tu_ - u_tu, r, a_tu2);
    }
    void set(const ForceModel& model, double t0_tu) {
      model_ = &model;
      t0_tu_ = t0_tu;
    }

   private:
    const ForceModel* model_ = nullptr;
    double t0_tu_ = 0.0;
  };
  ReversedTime reversed_;
  Acceleration reversed_f_{reversed_};
  std::unique_ptr<Dop853> forward_starter_, backward_starter_;

  FormationState start_;  // the state the grid starts from (node 0)
  double t_start_ = 0.0;
  double h_ = 0.0;
  // The sampling lattice: node j = q * nodes_per_sample_ + i is at
  // t_start + q * samples_per_node_ * lattice_tu_ + i * h_ (lattice_tu_ = h_ without sampling).
  double lattice_tu_ = 0.0;
  std::int64_t nodes_per_sample_ = 1, samples_per_node_ = 1;
  std::int64_t newest_ = -1;                 // index of the newest node (-1: start-up not done yet)
  static constexpr int kHalf = kPoints / 2;  // the start-up window is -kHalf..kHalf
  // Ring buffers over the last 9 nodes: slot(j) holds node j.
  std::array<std::vector<Vec3>, kPoints> r_, v_, a_;
  // S1 and S2 at the newest node, each as an unevaluated sum hi + lo (compensated
  // summation: the sums grow to r / h^2 and would otherwise lose the low bits of each f).
  std::vector<Vec3> s1_, s2_, s1_lo_, s2_lo_;
  std::vector<Vec3> s1_next_, s2_next_, s1_next_lo_, s2_next_lo_, r_trial_, r_previous_;
  FormationState scratch_, reversed_start_;
  FormationState step_start_, step_end_;  // a grid interval's end nodes, for the event locator
  // Bridging state: the DOP853 that carries the solution, the newest bridged node and its
  // state, and how many nodes in a row had resolvable forces.
  std::unique_ptr<Dop853> bridge_;
  bool bridging_ = false;
  std::int64_t bridge_node_ = 0;
  FormationState bridge_state_;
  int resolved_nodes_ = 0;
  std::uint64_t bridges_ = 0;
  double last_request_tu_ = 0.0;
  RunStatus status_ = RunStatus::ok;
  std::uint64_t steps_ = 0;
};

}  // namespace ff

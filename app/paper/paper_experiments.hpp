#pragma once
// The numerical experiments of `formflight paper` (Mikkola & Prioroc, section 3): what is run,
// and what each run keeps for the figures and the report. Pure simulation, no plotting: the
// experiments run on worker threads.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/diagnostics/run_statistics.hpp"
#include "sim/model_config.hpp"
#include "sim/simulation.hpp"

namespace ff::paper {

enum class ForceModelKind { two_body, j2, full };  // full: EGM96 36x36 rotating + Sun + Moon

struct ExperimentSpec {
  std::string id;     // short name used in tables and progress lines
  std::string title;  // what it is, for the report
  ForceModelKind model = ForceModelKind::full;
  int satellites = 2;
  double i_deg = 30.0;
  double epsilon = 1e-6;      // thruster acceleration, GM_E/R_E^2 (0: no thrust)
  bool one_thruster = false;  // only satellite 2 thrusts
  double duration_tu = 1e5;
  double sample_tu = 0.5;       // diagnostics (theta, e_k, etilde) every sample_tu
  double fine_sample_tu = 0.1;  // Hill-frame positions for the relative-orbit curves
  std::string method;           // integrator; empty: ff::default_integrator
  double tolerance = 1e-12;
};

// One relative orbit: satellite 2 in satellite 1's Hill frame over one orbital period centred on a
// maximum of |orbit-averaged theta|.
struct RelativeCurve {
  double t_centre_tu = 0.0;
  double theta_rad = 0.0;               // the orbit-averaged theta at the maximum
  std::vector<float> x_km, y_km, z_km;  // radial, along-track, cross-track
};

struct ExperimentResult {
  ExperimentSpec spec;
  std::string integrator;  // name of the method that ran
  std::string forces;      // description of the force model
  std::string status = "ok";
  std::uint64_t force_evaluations = 0, steps = 0;
  double wall_seconds = 0.0;       // only for timings.json (not deterministic)
  double a_km = 0.0;               // recipe semi-major axis of satellite 1
  double theta_dot0_rad_tu = 0.0;  // n2 - n1 at t = 0 (two-body mean motions)
  // Series every sample_tu: t, theta of pair (1,2), e_1, e_2, etilde_12, distance_12 (km).
  std::vector<double> t_tu, theta_rad, e1, e2, etilde, distance_km;
  std::vector<double> theta_avg_rad;  // theta averaged over one Keplerian period (NaN at the ends)
  std::vector<PairSummary> pairs;     // RunStatistics of `formflight run`
  std::vector<RelativeCurve> curves;  // two satellites: one per maximum of |averaged theta|
  // Three or more satellites: positions relative to the barycentre in the barycentre's co-rotating
  // frame (x radial, y along-track, z normal to the mean orbital plane; km),
  // snapshots[j][k] for snapshot j and satellite k, at snapshot_t_tu[j].
  std::vector<double> snapshot_t_tu;
  std::vector<std::vector<std::array<double, 3>>> snapshots;
  double out_of_plane_ratio = 0.0;                                // max |z| / max in-plane distance from the barycentre
  double pair_distance_min_km = 0.0, pair_distance_max_km = 0.0;  // over all pairs and samples
  double size_start_km = 0.0, size_end_km = 0.0;                  // mean pair distance over the first and last 1000 tu
  double theta_max_abs = 0.0;                                     // max |theta| of pair (1,2)
};

// Runs one experiment. progress(fraction in [0, 1]) is called now and then from this thread.
// stop_requested (if set) is polled every 100 fine samples; when it returns true the experiment
// ends early with status "interrupted" (its partial result is not meant to be used).
ExperimentResult run_experiment(const ExperimentSpec& spec, const std::function<void(double)>& progress,
                                const std::function<bool()>& stop_requested = {});

// The experiment list of `formflight paper` (quick: shorter spans, same experiments).
std::vector<ExperimentSpec> paper_experiments(bool quick);

// The simulation set-up of an experiment (forces, thrusters, the recipe's initial formation).
SimulationSetup experiment_setup(const ExperimentSpec& spec);

}  // namespace ff::paper

// The experiments of `formflight paper` (see paper_experiments.hpp and docs/PAPER.md).
#include "app/paper/paper_experiments.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "app/scenario/scenario_setup.hpp"
#include "sim/diagnostics/relative_motion.hpp"
#include "sim/formation.hpp"
#include "sim/kepler.hpp"
#include "sim/simulation.hpp"
#include "sim/units.hpp"

namespace ff::paper {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SimulationSetup make_setup_of(const ExperimentSpec& spec) {
  SimulationSetup s;
  switch (spec.model) {
    case ForceModelKind::two_body: s.gravity.kind = GravityKind::point; break;
    case ForceModelKind::j2: s.gravity.kind = GravityKind::j2; break;
    case ForceModelKind::full:
      // The paper's most complete model: EGM96 to degree and order 36, rotating with the Earth,
      // plus the Sun and the Moon (ERFA ephemerides) from the default epoch 2015-01-01 TT.
      s.gravity.kind = GravityKind::harmonics;
      s.gravity.field_path = (asset_directory() / "gravity" / "egm96_to36.gfc").string();
      s.gravity.degree = s.gravity.order = 36;
      s.gravity.sun = s.gravity.moon = true;
      break;
  }
  if (spec.epsilon > 0.0) s.thrust.terms = {{1.0, spec.epsilon}};  // R12 = eps Delta: constant repulsion
  s.thrust.coupling = ThrustCoupling::mean_direction;
  if (spec.one_thruster) s.thrust.has_thruster = {false, true};
  FormationRecipe recipe;  // a = 7000 km, delta_a = 1 km, e = 0.01, omega + 360/N deg, M - 360/N deg
  recipe.satellites = spec.satellites;
  recipe.i_deg = spec.i_deg;
  s.initial = build_formation(recipe);
  s.method = spec.method;
  s.options.tolerance = spec.tolerance;
  s.options.output_step_tu = spec.sample_tu;
  return s;
}

// Moving average of theta over `window` samples (odd), attributed to the window centre.
std::vector<double> orbit_average(const std::vector<double>& theta, std::size_t window) {
  std::vector<double> out(theta.size(), kNaN);
  if (window == 0 || theta.size() < window) return out;
  const std::size_t half = window / 2;
  double sum = 0.0;
  for (std::size_t k = 0; k < window; ++k) sum += theta[k];
  for (std::size_t c = half;; ++c) {
    out[c] = sum / static_cast<double>(window);
    if (c + half + 1 >= theta.size()) break;
    sum += theta[c + half + 1] - theta[c - half];
  }
  return out;
}

// The times (sample indices) of the maxima of |theta_avg|: one per half-swing, a half-swing
// ending where theta_avg changes sign by more than 10 % of its largest |value| (hysteresis
// against the small wiggles near zero). Only half-swings closed on both sides count.
std::vector<std::size_t> half_swing_maxima(const std::vector<double>& avg) {
  double largest = 0.0;
  for (double v : avg)
    if (std::isfinite(v)) largest = std::max(largest, std::abs(v));
  const double threshold = 0.1 * largest;
  std::vector<std::size_t> maxima;
  int sign = 0;
  bool opened = false;  // the current half-swing began with a sign change (not at the start)
  std::size_t best = 0;
  double best_abs = -1.0;
  for (std::size_t k = 0; k < avg.size(); ++k) {
    const double v = avg[k];
    if (!std::isfinite(v)) continue;
    const int s = v > threshold ? 1 : (v < -threshold ? -1 : 0);
    if (s != 0 && s != sign) {
      if (sign != 0 && opened) maxima.push_back(best);
      opened = sign != 0;
      sign = s;
      best_abs = -1.0;
    }
    if (sign != 0 && v * sign > best_abs) best_abs = v * sign, best = k;
  }
  return maxima;
}

// The co-rotating frame of the barycentre (position and velocity averaged over the satellites):
// its z axis is the normal of the formation's mean orbital plane, the paper's reference for Fig. 12.
HillFrame barycentre_frame(const FormationState& s) {
  Vec3 v = Vec3::Zero();
  for (const Vec3& vk : s.v) v += vk;
  return HillFrame::of(barycentre(s), v / static_cast<double>(s.size()));
}

}  // namespace

ExperimentResult run_experiment(const ExperimentSpec& spec, const std::function<void(double)>& progress,
                                const std::function<bool()>& stop_requested) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (!(spec.fine_sample_tu > 0.0) || !(spec.sample_tu >= spec.fine_sample_tu))
    throw std::invalid_argument("experiment " + spec.id + ": need 0 < fine_sample_tu <= sample_tu");
  const SimulationSetup setup = make_setup_of(spec);
  Simulation sim(setup);
  ExperimentResult out;
  out.spec = spec;
  out.integrator = std::string(sim.integrator_name());
  out.forces = sim.forces().description();
  const std::size_t n = setup.initial.size();
  const double a1 = semi_major_axis(setup.initial.r[0], setup.initial.v[0]);
  out.a_km = units::re_to_km(a1);
  out.theta_dot0_rad_tu = std::pow(semi_major_axis(setup.initial.r[1], setup.initial.v[1]), -1.5) - std::pow(a1, -1.5);
  const double orbit_tu = units::two_pi * std::pow(a1, 1.5);
  RunStatistics stats(n, orbit_tu, setup.thrust);

  const long long ratio = std::llround(spec.sample_tu / spec.fine_sample_tu);
  const long long fine_count = std::llround(spec.duration_tu / spec.fine_sample_tu);
  std::vector<float> hx, hy, hz;  // fine Hill-frame positions of satellite 2 (two satellites only)
  if (n == 2) hx.reserve(fine_count + 1), hy.reserve(fine_count + 1), hz.reserve(fine_count + 1);
  const long long snapshot_every = std::max(1LL, fine_count / 600);  // about 600 triangle snapshots
  const double size_window_tu = std::min(1000.0, 0.1 * spec.duration_tu);
  double size_start_sum = 0.0, size_end_sum = 0.0, max_z = 0.0, max_in_plane = 0.0;
  long long size_start_n = 0, size_end_n = 0;
  out.pair_distance_min_km = std::numeric_limits<double>::infinity();
  out.pair_distance_max_km = 0.0;

  for (long long k = 0; k <= fine_count; ++k) {
    if (stop_requested && k % 100 == 0 && stop_requested()) {
      out.status = "interrupted";
      return out;
    }
    // Time from the counter (no accumulated sum); the last sample exactly at the duration.
    const double t = k == fine_count ? spec.duration_tu : static_cast<double>(k) * spec.fine_sample_tu;
    const RunStatus status = sim.advance_to(t);
    if (status != RunStatus::ok) {
      out.status = std::string(to_string(status));
      break;
    }
    const FormationState& s = sim.state();
    if (n == 2) {
      const Vec3 h = HillFrame::of(s.r[0], s.v[0]).components(s.r[1] - s.r[0]);
      hx.push_back(static_cast<float>(units::re_to_km(h.x())));
      hy.push_back(static_cast<float>(units::re_to_km(h.y())));
      hz.push_back(static_cast<float>(units::re_to_km(h.z())));
    }
    if (n >= 3 && k % snapshot_every == 0) {
      out.snapshot_t_tu.push_back(t);
      std::vector<std::array<double, 3>> snap;
      const HillFrame frame = barycentre_frame(s);
      const Vec3 centre = barycentre(s);
      for (std::size_t j = 0; j < n; ++j) {
        const Vec3 p = frame.components(s.r[j] - centre);
        snap.push_back({units::re_to_km(p.x()), units::re_to_km(p.y()), units::re_to_km(p.z())});
      }
      out.snapshots.push_back(std::move(snap));
    }
    if (k % ratio != 0 && k != fine_count) continue;
    SampleDiagnostics d;
    try {
      d = diagnose(s);
    } catch (const std::domain_error&) {
      out.status = "hyperbolic";
      break;
    }
    stats.add(d);
    out.t_tu.push_back(t);
    out.theta_rad.push_back(d.pairs[0].theta_rad);
    out.e1.push_back(d.satellites[0].e);
    out.e2.push_back(d.satellites[1].e);
    out.etilde.push_back(d.pairs[0].etilde);
    out.distance_km.push_back(units::re_to_km(d.pairs[0].distance));
    out.theta_max_abs = std::max(out.theta_max_abs, std::abs(d.pairs[0].theta_rad));
    if (n >= 3) {
      double mean_pair = 0.0;
      int pairs = 0;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
          const double dist = units::re_to_km((s.r[j] - s.r[i]).norm());
          out.pair_distance_min_km = std::min(out.pair_distance_min_km, dist);
          out.pair_distance_max_km = std::max(out.pair_distance_max_km, dist);
          mean_pair += dist, ++pairs;
        }
      mean_pair /= pairs;
      if (t <= size_window_tu) size_start_sum += mean_pair, ++size_start_n;
      if (t >= spec.duration_tu - size_window_tu) size_end_sum += mean_pair, ++size_end_n;
      const HillFrame frame = barycentre_frame(s);
      const Vec3 centre = barycentre(s);
      for (std::size_t j = 0; j < n; ++j) {
        const Vec3 p = frame.components(s.r[j] - centre);
        max_z = std::max(max_z, std::abs(p.z()));
        max_in_plane = std::max(max_in_plane, std::hypot(p.x(), p.y()));
      }
    }
    if (progress && (k / ratio) % 2000 == 0) progress(t / spec.duration_tu);
  }
  out.pairs = stats.summarize();
  out.force_evaluations = sim.force_evaluations();
  out.steps = sim.steps();
  if (n >= 3) {
    out.out_of_plane_ratio = max_in_plane > 0.0 ? max_z / max_in_plane : kNaN;
    out.size_start_km = size_start_n ? size_start_sum / size_start_n : kNaN;
    out.size_end_km = size_end_n ? size_end_sum / size_end_n : kNaN;
  }

  // Orbit-averaged theta (window: the odd sample count nearest one Keplerian period).
  std::size_t window = static_cast<std::size_t>(std::llround(orbit_tu / spec.sample_tu));
  if (window % 2 == 0) ++window;
  out.theta_avg_rad = orbit_average(out.theta_rad, window);
  if (n == 2 && spec.epsilon > 0.0) {
    const long long half_orbit = std::llround(0.5 * orbit_tu / spec.fine_sample_tu);
    for (std::size_t m : half_swing_maxima(out.theta_avg_rad)) {
      const long long centre = static_cast<long long>(m) * ratio;
      // Two samples more than one period, so that the drawn orbit closes.
      if (centre - half_orbit < 0 || centre + half_orbit + 2 >= static_cast<long long>(hx.size())) continue;
      RelativeCurve c;
      c.t_centre_tu = out.t_tu[m];
      c.theta_rad = out.theta_avg_rad[m];
      for (long long j = centre - half_orbit; j <= centre + half_orbit + 2; ++j) {
        c.x_km.push_back(hx[j]);
        c.y_km.push_back(hy[j]);
        c.z_km.push_back(hz[j]);
      }
      out.curves.push_back(std::move(c));
    }
  }
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (progress) progress(1.0);
  return out;
}

SimulationSetup experiment_setup(const ExperimentSpec& spec) { return make_setup_of(spec); }

std::vector<ExperimentSpec> paper_experiments(bool quick) {
  // Full: the paper's 1e5 tu (2.6 years). Quick: 1e4 tu (3.4 months, about 14 theta periods),
  // long enough for Fig. 3's three months and for the period and etilde numbers.
  const double span = quick ? 1e4 : 1e5;
  std::vector<ExperimentSpec> list;
  auto add = [&](std::string id, std::string title, ForceModelKind model, double i_deg) -> ExperimentSpec& {
    ExperimentSpec e;
    e.id = std::move(id);
    e.title = std::move(title);
    e.model = model;
    e.i_deg = i_deg;
    e.duration_tu = span;
    list.push_back(e);
    return list.back();
  };
  // Longest first, so that two workers finish together.
  add("full_i30", "36x36 + Sun + Moon, two thrusters, i = 30 deg", ForceModelKind::full, 30.0);
  add("full_i30_one", "36x36 + Sun + Moon, one thruster (satellite 2), i = 30 deg", ForceModelKind::full, 30.0)
      .one_thruster = true;
  for (double i : {10.0, 50.0, 70.0, 90.0}) {
    const std::string deg = std::to_string(static_cast<int>(i));
    add("full_i" + deg, "36x36 + Sun + Moon, two thrusters, i = " + deg + " deg", ForceModelKind::full, i);
  }
  ExperimentSpec& none =
      add("full_i30_nothrust", "36x36 + Sun + Moon, no thrust, i = 30 deg", ForceModelKind::full, 30.0);
  none.epsilon = 0.0;
  none.duration_tu = quick ? 5e3 : 2e4;
  // The triangle: the paper does not state its force model; J2, as assets/scenarios/triangle.toml.
  ExperimentSpec& tri =
      add("triangle_j2", "three satellites, J2, mean-direction thrusters, i = 30 deg", ForceModelKind::j2, 30.0);
  tri.satellites = 3;
  add("j2_i30", "J2 only, two thrusters, i = 30 deg", ForceModelKind::j2, 30.0);
  add("twobody_i30", "two-body (point mass), two thrusters, i = 30 deg", ForceModelKind::two_body, 30.0);
  return list;
}

}  // namespace ff::paper

// The report's numbers (see paper_findings.hpp and docs/PAPER.md, which gives the reason for each
// tolerance).
#include "app/paper/paper_findings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "app/paper/paper_experiments.hpp"
#include "app/scenario/scenario_theory.hpp"
#include "sim/theory/theory.hpp"
#include "sim/units.hpp"

namespace ff::paper {
namespace {

std::string model_name(ForceModelKind m) {
  switch (m) {
    case ForceModelKind::two_body: return "two-body";
    case ForceModelKind::j2: return "J2";
    case ForceModelKind::full: return "36x36 + Sun + Moon";
  }
  return "?";
}

double variation(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  return (*hi - *lo) / mean;
}

// Tolerance of a row shown for contrast only: no bound, always "pass".
constexpr double kNoBound = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean_of(const std::vector<double>& v) {
  return v.empty() ? std::numeric_limits<double>::quiet_NaN()
                   : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

bool within(double ours, double reference, double tolerance, bool relative) {
  if (!std::isfinite(ours) || !std::isfinite(reference)) return false;
  const double bound = relative ? tolerance * std::abs(reference) : tolerance;
  return std::abs(ours - reference) <= bound;
}

Comparison compare(std::string quantity, std::string paper_text, double reference, double ours, double tolerance,
                   bool relative, std::string tolerance_reason, std::string basis) {
  Comparison c;
  c.quantity = std::move(quantity);
  c.paper_text = std::move(paper_text);
  c.reference = reference;
  c.ours = ours;
  c.difference = relative ? ours / reference - 1.0 : ours - reference;
  c.tolerance = tolerance;
  c.relative = relative;
  c.pass = within(ours, reference, tolerance, relative);
  c.tolerance_reason = std::move(tolerance_reason);
  c.basis = std::move(basis);
  return c;
}

const ExperimentResult& find_result(const std::vector<ExperimentResult>& results, const std::string& id) {
  for (const ExperimentResult& r : results)
    if (r.spec.id == id) return r;
  throw std::out_of_range("no experiment '" + id + "'");
}

std::string basis_of(const ExperimentResult& r) {
  char text[200];
  std::snprintf(text, sizeof text, "%s: %s, tolerance %.0e, %s, %.0f tu", r.spec.id.c_str(), r.integrator.c_str(),
                r.spec.tolerance, model_name(r.spec.model).c_str(), r.spec.duration_tu);
  return text;
}

std::vector<Comparison> paper_comparisons(const std::vector<ExperimentResult>& results) {
  std::vector<Comparison> rows;
  const std::string quadrature = "trapezoid quadrature over w (sim/theory/theory.cpp), converged to 1e-15";
  const std::string rounding = "the paper rounds to 4 significant digits (half a unit in the last place)";
  rows.push_back(compare("<Delta>/(a etilde) at theta = 0", "1.542", 1.542, theory::mean_delta_coeff(), 5e-4, false,
                         rounding, quadrature));
  rows.push_back(compare("theta^2/etilde coefficient of <Delta>/a", "0.1426", 0.1426, theory::theta2_coeff(), 5e-5,
                         false, rounding, quadrature));
  rows.push_back(compare("theta'' coefficient (theta'' = -c eps theta/(a etilde))", "1.711", 1.711,
                         theory::theta_ddot_coeff(), 5e-4, false, rounding, quadrature));

  const ExperimentResult& two_body = find_result(results, "twobody_i30");
  const ExperimentResult& j2 = find_result(results, "j2_i30");
  const ExperimentResult& full = find_result(results, "full_i30");
  const ExperimentResult& one = find_result(results, "full_i30_one");
  const ExperimentResult& none = find_result(results, "full_i30_nothrust");
  const ExperimentResult& tri = find_result(results, "triangle_j2");
  const PairSummary& p2b = two_body.pairs.front();
  const PairSummary& pj2 = j2.pairs.front();
  const PairSummary& pfull = full.pairs.front();
  const PairSummary& pone = one.pairs.front();
  const double a_re = units::km_to_re(p2b.a_mean_km);
  const double eps = two_body.spec.epsilon;

  // The coefficient 1.711 as the two-body run measures it: omega^2 a etilde / eps.
  const double omega_2b = units::two_pi / p2b.theta_period_tu;
  rows.push_back(compare("1.711 measured: (2 pi/P)^2 a etilde/eps, two-body run", "1.711", 1.711,
                         omega_2b * omega_2b * a_re * p2b.etilde_mean / eps, 0.10, true,
                         "the period agrees to a few percent (paper, Fig. 4), omega^2 to twice that",
                         basis_of(two_body)));
  // <Delta> of the run against a (1.542 etilde + 0.1426 <theta^2>/etilde) with the run's etilde and theta.
  double theta2 = 0.0;
  for (double t : two_body.theta_rad) theta2 += t * t;
  theta2 /= static_cast<double>(two_body.theta_rad.size());
  const double predicted_delta_km = p2b.a_mean_km * (theory::mean_delta_coeff() * p2b.etilde_mean +
                                                     theory::theta2_coeff() * theta2 / p2b.etilde_mean);
  rows.push_back(compare("<Delta> (km): a (1.542 etilde + 0.1426 <theta^2>/etilde) vs two-body run", "1.542, 0.1426",
                         predicted_delta_km, mean_of(two_body.distance_km), 0.03, true,
                         "second order in theta and etilde (paper: valid to O(theta^2)); theta ~ etilde here",
                         basis_of(two_body)));

  const std::string few = "\"the differences in the period length are only a few percent\" (Fig. 4): 5 %";
  rows.push_back(compare(
      "theta period (tu), analytic (a = 7000 km, etilde = 0.02, eps = 1e-6)", "eq. (thetaeqs)",
      theory::theta_period_tu_km(7000.0, 0.02, std::vector<PowerTerm>{{1.0, 1e-6}}, theory::kBothThrustersFactor),
      p2b.theta_period_analytic_tu, 0.02, true, "the runs' mean a and etilde differ from 7000 km and 0.02 by under 1 %",
      "analytic, with the two-body run's mean a and etilde"));
  for (const ExperimentResult* r : {&two_body, &j2, &full}) {
    const PairSummary& p = r->pairs.front();
    rows.push_back(compare("theta period (tu), " + model_name(r->spec.model) + " vs analytic", "a few percent",
                           p.theta_period_analytic_tu, p.theta_period_tu, 0.05, true, few, basis_of(*r)));
  }
  // Beyond the paper: the prediction from the initial states (docs/THEORY.md), one row per model, with
  // the paper's harmonic value beside it.
  for (const ExperimentResult* r : {&two_body, &j2, &full, &one}) {
    const PairSummary& p = r->pairs.front();
    const theory::ThetaPrediction prediction = predict_setup_theta(experiment_setup(r->spec));
    char harmonic[96];
    std::snprintf(harmonic, sizeof harmonic, "harmonic %.1f tu (%+.1f %%)", p.theta_period_analytic_tu,
                  100.0 * (p.theta_period_analytic_tu / p.theta_period_tu - 1.0));
    rows.push_back(compare(
        "theta period (tu), " + model_name(r->spec.model) + (r->spec.one_thruster ? ", one thruster" : "") +
            ": prediction from the initial states vs run",
        harmonic, p.theta_period_tu, prediction.valid ? prediction.period_tu : std::numeric_limits<double>::quiet_NaN(),
        0.005, true, "docs/THEORY.md: mean elements, energy integral, anharmonic period; 0.5 % (grid: 0.04 %)",
        basis_of(*r)));
  }
  rows.push_back(compare("theta period, 36x36 + Sun + Moon vs J2", "same within plotting precision (Fig. 2)",
                         pj2.theta_period_tu, pfull.theta_period_tu, 0.01, true,
                         "Fig. 2: the curves agree to the plot's precision, about 1 %", basis_of(full)));
  rows.push_back(compare("theta period, 36x36 + Sun + Moon vs two-body", "a few percent (Figs. 3, 4)",
                         p2b.theta_period_tu, pfull.theta_period_tu, 0.05, true, few, basis_of(full)));

  rows.push_back(compare("theta period ratio, one thruster / two", "sqrt 2 (theory; Fig. 10: similar motion)",
                         std::sqrt(2.0), pone.theta_period_tu / pfull.theta_period_tu, 0.10, true,
                         "sqrt 2 is the harmonic theory's (factor 3 against 6), the paper states no number; the "
                         "one-thruster theory is the cruder one (its period is 8 % long in the full run): 10 %",
                         basis_of(one)));
  rows.push_back(compare("theta period (tu), one thruster vs analytic (omega^2 factor 3)", "not stated",
                         pone.theta_period_analytic_tu, pone.theta_period_tu, kNoBound, true,
                         "shown to mark where the one-thruster theory ends (no bound)", basis_of(one)));
  rows.push_back(compare("theta amplitude ratio, one thruster / two", "sqrt 2 (theory: amplitude theta'(0)/omega)",
                         std::sqrt(2.0), pone.theta_amplitude_rad / pfull.theta_amplitude_rad, 0.10, true,
                         "amplitudes of the orbit-averaged theta; they carry a slow modulation, so twice the period's",
                         basis_of(one)));

  // Fig. 11: the motion out of satellite 1's osculating plane against the along-track motion.
  double max_z = 0.0, max_y = 0.0;
  for (const RelativeCurve& c : full.curves)
    for (std::size_t j = 0; j < c.z_km.size(); ++j)
      max_z = std::max(max_z, std::abs(static_cast<double>(c.z_km[j]))),
      max_y = std::max(max_y, std::abs(static_cast<double>(c.y_km[j])));
  rows.push_back(compare("pair: max |cross-track| / max |along-track| on the Fig. 8-11 curves",
                         "xz-motion very small compared with xy (Fig. 11)", 0.0, max_y > 0.0 ? max_z / max_y : kNaN,
                         0.05, false, "\"very small\": under 5 %", basis_of(full)));

  const double etilde_var = variation(full.etilde);
  const double e1_var = variation(full.e1);
  rows.push_back(compare("etilde (max - min)/mean, 36x36 + Sun + Moon", "almost constant (Fig. 6)", 0.0, etilde_var,
                         0.05, false, "\"almost constant\": within 5 % of its mean", basis_of(full)));
  rows.push_back(compare("e_1 (max - min)/mean, same run", "fluctuates considerably (Fig. 6)", 0.0, e1_var, kNoBound,
                         false, "shown for contrast (no bound)", basis_of(full)));

  rows.push_back(compare("triangle: mean pair distance, end / start", "same configuration after 2.6 years (Fig. 12)",
                         1.0, tri.size_end_km / tri.size_start_km, 0.10, true,
                         "\"keep the same configuration\": within 10 %", basis_of(tri)));
  rows.push_back(compare("triangle: max |z| / max in-plane distance from the barycentre", "<= 1 %", 0.0,
                         tri.out_of_plane_ratio, 0.01, false, "the paper's bound, 1 %", basis_of(tri)));

  rows.push_back(compare("max |theta| (rad), eps = 1e-6 g over the run, 36x36 + Sun + Moon",
                         "1e-6 g is enough for years (abstract)", 0.0, full.theta_max_abs, 0.1, false,
                         "bounded: |theta| <= 0.1 rad (5 etilde) for the whole run", basis_of(full)));
  rows.push_back(compare("max separation (km), no thrust / eps = 1e-6 g", "the thrust is needed", 1.0,
                         none.pairs.front().distance_max_km / pfull.distance_max_km, kNoBound, false,
                         "shown for contrast (no bound): without thrust theta drifts at theta'(0)", basis_of(none)));
  return rows;
}

std::vector<InclinationRow> inclination_table(const std::vector<ExperimentResult>& results) {
  std::vector<InclinationRow> rows;
  for (const char* id : {"full_i10", "full_i30", "full_i50", "full_i70", "full_i90"}) {
    const ExperimentResult& r = find_result(results, id);
    const PairSummary& p = r.pairs.front();
    rows.push_back({r.spec.i_deg, r.status, p.theta_period_tu, p.theta_period_analytic_tu,
                    p.theta_period_tu / p.theta_period_analytic_tu - 1.0, p.theta_amplitude_rad, r.theta_max_abs,
                    p.etilde_mean, variation(r.etilde), p.distance_min_km, p.distance_max_km, basis_of(r)});
  }
  return rows;
}

}  // namespace ff::paper

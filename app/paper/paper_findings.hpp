#pragma once
// The numbers of the report: every value the paper states or implies, this tool's value, the
// difference, and whether it lies within a stated tolerance. Deterministic (no wall times).
#include <string>
#include <vector>

#include "app/paper/paper_experiments.hpp"

namespace ff::paper {

// |ours - reference| <= tolerance, with relative tolerances applied to |reference|. NaN fails.
bool within(double ours, double reference, double tolerance, bool relative);

struct Comparison {
  std::string quantity;    // what is compared
  std::string paper_text;  // the paper's statement ("1.542", "a few percent", ...)
  double reference = 0.0;  // the number compared against
  double ours = 0.0;
  double difference = 0.0;  // ours - reference (relative when `relative`)
  double tolerance = 0.0;
  bool relative = false;
  bool pass = false;
  std::string tolerance_reason;
  std::string basis;  // experiment, integrator and tolerance behind `ours`
};

struct InclinationRow {
  double i_deg;
  std::string status;
  double period_tu, period_analytic_tu, period_difference;  // relative
  double amplitude_rad, theta_max_abs_rad;
  double etilde_mean, etilde_variation;  // (max - min) / mean
  double distance_min_km, distance_max_km;
  std::string basis;
};

// Builds a Comparison: fills difference and pass with `within`.
Comparison compare(std::string quantity, std::string paper_text, double reference, double ours, double tolerance,
                   bool relative, std::string tolerance_reason, std::string basis);

// Looks an experiment up by id; throws std::out_of_range when absent.
const ExperimentResult& find_result(const std::vector<ExperimentResult>& results, const std::string& id);

// "gauss_jackson8, tolerance 1e-12, 36x36 + Sun + Moon, 1e5 tu".
std::string basis_of(const ExperimentResult& r);

std::vector<Comparison> paper_comparisons(const std::vector<ExperimentResult>& results);
std::vector<InclinationRow> inclination_table(const std::vector<ExperimentResult>& results);

}  // namespace ff::paper

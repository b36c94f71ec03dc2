#pragma once
// The paper's twelve figures as PlotSpecs, built from the experiment results (and, for Figs. 1
// and 7, from two-body formulae and the averaged theory). Deterministic: no times or dates drawn.
#include <vector>

#include "app/paper/paper_experiments.hpp"
#include "app/paper/paper_plot.hpp"

namespace ff::paper {

// Figures fig01 ... fig12 with their captions. Throws std::out_of_range when an experiment of
// paper_experiments() is missing from `results`.
std::vector<Figure> paper_figures(const std::vector<ExperimentResult>& results);

}  // namespace ff::paper

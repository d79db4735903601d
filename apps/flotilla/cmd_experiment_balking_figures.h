// The figure half of `flotilla experiment balking`: computes thesis Figs. 6.1-6.16 with
// queueing::FigureLab and writes, per figure, fig6_N.csv (what is drawn), fig6_N.png / .svg
// (learning curves as mean +- SEM bands, bars with SEM error bars), fig6_N_runs.csv for the bar
// figures, and a Markdown section with our values beside the thesis' claims and the orderings.
#pragma once

#include <string>
#include <vector>

#include "engine/queueing/learners/balking_figures.h"

namespace flotilla::cli {

// Writes the figures `ids` into `out` and returns their Markdown report. Throws LoadError (a
// Q-table file that does not match) and std::runtime_error (a file that cannot be written).
std::string write_balking_figures(queueing::FigureLab& lab, const std::vector<std::string>& ids,
                                  int block, const std::string& out);

}  // namespace flotilla::cli

// The accuracy evaluation's output: tables as text, one JSON object, and the plot of error
// against jitter (every setting of each filter, and its Pareto front).
#pragma once

#include <cstdio>
#include <vector>

#include "suitkf/evaluation/accuracy_bench.hpp"
#include "suitkf/plot/svg_plot.hpp"

namespace suitkf::evaluation {

void print_accuracy_text(const AccuracyReport& r, std::FILE* out);
void print_accuracy_json(const AccuracyReport& r, std::FILE* out);
// One plot per noise level: overall joint-angle error against log10 jitter.
std::vector<plot::Plot> accuracy_plots(const AccuracyReport& r);

}  // namespace suitkf::evaluation

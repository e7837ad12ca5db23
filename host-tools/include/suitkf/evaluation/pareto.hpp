// Comparing tuned filters at equal jitter: each filter's grid of settings gives points
// (jitter, error); its Pareto front holds the settings no other setting beats on both; the
// filter's error at a given jitter is read off the front by linear interpolation between the two
// settings that bracket it.
#pragma once

#include <string>
#include <vector>

#include "suitkf/evaluation/accuracy_metrics.hpp"

namespace suitkf::evaluation {

struct GridPoint {
  std::string params;  // e.g. "min_cutoff 1 Hz, beta 0.3"
  AccuracyFigures fig;
  int id = -1;  // the caller's index of the setting
};

// The non-dominated points by (jitter, overall error), ascending in jitter (so descending in
// error). Points with a non-finite jitter or error are dropped.
std::vector<GridPoint> pareto_front(const std::vector<GridPoint>& points);

// Every figure interpolated linearly in jitter between the front's two points around `jitter`
// (*between names them); above the front's largest jitter, its last (lowest-error) point, whose
// jitter is lower: the best the filter does at no more jitter. False below the front's range.
bool at_jitter(const std::vector<GridPoint>& front, double jitter, AccuracyFigures* out,
               std::string* between);

// The front point whose jitter is nearest `jitter` in ratio (a concrete setting to reuse).
const GridPoint* nearest_in_jitter(const std::vector<GridPoint>& front, double jitter);

}  // namespace suitkf::evaluation

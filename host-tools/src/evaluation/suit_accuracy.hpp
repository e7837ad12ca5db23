// The real 16-IMU suit recording (data/suit) through every filter: no ground truth, so jitter,
// DOF and range violations before and after, and the cost per frame. Internal to the evaluation.
#pragma once

#include <string>
#include <vector>

#include "filter_grid.hpp"
#include "suitkf/evaluation/accuracy_bench.hpp"

namespace suitkf::evaluation {

// The baselines' settings chosen on the CMU clips (nearest our filter's jitter there).
struct SuitPicks {
  FilterSetting one_euro, slerp, butterworth;
};

bool run_suit_accuracy(const std::string& data_dir, const std::vector<FilterSetting>& grid,
                       const SuitPicks& picks, bool quick, std::vector<SuitRow>* rows, int* frames,
                       std::string* error);

}  // namespace suitkf::evaluation

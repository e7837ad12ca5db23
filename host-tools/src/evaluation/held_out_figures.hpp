// Issue 16's protocol on a noise level's per-clip sums: ours' causal, smoother and gyro rows
// each get the setting whose worst clip of the other subjects comes closest to the goals (30 %
// below the baseline, One Euro or the Butterworth, at equal jitter, and below the input), and
// are reported on this subject's clips. Internal to the evaluation.
#pragma once

#include <string>
#include <vector>

#include "filter_grid.hpp"
#include "suitkf/evaluation/accuracy_bench.hpp"
#include "suitkf/evaluation/leave_one_subject_out.hpp"

namespace suitkf::evaluation {

HeldOutResult held_out_figures(const std::vector<FilterSetting>& grid,
                               const std::vector<ClipSums>& clips,
                               const std::vector<std::string>& joint_names);

}  // namespace suitkf::evaluation

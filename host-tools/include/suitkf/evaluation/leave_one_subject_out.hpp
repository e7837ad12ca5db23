// Choosing a filter's setting leave-one-subject-out (issue 16): the figures reported for a
// subject come from the setting that scored best on the clips of every other subject, so no
// figure is measured on the clips it was tuned on.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "suitkf/evaluation/accuracy_metrics.hpp"

namespace suitkf::evaluation {

// One clip's sums for every setting of the grid (the same grid for every clip).
struct ClipSums {
  std::string clip;
  int subject = -1;
  std::vector<AccuracySums> settings;
};

// Per setting, the sums pooled over the clips `keep` accepts.
std::vector<AccuracySums> pool_clips(const std::vector<ClipSums>& clips,
                                     const std::function<bool(const ClipSums&)>& keep);
// The same over a list of clips.
std::vector<AccuracySums> pool_clips(const std::vector<const ClipSums*>& clips);

// The distinct subjects, ascending.
std::vector<int> subjects_of(const std::vector<ClipSums>& clips);

// A setting's score on the training clips (higher is better); a non-finite score rules it out.
using SettingScore =
    std::function<double(const std::vector<const ClipSums*>& training, int setting)>;

// The candidate with the best score on the clips of every subject but `held_out_subject`; the
// score is never given that subject's clips. -1 when no other subject has clips or no candidate
// scores finitely.
int choose_leaving_out(const std::vector<ClipSums>& clips, int held_out_subject,
                       const std::vector<int>& candidates, const SettingScore& score);

}  // namespace suitkf::evaluation

#include "suitkf/evaluation/leave_one_subject_out.hpp"

#include <algorithm>
#include <cmath>

namespace suitkf::evaluation {

std::vector<AccuracySums> pool_clips(const std::vector<ClipSums>& clips,
                                     const std::function<bool(const ClipSums&)>& keep) {
  std::vector<AccuracySums> pooled;
  for (const ClipSums& c : clips) {
    if (!keep(c)) continue;
    if (pooled.size() < c.settings.size()) pooled.resize(c.settings.size());
    for (size_t s = 0; s < c.settings.size(); ++s) pooled[s].add(c.settings[s]);
  }
  return pooled;
}

std::vector<int> subjects_of(const std::vector<ClipSums>& clips) {
  std::vector<int> out;
  for (const ClipSums& c : clips)
    if (std::find(out.begin(), out.end(), c.subject) == out.end()) out.push_back(c.subject);
  std::sort(out.begin(), out.end());
  return out;
}

int choose_leaving_out(const std::vector<ClipSums>& clips, int held_out_subject,
                       const std::vector<int>& candidates, const SettingScore& score) {
  const std::vector<AccuracySums> training = pool_clips(
      clips, [held_out_subject](const ClipSums& c) { return c.subject != held_out_subject; });
  if (training.empty()) return -1;
  int best = -1;
  double best_score = 0;
  for (int s : candidates) {
    if (s < 0 || size_t(s) >= training.size()) continue;
    const double v = score(training, s);
    if (!std::isfinite(v)) continue;
    if (best < 0 || v > best_score) best = s, best_score = v;
  }
  return best;
}

}  // namespace suitkf::evaluation

#include "suitkf/evaluation/leave_one_subject_out.hpp"

#include <algorithm>
#include <cmath>

namespace suitkf::evaluation {

std::vector<AccuracySums> pool_clips(const std::vector<ClipSums>& clips,
                                     const std::function<bool(const ClipSums&)>& keep) {
  std::vector<const ClipSums*> kept;
  for (const ClipSums& c : clips)
    if (keep(c)) kept.push_back(&c);
  return pool_clips(kept);
}

std::vector<int> subjects_of(const std::vector<ClipSums>& clips) {
  std::vector<int> out;
  for (const ClipSums& c : clips)
    if (std::find(out.begin(), out.end(), c.subject) == out.end()) out.push_back(c.subject);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<AccuracySums> pool_clips(const std::vector<const ClipSums*>& clips) {
  std::vector<AccuracySums> pooled;
  for (const ClipSums* c : clips) {
    if (pooled.size() < c->settings.size()) pooled.resize(c->settings.size());
    for (size_t s = 0; s < c->settings.size(); ++s) pooled[s].add(c->settings[s]);
  }
  return pooled;
}

int choose_leaving_out(const std::vector<ClipSums>& clips, int held_out_subject,
                       const std::vector<int>& candidates, const SettingScore& score) {
  std::vector<const ClipSums*> training;
  for (const ClipSums& c : clips)
    if (c.subject != held_out_subject) training.push_back(&c);
  if (training.empty()) return -1;
  int best = -1;
  double best_score = 0;
  for (int s : candidates) {
    bool present = s >= 0;
    for (const ClipSums* c : training) present = present && size_t(s) < c->settings.size();
    if (!present) continue;
    const double v = score(training, s);
    if (!std::isfinite(v)) continue;
    if (best < 0 || v > best_score) best = s, best_score = v;
  }
  return best;
}

}  // namespace suitkf::evaluation

#include "held_out_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "suitkf/evaluation/pareto.hpp"

namespace suitkf::evaluation {
namespace {

constexpr double kGoalPct = 30.0;
constexpr double kStartGoalFrames = 5.0;
constexpr double kWorstGoalDeg = 45.0;

std::vector<int> members(const std::vector<FilterSetting>& grid, Family f) {
  std::vector<int> out;
  for (size_t s = 0; s < grid.size(); ++s)
    if (grid[s].family == f) out.push_back(int(s));
  return out;
}

std::vector<GridPoint> front_of(const std::vector<FilterSetting>& grid,
                                const std::vector<AccuracySums>& sums,
                                const std::vector<int>& ids) {
  std::vector<GridPoint> points;
  for (int s : ids)
    points.push_back(GridPoint{grid[size_t(s)].params, summarize(sums[size_t(s)]), s});
  return pareto_front(points);
}

// Ours against a baseline family at ours' jitter.
struct Rival {
  Family ours, baseline;
};

HeldOutFigure compare(const AccuracyFigures& ours, const std::vector<GridPoint>& baseline_front,
                      const std::string& params) {
  HeldOutFigure h;
  h.available = true;
  h.params = params;
  h.ours = ours;
  std::string between;
  h.baseline_available = at_jitter(baseline_front, ours.jitter_deg_s2, &h.baseline, &between);
  h.gain_pct = h.baseline_available
                   ? 100.0 * (1.0 - ours.error_deg[kAll] / h.baseline.error_deg[kAll])
                   : std::numeric_limits<double>::quiet_NaN();
  return h;
}

// The goals are the criterion, on every clip: a training clip's margin is the lesser of its gain
// over the baseline at equal jitter beyond kGoalPct and its error below the input `raw` (both in
// percent); a setting scores its worst training clip's margin.
SettingScore goal_margin(const std::vector<FilterSetting>& grid, const std::vector<int>& baseline,
                         int raw) {
  return [&grid, baseline, raw](const std::vector<const ClipSums*>& training, int s) {
    double worst = std::numeric_limits<double>::infinity();
    for (const ClipSums* c : training) {
      const AccuracyFigures f = summarize(c->settings[size_t(s)]);
      AccuracyFigures b;
      std::string between;
      if (!at_jitter(front_of(grid, c->settings, baseline), f.jitter_deg_s2, &b, &between))
        return -std::numeric_limits<double>::infinity();
      double margin = 100.0 * (1.0 - f.error_deg[kAll] / b.error_deg[kAll]) - kGoalPct;
      if (raw >= 0) {
        const double input = summarize(c->settings[size_t(raw)]).error_deg[kAll];
        margin = std::min(margin, 100.0 * (1.0 - f.error_deg[kAll] / input));
      }
      worst = std::min(worst, margin);
    }
    return worst;
  };
}

void count_goals(const HeldOutClip& row, HeldOutResult* r) {
  const bool ok = row.causal.available;
  r->causal_goal += ok && row.causal.gain_pct >= kGoalPct ? 1 : 0;
  r->smoother_goal += row.smoother.available && row.smoother.gain_pct >= kGoalPct ? 1 : 0;
  r->not_worse_than_input +=
      ok && row.causal.ours.error_deg[kAll] <= row.input.error_deg[kAll] ? 1 : 0;
  r->start_goal += ok && row.causal.ours.start_recovery_frames <= kStartGoalFrames ? 1 : 0;
  r->no_45 += ok && row.causal.ours.worst_where_input_ok_deg <= kWorstGoalDeg ? 1 : 0;
}

std::string joint_name(const std::vector<std::string>& names, const HeldOutFigure& causal) {
  const int j = causal.ours.worst_joint;
  return causal.available && j >= 0 && size_t(j) < names.size() ? names[size_t(j)] : "";
}

}  // namespace

HeldOutResult held_out_figures(const std::vector<FilterSetting>& grid,
                               const std::vector<ClipSums>& clips,
                               const std::vector<std::string>& joint_names) {
  HeldOutResult r;
  const std::vector<int> subjects = subjects_of(clips);
  constexpr int kRivals = 3;
  const Rival rivals[kRivals] = {{Family::kOurs, Family::kOneEuro},
                                 {Family::kOursSmoother, Family::kButterworth},
                                 {Family::kOursGyro, Family::kOneEuro}};
  const std::vector<int> raws = members(grid, Family::kRaw);
  const int raw = raws.empty() ? -1 : raws[0];
  // choice[rival][subject]: the setting chosen without that subject's clips (-1: none).
  std::map<int, int> choice[kRivals];
  for (int k = 0; k < kRivals; ++k) {
    const std::vector<int> candidates = members(grid, rivals[k].ours);
    const SettingScore score = goal_margin(grid, members(grid, rivals[k].baseline), raw);
    for (int subject : subjects)
      choice[k][subject] =
          candidates.empty() ? -1 : choose_leaving_out(clips, subject, candidates, score);
  }
  // Each clip with its subject's choices; the pooled row sums them.
  AccuracySums pooled_ours[kRivals];
  bool pooled_ok[kRivals] = {true, true, true};
  for (const ClipSums& c : clips) {
    HeldOutClip row;
    row.clip = c.clip;
    row.subject = c.subject;
    if (raw >= 0) row.input = summarize(c.settings[size_t(raw)]);
    HeldOutFigure* figures[kRivals] = {&row.causal, &row.smoother, &row.gyro};
    for (int k = 0; k < kRivals; ++k) {
      const int s = choice[k][c.subject];
      if (s < 0) {
        pooled_ok[k] = false;
        continue;
      }
      *figures[k] = compare(summarize(c.settings[size_t(s)]),
                            front_of(grid, c.settings, members(grid, rivals[k].baseline)),
                            grid[size_t(s)].params);
      pooled_ours[k].add(c.settings[size_t(s)]);
    }
    row.worst_joint = joint_name(joint_names, row.causal);
    count_goals(row, &r);
    r.clips.push_back(row);
  }
  r.pooled.clip = "all clips";
  const std::vector<AccuracySums> all = pool_clips(clips, [](const ClipSums&) { return true; });
  if (raw >= 0 && !all.empty()) r.pooled.input = summarize(all[size_t(raw)]);
  HeldOutFigure* figures[kRivals] = {&r.pooled.causal, &r.pooled.smoother, &r.pooled.gyro};
  for (int k = 0; k < kRivals; ++k) {
    if (!pooled_ok[k] || clips.empty()) continue;
    std::string params;
    for (int subject : subjects) {
      const int s = choice[k][subject];
      params += (params.empty() ? "" : "; ") + std::string("subject ") + std::to_string(subject) +
                ": " + grid[size_t(s)].params;
    }
    *figures[k] = compare(summarize(pooled_ours[k]),
                          front_of(grid, all, members(grid, rivals[k].baseline)), params);
  }
  r.pooled.worst_joint = joint_name(joint_names, r.pooled.causal);
  return r;
}

}  // namespace suitkf::evaluation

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

}  // namespace

HeldOutResult held_out_figures(const std::vector<FilterSetting>& grid,
                               const std::vector<ClipSums>& clips,
                               const std::vector<std::string>& joint_names) {
  HeldOutResult r;
  const std::vector<int> subjects = subjects_of(clips);
  const Rival rivals[3] = {{Family::kOurs, Family::kOneEuro},
                           {Family::kOursSmoother, Family::kButterworth},
                           {Family::kOursGyro, Family::kOneEuro}};
  const int raw = members(grid, Family::kRaw).empty() ? -1 : members(grid, Family::kRaw)[0];
  // choice[rival][subject]: the setting chosen without that subject's clips.
  std::map<int, int> choice[3];
  for (int k = 0; k < 3; ++k) {
    const std::vector<int> candidates = members(grid, rivals[k].ours);
    const std::vector<int> baseline = members(grid, rivals[k].baseline);
    // The goals are the criterion, on every clip: each training clip's margin is the lesser of
    // its gain over the baseline at equal jitter beyond kGoalPct and its error below the input
    // (both in percent); the setting whose worst training clip has the largest margin wins.
    const SettingScore score = [&](const std::vector<const ClipSums*>& training, int s) {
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
    for (int subject : subjects)
      choice[k][subject] =
          candidates.empty() ? -1 : choose_leaving_out(clips, subject, candidates, score);
  }
  // Each clip with its subject's choices; the pooled row sums them.
  std::vector<AccuracySums> pooled_ours[3];
  for (auto& p : pooled_ours) p.assign(1, AccuracySums{});
  bool pooled_ok[3] = {true, true, true};
  std::string pooled_params[3];
  const std::vector<AccuracySums> all = pool_clips(clips, [](const ClipSums&) { return true; });
  for (const ClipSums& c : clips) {
    HeldOutClip row;
    row.clip = c.clip;
    row.subject = c.subject;
    if (raw >= 0) row.input = summarize(c.settings[size_t(raw)]);
    HeldOutFigure* figures[3] = {&row.causal, &row.smoother, &row.gyro};
    for (int k = 0; k < 3; ++k) {
      const int s = choice[k][c.subject];
      if (s < 0) {
        pooled_ok[k] = false;
        continue;
      }
      *figures[k] = compare(summarize(c.settings[size_t(s)]),
                            front_of(grid, c.settings, members(grid, rivals[k].baseline)),
                            grid[size_t(s)].params);
      pooled_ours[k][0].add(c.settings[size_t(s)]);
    }
    const int wj = row.causal.ours.worst_joint;
    if (wj >= 0 && size_t(wj) < joint_names.size()) row.worst_joint = joint_names[size_t(wj)];
    r.causal_goal += row.causal.available && row.causal.gain_pct >= kGoalPct ? 1 : 0;
    r.smoother_goal += row.smoother.available && row.smoother.gain_pct >= kGoalPct ? 1 : 0;
    r.not_worse_than_input +=
        row.causal.available && row.causal.ours.error_deg[kAll] <= row.input.error_deg[kAll] ? 1
                                                                                             : 0;
    r.start_goal +=
        row.causal.available && row.causal.ours.start_recovery_frames <= kStartGoalFrames ? 1 : 0;
    r.no_45 +=
        row.causal.available && row.causal.ours.worst_where_input_ok_deg <= kWorstGoalDeg ? 1 : 0;
    r.clips.push_back(row);
  }
  for (int subject : subjects) {
    for (int k = 0; k < 3; ++k) {
      const int s = choice[k][subject];
      if (!pooled_params[k].empty()) pooled_params[k] += "; ";
      pooled_params[k] += "subject " + std::to_string(subject) + ": " +
                          (s < 0 ? std::string("none") : grid[size_t(s)].params);
    }
  }
  r.pooled.clip = "all clips";
  if (raw >= 0) r.pooled.input = summarize(all[size_t(raw)]);
  HeldOutFigure* figures[3] = {&r.pooled.causal, &r.pooled.smoother, &r.pooled.gyro};
  for (int k = 0; k < 3; ++k)
    if (pooled_ok[k] && !clips.empty())
      *figures[k] =
          compare(summarize(pooled_ours[k][0]),
                  front_of(grid, all, members(grid, rivals[k].baseline)), pooled_params[k]);
  const int wj = r.pooled.causal.ours.worst_joint;
  if (r.pooled.causal.available && wj >= 0 && size_t(wj) < joint_names.size())
    r.pooled.worst_joint = joint_names[size_t(wj)];
  return r;
}

}  // namespace suitkf::evaluation

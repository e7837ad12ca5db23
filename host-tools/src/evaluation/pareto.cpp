#include "suitkf/evaluation/pareto.hpp"

#include <algorithm>
#include <cmath>

namespace suitkf::evaluation {
namespace {

double lerp(double a, double b, double t) { return a + (b - a) * t; }

AccuracyFigures lerp(const AccuracyFigures& a, const AccuracyFigures& b, double t) {
  AccuracyFigures f;
  for (int g = 0; g < kGroupCount; ++g) f.error_deg[g] = lerp(a.error_deg[g], b.error_deg[g], t);
  f.jitter_deg_s2 = lerp(a.jitter_deg_s2, b.jitter_deg_s2, t);
  f.lag_frames = lerp(a.lag_frames, b.lag_frames, t);
  f.dof_deg = lerp(a.dof_deg, b.dof_deg, t);
  f.range_violation_pct = lerp(a.range_violation_pct, b.range_violation_pct, t);
  f.skate_m_s = lerp(a.skate_m_s, b.skate_m_s, t);
  f.worst_joint = a.worst_joint == b.worst_joint ? a.worst_joint : -1;
  f.worst_joint_deg = lerp(a.worst_joint_deg, b.worst_joint_deg, t);
  f.worst_where_input_ok_deg = lerp(a.worst_where_input_ok_deg, b.worst_where_input_ok_deg, t);
  f.start_recovery_frames = lerp(a.start_recovery_frames, b.start_recovery_frames, t);
  return f;
}

}  // namespace

std::vector<GridPoint> pareto_front(const std::vector<GridPoint>& points) {
  std::vector<GridPoint> sorted;
  for (const GridPoint& p : points)
    if (std::isfinite(p.fig.jitter_deg_s2) && std::isfinite(p.fig.error_deg[kAll]))
      sorted.push_back(p);
  std::sort(sorted.begin(), sorted.end(), [](const GridPoint& a, const GridPoint& b) {
    if (a.fig.jitter_deg_s2 != b.fig.jitter_deg_s2)
      return a.fig.jitter_deg_s2 < b.fig.jitter_deg_s2;
    return a.fig.error_deg[kAll] < b.fig.error_deg[kAll];
  });
  std::vector<GridPoint> front;
  for (const GridPoint& p : sorted)
    if (front.empty() || p.fig.error_deg[kAll] < front.back().fig.error_deg[kAll])
      front.push_back(p);
  return front;
}

bool at_jitter(const std::vector<GridPoint>& front, double jitter, AccuracyFigures* out,
               std::string* between) {
  for (size_t i = 0; i + 1 < front.size(); ++i) {
    const double a = front[i].fig.jitter_deg_s2, b = front[i + 1].fig.jitter_deg_s2;
    if (jitter < a || jitter > b) continue;
    *out = lerp(front[i].fig, front[i + 1].fig, (jitter - a) / (b - a));
    out->jitter_deg_s2 = jitter;
    *between = front[i].params + " .. " + front[i + 1].params;
    return true;
  }
  // Above the front's jitter the filter's best is its lowest-error setting, at less jitter.
  if (!front.empty() && jitter >= front.back().fig.jitter_deg_s2) {
    *out = front.back().fig;
    *between = front.back().params + " (its least error, at lower jitter)";
    return true;
  }
  return false;
}

const GridPoint* nearest_in_jitter(const std::vector<GridPoint>& front, double jitter) {
  const GridPoint* best = nullptr;
  double best_d = 0;
  for (const GridPoint& p : front) {
    const double d = std::abs(std::log(p.fig.jitter_deg_s2 / jitter));
    if (best == nullptr || d < best_d) best = &p, best_d = d;
  }
  return best;
}

}  // namespace suitkf::evaluation

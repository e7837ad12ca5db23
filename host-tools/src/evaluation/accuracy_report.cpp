#include "suitkf/evaluation/accuracy_report.hpp"

#include <cmath>
#include <string>

#include "suitkf/json/json_string.hpp"

namespace suitkf::evaluation {
namespace {

// JSON has no NaN: null instead.
std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

const char* met(bool ok) { return ok ? "met" : "NOT met"; }

// "12.3% below", or "8.0% above (ours worse)" for a negative gain.
std::string below(double pct) {
  char buf[64];
  if (pct >= 0)
    std::snprintf(buf, sizeof buf, "%.1f%% below", pct);
  else
    std::snprintf(buf, sizeof buf, "%.1f%% above (ours worse)", -pct);
  return buf;
}

// Fixed colours, so that both noise levels' plots read alike; ours in black and red.
std::string color_of(const std::string& filter) {
  const std::pair<const char*, const char*> colors[] = {
      {"raw input", "#7f7f7f"},
      {"One Euro, authors' start", "#ff7f0e"},
      {"One Euro, tuned", "#2ca02c"},
      {"SLERP smoothing", "#1f77b4"},
      {"Butterworth filtfilt", "#9467bd"},
      {"ours, constraints off", "#8c564b"},
      {"ours, causal", "#000000"},
      {"ours, causal, shipped defaults", "#bcbd22"},
      {"ours, causal, with the sensors' gyro", "#17becf"},
      {"ours, RTS smoother", "#d62728"},
      {"ours, parent's sample, no blend", "#e377c2"},
      {"ours, with the gyro, constraints off", "#98df8a"},
      {"ours, parent's estimate (the paper)", "#aec7e8"}};
  for (const auto& [name, color] : colors)
    if (filter == name) return color;
  return "";
}

// A single setting drawn as a cross (two short strokes), visible where a dot is not.
void cross(double x, double y, plot::Series* s) {
  const double dx = 0.04, dy = 0.25;
  s->x.insert(s->x.end(), {x - dx, x + dx, NAN, x, x, NAN});
  s->y.insert(s->y.end(), {y, y, NAN, y - dy, y + dy, NAN});
}

std::string pct(const HeldOutFigure& h) {
  if (!h.available) return "-";
  if (!h.baseline_available) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%+.1f%%", -h.gain_pct);
  return buf;
}

std::string deg(const HeldOutFigure& h, double v) {
  if (!h.available || !std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string baseline_deg(const HeldOutFigure& h) {
  return h.baseline_available ? deg(h, h.baseline.error_deg[kAll]) : "-";
}

void held_out_row(const HeldOutClip& c, std::FILE* out) {
  std::fprintf(out, "%-9s %7.3f %7s %7s %8s %7s %7s %8s %7s %8s %-16s %6.0f %7.1f\n",
               c.clip.c_str(), c.input.error_deg[kAll],
               deg(c.causal, c.causal.ours.error_deg[kAll]).c_str(), baseline_deg(c.causal).c_str(),
               pct(c.causal).c_str(), deg(c.smoother, c.smoother.ours.error_deg[kAll]).c_str(),
               baseline_deg(c.smoother).c_str(), pct(c.smoother).c_str(),
               deg(c.gyro, c.gyro.ours.error_deg[kAll]).c_str(), pct(c.gyro).c_str(),
               (c.worst_joint + " " + deg(c.causal, c.causal.ours.worst_joint_deg)).c_str(),
               c.causal.ours.start_recovery_frames, c.causal.ours.worst_where_input_ok_deg);
}

void print_held_out(const NoiseResult& n, std::FILE* out) {
  const HeldOutResult& h = n.held_out;
  std::fprintf(out,
               "\n-- leave-one-subject-out, %s: ours' setting chosen on the other subjects' clips "
               "(error in deg; +/-: ours above/below the baseline at ours' jitter on this clip)\n",
               n.noise.c_str());
  std::fprintf(out, "%-9s %7s %7s %7s %8s %7s %7s %8s %7s %8s %-16s %6s %7s\n", "clip", "input",
               "causal", "1Euro", "vs 1Euro", "RTS", "Butter", "vs Butt", "gyro", "vs 1Euro",
               "worst joint", "start", "max|ok");
  for (const HeldOutClip& c : h.clips) held_out_row(c, out);
  held_out_row(h.pooled, out);
  const int n_clips = int(h.clips.size());
  std::fprintf(out,
               "goals on %d clips: causal >= 30%% below One Euro %d (%s), never worse than the "
               "input %d (%s); RTS >= 30%% below the Butterworth %d (%s); clip start within %d "
               "frames %d (%s); no frame > 45 deg where the input is within 5 %d (%s)\n",
               n_clips, h.causal_goal, met(h.causal_goal == n_clips), h.not_worse_than_input,
               met(h.not_worse_than_input == n_clips), h.smoother_goal,
               met(h.smoother_goal == n_clips), 5, h.start_goal, met(h.start_goal == n_clips),
               h.no_45, met(h.no_45 == n_clips));
  std::fprintf(out, "chosen (causal): %s\nchosen (RTS): %s\n", h.pooled.causal.params.c_str(),
               h.pooled.smoother.params.c_str());
  if (h.pooled.gyro.available)
    std::fprintf(out, "chosen (gyro): %s\n", h.pooled.gyro.params.c_str());
}

std::string held_out_json(const HeldOutFigure& h) {
  const auto q = [](const std::string& text) { return json::json_string(text); };
  if (!h.available) return "null";
  std::string s =
      "{\"params\": " + q(h.params) + ", \"error_deg\": " + num(h.ours.error_deg[kAll], 4) +
      ", \"jitter_deg_s2\": " + num(h.ours.jitter_deg_s2, 1) + ", \"baseline_error_deg\": " +
      (h.baseline_available ? num(h.baseline.error_deg[kAll], 4) : "null") +
      ", \"gain_pct\": " + num(h.gain_pct, 2) +
      ", \"start_recovery_frames\": " + num(h.ours.start_recovery_frames, 0) +
      ", \"worst_where_input_ok_deg\": " + num(h.ours.worst_where_input_ok_deg, 3) +
      ", \"worst_joint_deg\": " + num(h.ours.worst_joint_deg, 3) + "}";
  return s;
}

std::string held_out_clip_json(const HeldOutClip& c) {
  const auto q = [](const std::string& text) { return json::json_string(text); };
  return "{\"clip\": " + q(c.clip) + ", \"subject\": " + std::to_string(c.subject) +
         ", \"input_error_deg\": " + num(c.input.error_deg[kAll], 4) +
         ", \"worst_joint\": " + q(c.worst_joint) + ", \"causal\": " + held_out_json(c.causal) +
         ", \"smoother\": " + held_out_json(c.smoother) + ", \"gyro\": " + held_out_json(c.gyro) +
         "}";
}

}  // namespace

void print_accuracy_text(const AccuracyReport& r, std::FILE* out) {
  std::fprintf(out,
               "accuracy on %zu CMU clip(s), %d frames at 120 Hz; joint angles vs the clip (%d "
               "joint-frames of capture glitches left out)\n",
               r.clips.size(), r.frames, r.glitch_joint_frames);
  for (const NoiseResult& n : r.noise) {
    std::fprintf(out, "\n== noise: %s (our jitter: causal %.0f, smoother %.0f deg/s^2)\n",
                 n.noise.c_str(), n.causal_jitter, n.smoother_jitter);
    std::fprintf(out, "%-48s %7s %7s %7s %7s %9s %6s %7s %7s %7s\n", "filter", "err deg", "legs",
                 "arms", "spine", "jitter", "lag", "DOF deg", "range%", "skate");
    for (const ResultRow& row : n.rows) {
      const AccuracyFigures& f = row.fig;
      if (!row.available) {
        std::fprintf(out, "%-48s (our jitter lies outside its grid)\n", row.filter.c_str());
        continue;
      }
      std::fprintf(out, "%-48s %7.3f %7.3f %7.3f %7.3f %9.0f %6.2f %7.3f %7.3f %7.3f\n",
                   row.filter.c_str(), f.error_deg[kAll], f.error_deg[kLegs], f.error_deg[kArms],
                   f.error_deg[kSpineHead], f.jitter_deg_s2, f.lag_frames, f.dof_deg,
                   f.range_violation_pct, f.skate_m_s);
    }
    std::fprintf(out, "goals: causal error %s the tuned One Euro at equal jitter (30: %s); ",
                 below(n.causal_vs_one_euro_pct).c_str(), met(n.causal_vs_one_euro_pct >= 30));
    std::fprintf(out, "smoother %.1f%% below (50: %s); DOF %.1f%% below every baseline (90: %s)\n",
                 n.smoother_vs_one_euro_pct, met(n.smoother_vs_one_euro_pct >= 50),
                 n.dof_vs_baselines_pct, met(n.dof_vs_baselines_pct >= 90));
    std::fprintf(
        out,
        "       with the sensors' gyro (One Euro cannot use it): %s at its jitter (30: %s); "
        "shipped defaults: %s at theirs\n",
        below(n.gyro_vs_one_euro_pct).c_str(), met(n.gyro_vs_one_euro_pct >= 30),
        below(n.shipped_vs_one_euro_pct).c_str());
    std::fprintf(out,
                 "       reference ablations: parent's sample without the blend %s at its jitter; "
                 "parent's estimate (the paper) %s at its\n",
                 below(n.sample_only_vs_one_euro_pct).c_str(),
                 below(n.parent_estimate_vs_one_euro_pct).c_str());
    print_held_out(n, out);
  }
  std::fprintf(out, "\n== real 16-IMU suit recording, %d frames at 100 Hz (no ground truth)\n",
               r.suit_frames);
  std::fprintf(out, "%-40s %-48s %9s %8s %7s %9s\n", "filter", "setting", "jitter", "DOF deg",
               "range%", "us/frame");
  for (const SuitRow& s : r.suit)
    std::fprintf(out, "%-40s %-48s %9.0f %8.3f %7.2f %9.2f\n", s.filter.c_str(), s.params.c_str(),
                 s.jitter_deg_s2, s.dof_deg, s.range_violation_pct, s.us_per_frame);
  std::fprintf(out, "\nwhole evaluation: %.1f s\n", r.seconds);
}

void print_accuracy_json(const AccuracyReport& r, std::FILE* out) {
  const auto q = [](const std::string& text) { return json::json_string(text); };
  std::fprintf(out, "{\"clips\": [");
  for (size_t i = 0; i < r.clips.size(); ++i)
    std::fprintf(out, "%s%s", i ? ", " : "", q(r.clips[i]).c_str());
  std::fprintf(out, "], \"frames\": %d, \"glitch_joint_frames\": %d, \"seconds\": %s, \"noise\": [",
               r.frames, r.glitch_joint_frames, num(r.seconds, 2).c_str());
  for (size_t k = 0; k < r.noise.size(); ++k) {
    const NoiseResult& n = r.noise[k];
    std::fprintf(out,
                 "%s{\"noise\": %s, \"causal_jitter_deg_s2\": %s, "
                 "\"smoother_jitter_deg_s2\": %s, \"causal_vs_one_euro_pct\": %s, "
                 "\"smoother_vs_one_euro_pct\": %s, \"dof_vs_baselines_pct\": %s, "
                 "\"smoother_dof_vs_baselines_pct\": %s, \"gyro_jitter_deg_s2\": %s, "
                 "\"gyro_vs_one_euro_pct\": %s, \"shipped_jitter_deg_s2\": %s, "
                 "\"shipped_vs_one_euro_pct\": %s, \"sample_only_vs_one_euro_pct\": %s, "
                 "\"parent_estimate_vs_one_euro_pct\": %s, \"rows\": [",
                 k ? ", " : "", q(n.noise).c_str(), num(n.causal_jitter, 1).c_str(),
                 num(n.smoother_jitter, 1).c_str(), num(n.causal_vs_one_euro_pct, 2).c_str(),
                 num(n.smoother_vs_one_euro_pct, 2).c_str(), num(n.dof_vs_baselines_pct, 2).c_str(),
                 num(n.smoother_dof_vs_baselines_pct, 2).c_str(), num(n.gyro_jitter, 1).c_str(),
                 num(n.gyro_vs_one_euro_pct, 2).c_str(), num(n.shipped_jitter, 1).c_str(),
                 num(n.shipped_vs_one_euro_pct, 2).c_str(),
                 num(n.sample_only_vs_one_euro_pct, 2).c_str(),
                 num(n.parent_estimate_vs_one_euro_pct, 2).c_str());
    for (size_t i = 0; i < n.rows.size(); ++i) {
      const ResultRow& row = n.rows[i];
      const AccuracyFigures& f = row.fig;
      std::fprintf(out,
                   "%s{\"filter\": %s, \"params\": %s, \"causal\": %s, "
                   "\"available\": %s, \"error_deg\": %s, \"legs_deg\": %s, \"arms_deg\": %s, "
                   "\"spine_head_deg\": %s, \"jitter_deg_s2\": %s, \"lag_frames\": %s, "
                   "\"dof_deg\": %s, \"range_violation_pct\": %s, \"skate_m_s\": %s}",
                   i ? ", " : "", q(row.filter).c_str(), q(row.params).c_str(),
                   row.causal ? "true" : "false", row.available ? "true" : "false",
                   num(f.error_deg[kAll], 4).c_str(), num(f.error_deg[kLegs], 4).c_str(),
                   num(f.error_deg[kArms], 4).c_str(), num(f.error_deg[kSpineHead], 4).c_str(),
                   num(f.jitter_deg_s2, 1).c_str(), num(f.lag_frames, 3).c_str(),
                   num(f.dof_deg, 4).c_str(), num(f.range_violation_pct, 4).c_str(),
                   num(f.skate_m_s, 4).c_str());
    }
    std::fprintf(out, "], \"held_out\": {\"clips\": [");
    for (size_t i = 0; i < n.held_out.clips.size(); ++i)
      std::fprintf(out, "%s%s", i ? ", " : "", held_out_clip_json(n.held_out.clips[i]).c_str());
    const HeldOutResult& h = n.held_out;
    std::fprintf(out,
                 "], \"pooled\": %s, \"goals\": {\"clips\": %zu, \"causal_30_pct\": %d, "
                 "\"not_worse_than_input\": %d, \"smoother_30_pct\": %d, \"start_5_frames\": %d, "
                 "\"no_45_deg\": %d}}",
                 held_out_clip_json(h.pooled).c_str(), h.clips.size(), h.causal_goal,
                 h.not_worse_than_input, h.smoother_goal, h.start_goal, h.no_45);
    std::fprintf(out, ", \"grids\": [");
    for (size_t c = 0; c < n.curves.size(); ++c) {
      std::fprintf(out, "%s{\"filter\": %s, \"points\": [", c ? ", " : "",
                   q(n.curves[c].filter).c_str());
      for (size_t i = 0; i < n.curves[c].points.size(); ++i) {
        const GridPoint& g = n.curves[c].points[i];
        std::fprintf(out, "%s{\"params\": %s, \"jitter_deg_s2\": %s, \"error_deg\": %s}",
                     i ? ", " : "", q(g.params).c_str(), num(g.fig.jitter_deg_s2, 1).c_str(),
                     num(g.fig.error_deg[kAll], 4).c_str());
      }
      std::fprintf(out, "]}");
    }
    std::fprintf(out, "]}");
  }
  std::fprintf(out, "], \"suit\": {\"frames\": %d, \"rows\": [", r.suit_frames);
  for (size_t i = 0; i < r.suit.size(); ++i) {
    const SuitRow& s = r.suit[i];
    std::fprintf(out,
                 "%s{\"filter\": %s, \"params\": %s, \"jitter_deg_s2\": %s, "
                 "\"dof_deg\": %s, \"range_violation_pct\": %s, \"us_per_frame\": %s}",
                 i ? ", " : "", q(s.filter).c_str(), q(s.params).c_str(),
                 num(s.jitter_deg_s2, 1).c_str(), num(s.dof_deg, 4).c_str(),
                 num(s.range_violation_pct, 4).c_str(), num(s.us_per_frame, 3).c_str());
  }
  std::fprintf(out, "]}}\n");
}

std::vector<plot::Plot> accuracy_plots(const AccuracyReport& r) {
  std::vector<plot::Plot> plots;
  for (const NoiseResult& n : r.noise) {
    plot::Plot p{"Joint-angle error against jitter, noise: " + n.noise + " (" +
                     std::to_string(r.clips.size()) + " CMU clips)",
                 "log10 jitter, RMS angular acceleration (deg/s^2)",
                 "RMS joint-angle error (deg)",
                 {},
                 {}};
    for (const Curve& c : n.curves) {
      plot::Series all{"", {}, {}, "#bbbbbb", false},
          front{c.filter, {}, {}, color_of(c.filter), !c.causal};
      for (const GridPoint& g : c.points) {
        // Every setting as a dot (a NaN between points breaks the line).
        all.x.insert(all.x.end(), {std::log10(g.fig.jitter_deg_s2), NAN});
        all.y.insert(all.y.end(), {g.fig.error_deg[kAll], NAN});
      }
      for (const GridPoint& g : c.front) {
        front.x.push_back(std::log10(g.fig.jitter_deg_s2));
        front.y.push_back(g.fig.error_deg[kAll]);
      }
      if (c.front.size() == 1) {
        const double x = front.x[0], y = front.y[0];
        front.x.clear(), front.y.clear();
        cross(x, y, &front);
      }
      if (c.points.size() > 1) p.series.push_back(all);
      p.series.push_back(front);
    }
    plots.push_back(p);
  }
  return plots;
}

}  // namespace suitkf::evaluation

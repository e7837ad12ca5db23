// suitkf bench accuracy (issue 7): our filter against the filters people use today, on every
// shipped CMU clip with the simulated suit's sensors at two noise levels, and on the real 16-IMU
// suit recording (no ground truth). Each causal baseline is tuned over a grid and compared at
// the jitter our filter reaches (interpolated along its Pareto front); the offline ones at the
// smoother's jitter.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/evaluation/pareto.hpp"

namespace suitkf::evaluation {

struct AccuracyOptions {
  std::string data_dir;
  bool quick = false;  // two clips of two subjects (the walks 02_01, 07_01), the same grids
  uint64_t seed = 1;
  // Ours' uncertainty is this many times the sensor's variance (kNoiseUncertaintyFactor by
  // default), at every noise level: the scan in docs/results.md.
  float uncertainty_factor = 0;  // 0: kNoiseUncertaintyFactor
};

struct ResultRow {
  std::string filter;
  std::string params;  // the setting, or the two grid settings interpolated between
  bool causal = true;
  bool available = true;  // false: the jitter lies outside the filter's grid
  AccuracyFigures fig;
};

// One filter family's grid, for the plot.
struct Curve {
  std::string filter;
  bool causal = true;
  std::vector<GridPoint> points, front;
};

// One of ours' families on held-out clips: the setting chosen on the other subjects' clips, and
// the baseline (the tuned One Euro for a causal row, the Butterworth for the smoother) read off
// its front on the same clips at ours' jitter.
struct HeldOutFigure {
  bool available = false;  // false: no setting could be chosen (or the family is absent)
  std::string params;      // the chosen setting (the pooled row: one per subject)
  AccuracyFigures ours, baseline;
  bool baseline_available = false;  // false: ours' jitter lies below the baseline's grid
  double gain_pct = 0;              // ours' error below the baseline's
};

struct HeldOutClip {
  std::string clip;  // "all clips" for the pooled row
  int subject = -1;
  AccuracyFigures input;
  HeldOutFigure causal, smoother, gyro;
  std::string worst_joint;  // of the causal row
};

// Issue 16's protocol at one noise level: every clip with settings chosen without its subject.
struct HeldOutResult {
  std::vector<HeldOutClip> clips;
  HeldOutClip pooled;
  // Clips meeting each goal, of clips.size(): causal and smoother 30 % below their baselines,
  // causal not worse than the input, the clip start over within 5 frames, no 45-degree frame
  // where the input is within 5 degrees.
  int causal_goal = 0, smoother_goal = 0, not_worse_than_input = 0, start_goal = 0, no_45 = 0;
};

struct NoiseResult {
  std::string noise;
  HeldOutResult held_out;
  // Ours set from the sensors' noise (the equal-jitter reference), with their gyro, and with
  // the shipped defaults (uncertainty 0.005, no gate).
  double causal_jitter = 0, smoother_jitter = 0, gyro_jitter = 0, shipped_jitter = 0;
  std::vector<ResultRow> rows;
  std::vector<Curve> curves;
  // Goals, in percent: error below the tuned One Euro at equal jitter (causal, smoother), and
  // the DOF violation below the lowest of every baseline row.
  double causal_vs_one_euro_pct = 0, smoother_vs_one_euro_pct = 0;
  double gyro_vs_one_euro_pct = 0, shipped_vs_one_euro_pct = 0;  // each at its own jitter
  // The reference ablations, each at its own jitter: the parent's sample without the blend, the
  // parent's estimate (the paper's hierarchy).
  double sample_only_vs_one_euro_pct = 0, parent_estimate_vs_one_euro_pct = 0;
  double dof_vs_baselines_pct = 0, smoother_dof_vs_baselines_pct = 0;
};

struct SuitRow {
  std::string filter, params;
  double jitter_deg_s2 = 0, dof_deg = 0, range_violation_pct = 0, us_per_frame = 0;
};

struct AccuracyReport {
  std::vector<std::string> clips;
  int frames = 0;               // over all clips
  int glitch_joint_frames = 0;  // the capture's own glitches, left out of the error
  std::vector<NoiseResult> noise;
  std::vector<SuitRow> suit;
  int suit_frames = 0;
  double seconds = 0;  // the whole evaluation
};

// False with *error when a clip or the recording cannot be read.
bool run_accuracy(const AccuracyOptions& o, AccuracyReport* report, std::string* error);

}  // namespace suitkf::evaluation

// The figures of the accuracy evaluation for one filtered motion against its ground truth, kept
// as sums so that clips pool into one figure (a frame-weighted RMS over all of them):
// joint-angle RMS error per joint group, jitter (RMS angular acceleration), lag (the shift that
// maximises the cross-covariance of the output's joint angular velocities with the truth's),
// DOF violation at the hinges, joint-range violations and foot skate.
#pragma once

#include <vector>

#include "suitkf/estimator/body_model.hpp"
#include "suitkf/evaluation/accuracy_input.hpp"
#include "suitkf/metrics/motion_metrics.hpp"

namespace suitkf::evaluation {

enum Group { kAll = 0, kLegs, kArms, kSpineHead, kGroupCount };
const char* group_name(int g);
// The group of a joint from its name: hips, legs, feet and toes; shoulders, arms, hands, fingers
// and thumbs; everything else (root, spine, neck, head).
Group joint_group(const std::string& joint_name);

constexpr int kMinLag = -10, kMaxLag = 40;  // frames searched for the lag

// Issue 16's discontinuity figures. A clip start is over at the first frame from which the
// output's error (RMS over the joints) stays within kRecoveryFactor times the input's noise level
// (its RMS error over the clip) for kRecoveryWindow frames. An output frame counts as a failure
// where the input is within kInputOkDeg of the truth and the output is not within 45 degrees.
constexpr int kRecoveryWindow = 10;
constexpr double kRecoveryFactor = 2.0;
constexpr double kInputOkDeg = 5.0;

struct AccuracySums {
  double sq_error[kGroupCount] = {};  // rad^2
  double n_error[kGroupCount] = {};
  double sq_accel = 0, n_accel = 0;  // (deg/s^2)^2
  double sq_dof = 0, n_dof = 0;      // deg^2 over hinge joint-frames
  double range_violations = 0, joint_frames = 0;
  double skate_sum = 0, skate_clips = 0;  // m/s, one mean per clip with contacts
  std::vector<double> xcov = std::vector<double>(kMaxLag - kMinLag + 1, 0.0);
  std::vector<double> sq_joint, n_joint;  // per joint, rad^2
  // With the input's error known: the largest output error where the input is within
  // kInputOkDeg (rad), and the clip start's recovery in frames (pooled: the slowest clip).
  double worst_where_input_ok_rad = 0;
  double start_recovery_frames = 0;
  bool has_input = false;
  void add(const AccuracySums& o);
};

struct AccuracyFigures {
  double error_deg[kGroupCount] = {};
  double jitter_deg_s2 = 0;
  double lag_frames = 0;
  double dof_deg = 0;
  double range_violation_pct = 0;  // of joint-frames, outside the range by more than 1 deg
  double skate_m_s = 0;            // NaN without contacts
  int worst_joint = -1;            // the joint with the largest RMS error, and that error
  double worst_joint_deg = 0;
  double worst_where_input_ok_deg = 0;  // NaN without the input
  double start_recovery_frames = 0;     // NaN without the input
};

// `local` and `truth_local` are frames x joints; joints gives the specs (DOF, ranges); the
// clip's contacts are measured on `out_clip` (the filtered motion written into the clip). When
// `truth_local` is null, the error and lag sums are left at 0 (no ground truth).
AccuracySums measure(const metrics::QuatSeq& local, const metrics::QuatSeq* truth_local,
                     const std::vector<std::string>& joint_names,
                     const std::vector<JointSpec>& joints, double rate_hz,
                     const bvh::Clip* out_clip, const std::vector<metrics::FootContacts>* contacts,
                     const metrics::QuatSeq* input_local = nullptr,
                     const std::vector<uint8_t>* skip = nullptr);

// With `input_local` (the filter's input, same layout) the discontinuity figures are measured
// too; joint-frames where `skip` (same layout) is 1 are left out of the error figures (the
// capture's own glitches). The first frame from which `frame_error` stays within `bound` for
// kRecoveryWindow frames (frame_error.size() if it never does). Exposed for tests.
int recovery_frame(const std::vector<double>& frame_error, double bound);

AccuracyFigures summarize(const AccuracySums& s);

// The sub-frame lag at the peak of a cross-covariance over lags kMinLag..kMaxLag (a parabola
// through the peak and its neighbours). Exposed for tests.
double peak_lag(const std::vector<double>& xcov);

// The joints' specs of a body model.
std::vector<JointSpec> model_joints(const BodyModel<kMaxSegments>& m);

}  // namespace suitkf::evaluation

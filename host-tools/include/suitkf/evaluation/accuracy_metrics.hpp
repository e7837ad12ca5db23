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

struct AccuracySums {
  double sq_error[kGroupCount] = {};  // rad^2
  double n_error[kGroupCount] = {};
  double sq_accel = 0, n_accel = 0;  // (deg/s^2)^2
  double sq_dof = 0, n_dof = 0;      // deg^2 over hinge joint-frames
  double range_violations = 0, joint_frames = 0;
  double skate_sum = 0, skate_clips = 0;  // m/s, one mean per clip with contacts
  std::vector<double> xcov = std::vector<double>(kMaxLag - kMinLag + 1, 0.0);
  void add(const AccuracySums& o);
};

struct AccuracyFigures {
  double error_deg[kGroupCount] = {};
  double jitter_deg_s2 = 0;
  double lag_frames = 0;
  double dof_deg = 0;
  double range_violation_pct = 0;  // of joint-frames, outside the range by more than 1 deg
  double skate_m_s = 0;            // NaN without contacts
};

// `local` and `truth_local` are frames x joints; joints gives the specs (DOF, ranges); the
// clip's contacts are measured on `out_clip` (the filtered motion written into the clip). When
// `truth_local` is null, the error and lag sums are left at 0 (no ground truth).
AccuracySums measure(const metrics::QuatSeq& local, const metrics::QuatSeq* truth_local,
                     const std::vector<std::string>& joint_names,
                     const std::vector<JointSpec>& joints, double rate_hz,
                     const bvh::Clip* out_clip, const std::vector<metrics::FootContacts>* contacts);

AccuracyFigures summarize(const AccuracySums& s);

// The sub-frame lag at the peak of a cross-covariance over lags kMinLag..kMaxLag (a parabola
// through the peak and its neighbours). Exposed for tests.
double peak_lag(const std::vector<double>& xcov);

// The joints' specs of a body model.
std::vector<JointSpec> model_joints(const BodyModel<kMaxSegments>& m);

}  // namespace suitkf::evaluation

// Figures of merit of a motion against its joints' constraints: the rotation about a hinge's
// allowed axis and off it, range violations, and the largest per-frame rotation step.
#pragma once

#include <vector>

#include "suitkf/estimator/body_model.hpp"
#include "suitkf/metrics/motion_metrics.hpp"

namespace suitkf::metrics {

struct HingeAngles {
  double allowed_deg;    // w . n
  double forbidden_deg;  // |w - (w . n) n|
};
HingeAngles hinge_angles(const Quat<double>& q_parent_joint, const float axis[3]);

struct ConstraintFigures {
  double dof_violation_rms_deg = 0;  // RMS forbidden rotation over the hinge joints and frames
  int range_violations = 0;          // joint-frames outside the range by more than 1 degree
  int joint_frames = 0;
};

// `local` is frame-major (frames x joints) q_parent_joint; `joints` the joints' specs.
ConstraintFigures constraint_figures(const QuatSeq& local, const std::vector<JointSpec>& joints);

// RMS over the hinge joints and frames of the change of the allowed-axis angle from a to b, as a
// fraction of each joint's range (max - min).
double allowed_change_fraction(const QuatSeq& a, const QuatSeq& b,
                               const std::vector<JointSpec>& joints);

// A motion's hinge joints against the truth, about reference axes (the clip's own, fitted to the
// clean motion): the error of the angle about the axis, and the rotation off it. RMS over the
// hinge joints (dof 1 in `reference`) and frames.
struct HingeFigures {
  double allowed_error_rms_deg = 0;  // (w.n) - (w_truth.n)
  double off_axis_rms_deg = 0;       // |w - (w.n) n|
};
HingeFigures hinge_figures(const QuatSeq& local, const QuatSeq& truth,
                           const std::vector<JointSpec>& reference);

// Largest angle (deg) between the local rotations of consecutive frames f-1 and f, over all
// joints, for f in [first, last].
double largest_step_deg(const QuatSeq& local, int joint_count, int first, int last);

}  // namespace suitkf::metrics

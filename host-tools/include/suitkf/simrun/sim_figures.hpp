// The figures of a simulated run against the clip's ground truth, on the clip's own frames
// (first_frame..end) and in its skeleton:
//   - joint-angle RMS error, raw sensors and filtered, per joint that carries a sensor. A joint's
//     angle is its rotation relative to its nearest ancestor that also carries a sensor (the
//     root's: its world orientation), the rotation the sensors measure: a suit segment without a
//     sensor between two that have one (the neck, the lower spine) is not charged to either;
//   - jitter (RMS angular acceleration of those joint angles), truth, raw, filtered;
//   - lag (cross-correlation of the joint angular velocities with the truth's), raw and filtered;
//   - DOF violation at the hinges and joint-range violations (the clip's body model: knees and
//     elbows as hinges, anatomical ranges), and foot skate on contacts detected on the truth.
#pragma once

#include <string>
#include <vector>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/sim/suit_retarget.hpp"

namespace suitkf::simrun {

struct JointError {
  std::string joint;        // the clip's joint
  std::string relative_to;  // its nearest sensed ancestor ("" for the root: world)
  double raw_deg = 0, filtered_deg = 0;
};

struct MotionFigures {
  double jitter_deg_s2 = 0;
  double lag_frames = 0;         // behind the truth, clip frames (0 for the truth itself)
  double dof_violation_deg = 0;  // at every hinge of the clip's table
  // At the hinges of both the clip's table and the suit's (knees, elbows): the clip's other
  // hinges (CMU's forearm twist, in its 'Hand' joint) are joints the suit models with more DOF.
  double suit_hinge_dof_violation_deg = 0;
  double range_violation_pct = 0;
  double foot_skate_m_s = 0;  // NaN without contacts
};

struct SimFigures {
  int first_frame = 0, frames = 0;  // the clip frames compared
  double rate_hz = 0;
  std::vector<JointError> joints;
  double raw_rms_deg = 0, filtered_rms_deg = 0;  // over every sensed joint and frame
  MotionFigures truth, raw, filtered;
};

// The three clips share the skeleton and frame count; false with *error otherwise.
bool compute_figures(const bvh::Clip& truth, const bvh::Clip& raw, const bvh::Clip& filtered,
                     const sim::SuitRetarget& map, int first_frame, SimFigures* out,
                     std::string* error);

// Per sensed joint (map.sensor_joints' order) and compared frame, the angle (deg) between the
// joint's rotation in `other` and in `truth` (relative to its nearest sensed ancestor): what the
// RMS figures are made of, for the windows of a long capture. Empty unless the two clips share
// the skeleton and frame count.
std::vector<std::vector<double>> joint_error_series_deg(const bvh::Clip& truth,
                                                        const bvh::Clip& other,
                                                        const sim::SuitRetarget& map,
                                                        int first_frame);

// Per compared frame, the joint angle of `joint` (degrees: the angle of its rotation relative to
// its nearest sensed ancestor), for plots. Empty if the joint carries no sensor.
std::vector<double> joint_angle_deg(const bvh::Clip& clip, const sim::SuitRetarget& map,
                                    const std::string& joint, int first_frame);

}  // namespace suitkf::simrun

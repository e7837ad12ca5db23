// The wearer's facing in a calibration pose, from the hinges of the functional motion that
// follows it. A still pose measures each sensor's inclination to gravity and nothing about its
// heading, so mountings solved from it assume the wearer faced the model's forward; a wearer
// who faced psi leaves every segment frame turned by psi about the pose's vertical, and each
// hinge's fitted axis with it. A knee's or an elbow's axis, carried into the pose, points to
// the wearer's left whatever the mountings: the turn about the vertical from the table's axis to
// the fitted one is psi, and the circular mean over the fitted hinges estimates it. The axis's
// sense comes from the flexion, which is one-sided (a knee bends one way), not from the table's
// axis, which a facing past 90 deg would flip. Host code, double.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "suitkf/estimator/body_model.hpp"

namespace suitkf::calibration {

// +1 when the joint's angle about `axis` over `local` (its parent-relative rotations) lies, by
// its median, on the side of the middle of the table's range about its first axis, else -1; a
// range symmetric about zero says nothing, and then the side of the table's axis decides.
double flexion_sign(const std::vector<Eigen::Quaterniond>& local, const Eigen::Vector3d& axis,
                    const JointSpec& joint);

// The signed angle (rad) about +Y that turns a's horizontal direction onto b's.
double heading_about_vertical(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// One fitted hinge: its axis in the parent segment's frame (the pose's mountings applied),
// signed by flexion_sign, the table's axis, and the parent's orientation in the pose.
struct HingeInPose {
  Eigen::Vector3d fitted_axis;
  Eigen::Vector3d table_axis;
  Eigen::Quaterniond q_world_parent_pose;
};

// The mean over the hinges of each one's turn about the vertical from the table's axis to the
// fitted one, seen in the pose (rad), each weighted by how horizontal the two axes are there
// (the circular mean of the turns as vectors of that length); 0 for none.
double wearer_facing_rad(const std::vector<HingeInPose>& hinges);

// The rotation that turns a segment frame of the pose's mountings into the one of mountings
// turned to the wearer's facing: conj(reference) R_Y(facing) reference
// (firmware::turn_mounting_to_facing); a vector v in the old frame is conj(turn) v in the new.
Eigen::Quaterniond facing_turn(const Eigen::Quaterniond& q_world_segment_pose, double facing_rad);

}  // namespace suitkf::calibration

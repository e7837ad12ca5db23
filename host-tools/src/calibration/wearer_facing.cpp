#include "suitkf/calibration/wearer_facing.hpp"

#include <algorithm>
#include <cmath>

namespace suitkf::calibration {

double flexion_sign(const std::vector<Eigen::Quaterniond>& local, const Eigen::Vector3d& axis,
                    const JointSpec& joint) {
  const double mid = 0.5 * (joint.min_angle_rad[0] + joint.max_angle_rad[0]);
  const Eigen::Vector3d table(joint.axes[0][0], joint.axes[0][1], joint.axes[0][2]);
  if (std::abs(mid) < 1e-3 || local.empty()) return axis.dot(table) < 0 ? -1.0 : 1.0;
  std::vector<double> angle;
  angle.reserve(local.size());
  for (const Eigen::Quaterniond& q : local) {
    const Eigen::AngleAxisd aa(q.w() < 0 ? Eigen::Quaterniond(-q.coeffs()) : q);
    angle.push_back(aa.angle() * aa.axis().dot(axis));
  }
  std::nth_element(angle.begin(), angle.begin() + angle.size() / 2, angle.end());
  return (angle[angle.size() / 2] < 0) == (mid < 0) ? 1.0 : -1.0;
}

double heading_about_vertical(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // About +Y, z turns into x: in (z, x) coordinates the turn is counter-clockwise.
  return std::atan2(a.z() * b.x() - a.x() * b.z(), a.z() * b.z() + a.x() * b.x());
}

double wearer_facing_rad(const std::vector<HingeInPose>& hinges) {
  // Each hinge's turn weighted by how horizontal its axes are in the pose (the products of the
  // horizontal lengths): a vertical axis, as an elbow's in the T-pose, says nothing of a turn
  // about the vertical.
  double s = 0, c = 0;
  for (const HingeInPose& h : hinges) {
    const Eigen::Vector3d a = h.q_world_parent_pose * h.table_axis.normalized();
    const Eigen::Vector3d b = h.q_world_parent_pose * h.fitted_axis.normalized();
    s += a.z() * b.x() - a.x() * b.z();
    c += a.z() * b.z() + a.x() * b.x();
  }
  return hinges.empty() ? 0.0 : std::atan2(s, c);
}

Eigen::Quaterniond facing_turn(const Eigen::Quaterniond& q_world_segment_pose, double facing_rad) {
  return q_world_segment_pose.conjugate() *
         Eigen::Quaterniond(Eigen::AngleAxisd(facing_rad, Eigen::Vector3d::UnitY())) *
         q_world_segment_pose;
}

}  // namespace suitkf::calibration

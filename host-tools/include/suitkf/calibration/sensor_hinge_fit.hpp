// A hinge's axis in both adjacent sensors' frames, from the two sensors' orientations alone,
// whatever their mountings: the functional calibration of a knee or an elbow on a worn suit.
//
// With R(t) = R_world_parent_sensor^T R_world_child_sensor, a hinge carries one axis fixed in
// both sensors: R(t) j_child = j_parent at every t (the kinematic constraint of Seel, Raisch and
// Schauer, "IMU-based joint angle measurement for gait analysis", Sensors 14(4), 2014, which they
// fit from gyro rates; here from orientations). The least-squares pair maximises
// j_parent^T mean(R) j_child: the first singular vectors of the mean rotation matrix. A perfect
// hinge has singular values 1, r, r with r = |mean exp(i theta)| of its angle theta, so the
// hinge angle's circular standard deviation sqrt(-2 ln r) says how much the motion excited it
// (none: every axis fits a joint that never moved). Uncertainty: the delete-one-block jackknife
// of axis_fit.hpp.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "suitkf/calibration/axis_fit.hpp"

namespace suitkf::calibration {

struct SensorHingeFit {
  AxisFitOutcome outcome = AxisFitOutcome::kNotFitted;
  Eigen::Vector3d axis_in_parent_sensor = Eigen::Vector3d::UnitX();
  Eigen::Vector3d axis_in_child_sensor = Eigen::Vector3d::UnitX();
  double uncertainty_deg = 0;  // jackknife standard error, the larger of the two axes'
  double excitation_deg = 0;   // circular standard deviation of the hinge angle
  // RMS angle between the axis as the child sensor carries it and as the parent does: what the
  // motion does off the fitted hinge (0 for a perfect one).
  double violation_rms_deg = 0;
  std::string reason;  // why, when not kFitted
};

// q_world_parent_sensor[t], q_world_child_sensor[t]: the two sensors' orientations at the same
// instants (w x y z, any sign).
SensorHingeFit fit_hinge_between_sensors(
    const std::vector<Eigen::Quaterniond>& q_world_parent_sensor,
    const std::vector<Eigen::Quaterniond>& q_world_child_sensor,
    const AxisFitSettings& settings = {});

// The RMS angle (deg) between R(t) j_child and j_parent over the frames.
double hinge_violation_rms_deg(const std::vector<Eigen::Quaterniond>& q_world_parent_sensor,
                               const std::vector<Eigen::Quaterniond>& q_world_child_sensor,
                               const Eigen::Vector3d& axis_in_parent_sensor,
                               const Eigen::Vector3d& axis_in_child_sensor);

}  // namespace suitkf::calibration

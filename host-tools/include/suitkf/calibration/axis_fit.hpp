// Joint axes fitted to a joint's own motion: the hinge axis of a 1-DOF joint, the plane of the
// two allowed axes of a 2-DOF joint, from a sequence of the joint's parent-relative rotations.
//
// The model is the one the constraint rows apply (joint_constraints.hpp): the rotation vector w of
// q_parent_joint lies along a hinge's axis n, or in the plane of a two-axis joint's n1 and n2. Its
// least-squares fit is an eigenproblem of the uncentred second moment M = mean(w w^T): a hinge's
// axis is M's first eigenvector (it minimises mean |w - (w.n) n|^2, the DOF rows' violation), a
// two-axis joint's plane normal its last. Isotropic sensor noise adds s^2 I to M and moves no
// eigenvector. This is the principal-axis form of the functional-axis methods (Seel, Raisch and
// Schauer, "IMU-based joint angle measurement for gait analysis", Sensors 14(4), 2014, and
// Laidig, Müller and Seel, "Automatic anatomical calibration for IMU-based elbow angle
// measurement", 2017, fit the same axes from gyro rates); here it runs on orientations, which
// the suit and a mocap clip both have.
//
// The fitted axes keep the table's orientation: the table's axes are turned by the smallest
// rotation that takes its hinge axis (or plane normal) onto the fitted one, so that the table's
// ranges keep their sense (flexion stays positive). Uncertainty: a delete-one-block jackknife
// over kJackknifeBlocks consecutive blocks (Künsch, Annals of Statistics 17(3), 1989), which
// holds for motion whose frames are not independent.
//
// Host code, double precision; nothing throws.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "suitkf/estimator/body_model.hpp"

namespace suitkf::calibration {

constexpr int kJackknifeBlocks = 20;
constexpr int kMinFitFrames = 2 * kJackknifeBlocks;

struct AxisFitSettings {
  // The RMS rotation about each fitted axis, beyond the rotation off it, below which the motion
  // did not excite the axis (deg). Walking moves a knee by ~60 deg, an ankle by ~20 deg.
  double min_excitation_deg = 5.0;
  // The fit is refused when its jackknife standard error is larger (deg).
  double max_uncertainty_deg = 5.0;
};

enum class AxisFitOutcome {
  kFitted,
  kNotFitted,     // a ball joint (3 DOF) or a rigid one (0 DOF): nothing to fit
  kTooFewFrames,  // fewer than kMinFitFrames rotations
  kNotExcited,    // the motion did not turn the joint enough about an axis to find it
  kUncertain,     // the axis moved more than max_uncertainty_deg between parts of the motion
};

const char* to_string(AxisFitOutcome outcome);

struct AxisFit {
  AxisFitOutcome outcome = AxisFitOutcome::kNotFitted;
  // The joint's spec with the fitted axes (the table's ranges and rate kept); the table itself
  // unless kFitted.
  JointSpec joint{};
  // Hinge: the axis n; two-axis: the plane normal n1 x n2 (parent frame at rest).
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  double uncertainty_deg = 0;     // jackknife standard error of `direction`
  double excitation_deg = 0;      // RMS rotation about the weakest fitted axis beyond the rest
  double off_model_deg = 0;       // RMS rotation the fitted model does not allow
  double angle_to_table_deg = 0;  // between `direction` and the table's
  std::string reason;             // why, when not kFitted
};

// Fits the axes of a joint of spec `table` to q_parent_joint (w x y z, any sign).
AxisFit fit_joint_axes(const std::vector<Eigen::Quaterniond>& q_parent_joint,
                       const JointSpec& table, const AxisFitSettings& settings = {});

}  // namespace suitkf::calibration

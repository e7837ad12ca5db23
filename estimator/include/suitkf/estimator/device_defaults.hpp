// The settings a worn suit runs with: every board's default (boards/common/board_loop_config.hpp)
// and what `suitkf bench device` evaluates. The filter is sensor_noise_settings for the suit's
// sensors; the joint constraints act on the published estimate and adapt to the wearer, so that
// a body the tables were not written for is not dragged onto them (docs/results.md, "The device
// path").
#pragma once

#include "suitkf/estimator/joint_constraints.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"

namespace suitkf {

// Consistency gate of the worn suit's constraint rows, in standard deviations of the estimate: a
// row acts in full up to 1 sigma, fades out beyond and is gone at 2 sigma (a right model's
// violation is within 2 sigma 95 % of the time). Scanned on the device path (docs/results.md):
// 0.5, 1, 1.5, 2 and off; the lower, the safer where the model is wrong, 1 and 0.5 alike.
constexpr float kWornSuitConstraintGate = 1.0f;
// The gate of a joint whose axes were measured on the subject (`suitkf edit`'s fit to the clip's
// own motion): the usual three-sigma test of a model that is right. Measured offline on a walk with
// its hinges turned 20 deg (tests/host-tools/clip_axis_fit_test.cpp): the off-axis rotation 1.04
// deg at gate 1, 0.53 at 3. On the device path it does not pay for the joints the functional
// calibration set (`suitkf bench device`: errors up to 3 % higher, the DOF violation the same;
// docs/results.md), so the boards keep kWornSuitConstraintGate for every joint.
constexpr float kCalibratedJointGate = 3.0f;
// The adaptation's time constant: a quarter of a stride (a walking stride lasts about a second),
// so that the model error follows a joint's angle through the stride.
constexpr float kWornSuitAdaptTimeS = 0.25f;

// At the suit's rate (the process noise is human motion's in SI units), with the process noise
// following the innovations where a segment has no gyro: the constant-velocity model lags fast
// limbs (docs/results.md, "The device path": orientation-only, a run's feet and a walk's hands
// were worse than their raw sensors).
constexpr FilterSettings worn_suit_filter_settings(float sensor_noise_deg, float rate_hz) {
  FilterSettings base;
  base.rate_hz = rate_hz;
  FilterSettings s = sensor_noise_settings(sensor_noise_deg, base);
  s.constraint_stage = ConstraintStage::kOnOutput;
  s.gyro_interval_mean = true;  // the suit's Xbus sensors: strapdown integrated rate of turn
  s.innovation_adapt_time_s = kHumanMotionAdaptTimeS;
  return s;
}

// Ball-joint ranges are off: a ball joint's rotation-vector components are not its anatomical
// angles, and where the suit has no sensor on a segment (L5, L3, T12, Neck) the next sensed joint
// carries the whole chain's rotation against a range written for one joint's share.
constexpr ConstraintSettings worn_suit_constraint_settings() {
  ConstraintSettings c;
  c.ball_joint_ranges = false;
  c.gate = kWornSuitConstraintGate;
  c.adapt_time_s = kWornSuitAdaptTimeS;
  c.two_axis_hold_band = true;
  c.share_with_parent = true;
  c.table_two_axis_dof = false;  // until the functional calibration measured the plane
  return c;
}

}  // namespace suitkf

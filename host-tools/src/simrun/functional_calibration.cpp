#include "suitkf/simrun/functional_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/calibration/streamed_functional_fit.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"

namespace suitkf::simrun {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kCycleS = 2.0;
// Share of the joint's range each functional motion uses: well inside it, as a wearer bends.
constexpr double kRangeShare = 0.5;
constexpr double kMinAmplitudeRad = 10 * kDeg;

Eigen::Vector3d axis_of(const JointSpec& j, int a) {
  return Eigen::Vector3d(j.axes[a][0], j.axes[a][1], j.axes[a][2]);
}

// The hinge axis, or the two-axis joint's plane normal.
Eigen::Vector3d direction_of(const JointSpec& j) {
  return j.dof == 1 ? axis_of(j, 0).normalized() : axis_of(j, 0).cross(axis_of(j, 1)).normalized();
}

// The larger side of a range, signed, times the share (a knee bends forward, not back).
double bend_amplitude(const JointSpec& j, int a) {
  const double lo = j.min_angle_rad[a], hi = j.max_angle_rad[a];
  const double side = std::fabs(hi) >= std::fabs(lo) ? hi : lo;
  const double amplitude = kRangeShare * side;
  return std::fabs(amplitude) < kMinAmplitudeRad ? std::copysign(kMinAmplitudeRad, side)
                                                 : amplitude;
}

// A turn each way about a two-axis joint's axis: half the narrower side of its range.
double swing_amplitude(const JointSpec& j, int a) {
  const double side = std::min(std::fabs(j.min_angle_rad[a]), std::fabs(j.max_angle_rad[a]));
  return std::max(kMinAmplitudeRad, kRangeShare * side);
}

// The joint's rotation at time t of its functional motion, starting and ending at rest.
Eigen::Quaterniond functional_rotation(const JointSpec& j, double t, double phase) {
  const double w = 2 * kPi / kCycleS;
  if (j.dof == 1) {
    const double angle = bend_amplitude(j, 0) * 0.5 * (1 - std::cos(w * t + phase));
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis_of(j, 0)));
  }
  // A figure of eight: both axes from rest, the second at twice the rate.
  const double a = swing_amplitude(j, 0) * std::sin(w * t);
  const double b = swing_amplitude(j, 1) * std::sin(2 * w * t);
  return Eigen::Quaterniond(Eigen::AngleAxisd(a, axis_of(j, 0))) *
         Eigen::Quaterniond(Eigen::AngleAxisd(b, axis_of(j, 1)));
}

std::vector<Eigen::Quaterniond> clip_joint_track(const bvh::Clip& clip, int joint) {
  std::vector<Eigen::Quaterniond> out;
  for (int f = 0; f < clip.frame_count; ++f) out.push_back(bvh::local_rotation(clip, f, joint));
  return out;
}

}  // namespace

FunctionalSession functional_session(const ClipInput& input, const log::KnownTopology& suit,
                                     double hold_s) {
  FunctionalSession session;
  const sim::SuitRetarget& map = input.map;
  for (int i = 1; i < suit.count; ++i) {
    const JointSpec& table = topologies::kSuit23Joints[i];
    const int parent = suit.segments[i].parent;
    if ((table.dof != 1 && table.dof != 2) || !suit.segments[i].has_sensor ||
        !suit.segments[parent].has_sensor)
      continue;
    const int joint = map.clip_joint_of_segment[i];
    // The suit's joint must be the clip's: its parent segment on the clip joint's parent.
    if (joint < 0 || input.clip.joints[joint].parent != map.clip_joint_of_segment[parent]) continue;
    const calibration::AxisFit truth =
        calibration::fit_joint_axes(clip_joint_track(input.clip, joint), table);
    if (truth.outcome != calibration::AxisFitOutcome::kFitted) continue;
    FunctionalJoint fj;
    fj.segment = i;
    fj.truth = truth.joint;
    session.joints.push_back(fj);
  }
  const double rate = input.board_rate_hz;
  const int hold = static_cast<int>(hold_s * rate + 0.5);
  const int motion = static_cast<int>(kFunctionalMotionS * rate + 0.5);
  bvh::Clip body = input.clip;  // the clip's skeleton, every joint at rest
  body.frame_count = hold + motion;
  body.frame_time_s = 1.0 / rate;
  body.values.assign(size_t(body.frame_count) * body.channel_count(), 0.0);
  session.facing_true_rad = input.wearer_facing_rad;
  const Eigen::Quaterniond facing(
      Eigen::AngleAxisd(input.wearer_facing_rad, Eigen::Vector3d::UnitY()));
  for (int f = 0; f < body.frame_count; ++f) bvh::set_local_rotation(body, f, 0, facing);
  for (int f = hold; f < body.frame_count; ++f) {
    const double t = (f - hold) / rate;
    for (size_t k = 0; k < session.joints.size(); ++k) {
      const FunctionalJoint& fj = session.joints[k];
      bvh::set_local_rotation(body, f, map.clip_joint_of_segment[fj.segment],
                              functional_rotation(fj.truth, t, 0.7 * double(k)));
    }
  }
  session.truth_board = sim::suit_truth(body, map);
  session.motion_begin = hold;
  return session;
}

void fit_functional_axes(const OrientationSeq& device_world, const log::KnownTopology& suit,
                         const float (*pose_reference)[4], FunctionalSession* session) {
  std::vector<int> segments;
  for (const FunctionalJoint& fj : session->joints) segments.push_back(fj.segment);
  const calibration::StreamedFunctionalFit fit = calibration::fit_streamed_functional_motion(
      device_world, session->motion_begin, static_cast<int>(device_world.size()), suit.segments,
      topologies::kSuit23Joints, pose_reference, segments);
  session->facing_hinges = fit.facing_hinges;
  session->facing_fitted_rad = fit.facing_rad;
  for (size_t k = 0; k < session->joints.size(); ++k) {
    FunctionalJoint& fj = session->joints[k];
    fj.fitted = fit.joints[k].fit;
    if (fj.fitted.outcome != calibration::AxisFitOutcome::kFitted) continue;
    // A hinge's axis has a sense (its range's); a plane's normal has none.
    double c = direction_of(fj.fitted.joint).dot(direction_of(fj.truth));
    if (fj.truth.dof == 2) c = std::fabs(c);
    fj.axis_error_deg = std::acos(std::clamp(c, -1.0, 1.0)) / kDeg;
  }
}

}  // namespace suitkf::simrun

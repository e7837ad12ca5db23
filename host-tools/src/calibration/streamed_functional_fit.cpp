#include "suitkf/calibration/streamed_functional_fit.hpp"

#include <algorithm>

#include "suitkf/calibration/wearer_facing.hpp"

namespace suitkf::calibration {
namespace {

Eigen::Vector3d first_axis(const JointSpec& j) {
  return Eigen::Vector3d(j.axes[0][0], j.axes[0][1], j.axes[0][2]);
}

Eigen::Quaterniond reference_of(const float (*pose_reference)[4], int segment) {
  const float* q = pose_reference[segment];
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

// The joint's rotation in the pose: conj(reference_parent) reference_child, in the frames of the
// pose's mountings and in those turned to any facing alike (facing_turn: reference turn =
// R_Y(facing) reference).
Eigen::Quaterniond rest_of(const float (*pose_reference)[4], int parent, int child) {
  return reference_of(pose_reference, parent).conjugate() * reference_of(pose_reference, child);
}

// conj(q_world_parent turn_parent) (q_world_child turn_child) over frames [first, end).
std::vector<Eigen::Quaterniond> relative_track(const StreamedOrientations& world, int first,
                                               int end, int parent, int child,
                                               const Eigen::Quaterniond& turn_parent,
                                               const Eigen::Quaterniond& turn_child) {
  std::vector<Eigen::Quaterniond> out;
  for (int f = first; f < end; ++f)
    out.push_back((world[f][parent] * turn_parent).conjugate() * (world[f][child] * turn_child));
  return out;
}

// The frames of `relative` in which the joint moved away from `rest`, each widened by the
// margin (streamed_functional_fit.hpp).
std::vector<Eigen::Quaterniond> moving_frames(const std::vector<Eigen::Quaterniond>& relative,
                                              const Eigen::Quaterniond& rest,
                                              const StreamedFitSettings& settings) {
  const int n = static_cast<int>(relative.size());
  const double bound = settings.rest_deg * 3.14159265358979323846 / 180.0;
  std::vector<char> moved(size_t(n), 0);
  for (int f = 0; f < n; ++f) {
    if (rest.angularDistance(relative[size_t(f)]) <= bound) continue;
    for (int g = std::max(0, f - settings.margin_frames);
         g <= std::min(n - 1, f + settings.margin_frames); ++g)
      moved[size_t(g)] = 1;
  }
  std::vector<Eigen::Quaterniond> out;
  for (int f = 0; f < n; ++f)
    if (moved[size_t(f)]) out.push_back(relative[size_t(f)]);
  return out;
}

}  // namespace

std::vector<int> functional_joint_segments(const Segment* segments, const JointSpec* joints,
                                           int count) {
  std::vector<int> out;
  for (int i = 1; i < count; ++i) {
    const int parent = segments[i].parent;
    if ((joints[i].dof == 1 || joints[i].dof == 2) && segments[i].has_sensor && parent >= 0 &&
        segments[parent].has_sensor)
      out.push_back(i);
  }
  return out;
}

StreamedFunctionalFit fit_streamed_functional_motion(const StreamedOrientations& world, int first,
                                                     int end, const Segment* segments,
                                                     const JointSpec* joints,
                                                     const float (*pose_reference)[4],
                                                     const std::vector<int>& joint_segments,
                                                     const StreamedFitSettings& settings) {
  StreamedFunctionalFit out;
  const Eigen::Quaterniond none = Eigen::Quaterniond::Identity();
  // The hinges in the frames of the pose's mountings: the wearer's facing.
  std::vector<HingeInPose> hinges;
  for (const int segment : joint_segments) {
    const JointSpec& table = joints[segment];
    if (table.dof != 1) continue;
    const int parent = segments[segment].parent;
    const std::vector<Eigen::Quaterniond> relative =
        moving_frames(relative_track(world, first, end, parent, segment, none, none),
                      rest_of(pose_reference, parent, segment), settings);
    const AxisFit fit = fit_joint_axes(relative, table, settings.axes);
    if (fit.outcome != AxisFitOutcome::kFitted) continue;
    Eigen::Vector3d axis = first_axis(fit.joint);
    axis *= flexion_sign(relative, axis, table);
    hinges.push_back({axis, first_axis(table), reference_of(pose_reference, parent)});
  }
  out.facing_hinges = static_cast<int>(hinges.size());
  out.facing_rad = wearer_facing_rad(hinges);
  // Every joint in the frames of the turned mountings.
  for (const int segment : joint_segments) {
    const int parent = segments[segment].parent;
    const std::vector<Eigen::Quaterniond> relative = moving_frames(
        relative_track(world, first, end, parent, segment,
                       facing_turn(reference_of(pose_reference, parent), out.facing_rad),
                       facing_turn(reference_of(pose_reference, segment), out.facing_rad)),
        rest_of(pose_reference, parent, segment), settings);
    out.joints.push_back({segment, fit_joint_axes(relative, joints[segment], settings.axes)});
  }
  return out;
}

}  // namespace suitkf::calibration

// Constraint violations the view colours: a joint whose rotation about one of its allowed axes
// (the rotation vector of q_parent_joint projected on the axis, as joint_constraints.hpp and
// metrics::constraint_figures measure it) is outside the joint's range.
#pragma once

#include <string>
#include <vector>

#include "suitkf/view/track.hpp"

namespace suitkf::view {

// A joint counts as violating when it is outside its range by more than this: the tolerance of
// metrics::constraint_figures' range_violations, so the view and `suitkf figures` agree.
inline constexpr double kRangeToleranceDeg = 1.0;

// The joint ranges of a shipped topology (suit23_joints.hpp, cmu31_joints.hpp) by its name, one
// per joint; empty if the name is not a shipped topology or the count differs.
std::vector<JointSpec> known_joint_ranges(const std::string& topology, int joint_count);

// The joints of one pose (q_world: 4 per joint, w x y z) outside their ranges. Empty when the
// skeleton has no ranges.
std::vector<JointViolation> joint_violations(const Skeleton& skeleton,
                                             const std::vector<double>& q_world);

}  // namespace suitkf::view

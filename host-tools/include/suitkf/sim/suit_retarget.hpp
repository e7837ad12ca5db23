// Between a mocap clip's skeleton and the suit's: which clip joint drives each suit segment (the
// simulator's ground truth), and how the suit's output goes back into the clip's own skeleton
// (so that the result compares frame for frame with the clip).
//
// Both skeletons are world-aligned in their rest pose (no rest rotations, Y up, arms along X),
// but the CMU subject's hinges are not the suit's: its knees bend about an axis 20 deg off the
// suit's (the rest femur is abducted 20 deg) and its elbows 30 deg off (cmu31_joints.hpp, exact in
// the data). So each suit segment gets a fixed frame change q_joint_segment: for every hinge of
// the suit, the rotation taking the suit's hinge axis onto the clip's, applied to the hinge's
// parent and everything below it (thigh, shank, foot, toe; upper arm, forearm, hand). A segment's
// world orientation is then q_world_joint * q_joint_segment: the suit's knee and elbow are exact
// hinges about their own axes, the joints above them (hip, shoulder) take the constant offset,
// and the joints below are the clip's, conjugated. Clip joints with no suit
// segment (fingers, thumbs, the second neck joint) get the identity relative to their parent in
// the output: nothing measures them, and copying the truth there would flatter the result.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/log/known_topologies.hpp"

namespace suitkf::sim {

struct SuitRetarget {
  const log::KnownTopology* suit = nullptr;
  std::vector<int> clip_joint_of_segment;  // per suit segment: the clip joint that drives it
  std::vector<int> segment_of_clip_joint;  // per clip joint: the suit segment written back, or -1
  // The clip joints whose suit segment carries a sensor: the report's error covers these.
  std::vector<int> sensor_joints;
  // Per suit segment: its frame in the clip joint's (identity where no hinge is above it).
  std::vector<Eigen::Quaterniond> q_joint_segment;
};

// The CMU skeleton (data/mocap/cmu) onto the 23-segment suit, by joint name, with the hinge
// frame changes (align_hinges false: all identity, the suit's frames are the clip's). False with
// *error naming the first missing joint.
bool retarget_to_suit23(const bvh::Clip& clip, SuitRetarget* out, std::string* error,
                        bool align_hinges = true);

// frames x suit segments: the world orientation of each segment in each clip frame.
std::vector<std::vector<Eigen::Quaterniond>> suit_truth(const bvh::Clip& clip,
                                                        const SuitRetarget& map);

// A copy of `clip` (same joints, channels, frame count) whose rotations come from per-frame suit
// segment world orientations and whose root position from `root_m` (metres; empty: keep the
// clip's). `metres_per_unit` converts to the clip's length unit.
bvh::Clip suit_to_clip(const bvh::Clip& clip, const SuitRetarget& map,
                       const std::vector<std::vector<Eigen::Quaterniond>>& suit_world,
                       const std::vector<Eigen::Vector3d>& root_m, double metres_per_unit);

}  // namespace suitkf::sim

// Between a mocap clip's skeleton and the suit's: which clip joint drives each suit segment (the
// simulator's ground truth), and how the suit's output goes back into the clip's own skeleton
// (so that the result compares frame for frame with the clip).
//
// Both skeletons are world-aligned in their rest pose (no rest rotations, Y up, arms along X),
// so a segment's world orientation is its joint's world orientation. Clip joints with no suit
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
};

// The CMU skeleton (data/mocap/cmu) onto the 23-segment suit, by joint name. False with *error
// naming the first missing joint.
bool retarget_to_suit23(const bvh::Clip& clip, SuitRetarget* out, std::string* error);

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

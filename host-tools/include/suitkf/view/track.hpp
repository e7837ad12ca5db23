// What the 3D view draws: a skeleton and its poses over time, whatever they came from (a suitkf
// log, a BVH clip, a live controller). Every pose is the world orientation of each segment and
// the root position, as the suit link sends it, so the page does the forward kinematics itself.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/estimator/body_model.hpp"

namespace suitkf::view {

struct SkeletonJoint {
  std::string name;
  int parent = -1;                 // index into Skeleton::joints, -1 for the root
  double offset_m[3] = {0, 0, 0};  // joint position in the parent's frame, metres
};

struct Skeleton {
  std::string name;  // "suit23", "cmu31", or the BVH file's name
  std::vector<SkeletonJoint> joints;
  // One per joint when the skeleton's joint ranges are known (the shipped topologies), else
  // empty: then no constraint violations are computed.
  std::vector<JointSpec> ranges;
};

// A joint outside its range about one of its allowed axes, by more than the tolerance.
struct JointViolation {
  int joint = 0;
  double excess_deg = 0;  // how far outside, the worst axis
};

struct TrackFrame {
  uint32_t sequence = 0;      // device sequence number (BVH: the frame index)
  double time_s = 0;          // from the track's first frame (device clock; BVH: f * frame time)
  uint64_t host_time_us = 0;  // Unix time the host received it (0 for a BVH clip)
  double root_m[3] = {0, 0, 0};
  std::vector<double> q_world;  // 4 per joint, w x y z: q_world_segment
  std::vector<uint8_t> status;  // protocol::SegmentStatus per joint (0 = fresh for a BVH clip)
  std::vector<JointViolation> violations;
};

struct Track {
  std::string label;    // "filtered", "raw"
  std::string source;   // the file it came from, or the device spec
  std::string summary;  // one line: frames, gaps
  Skeleton skeleton;
  std::vector<TrackFrame> frames;  // in time order
};

}  // namespace suitkf::view

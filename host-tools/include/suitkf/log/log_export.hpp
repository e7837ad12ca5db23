// A logged pose stream in the formats animation and analysis tools import.
//
// BVH: the suit's skeleton (bone offsets in centimetres, the unit Blender, MotionBuilder and Maya
// assume for BVH), root with position + ZXY rotation channels, every other joint ZXY rotation;
// one frame per device frame period. Frames the host missed (sequence gaps) are filled by holding
// the last received pose, so that time stays uniform and frame numbers match the device's.
// CSV: one row per received frame: sequence, device and host time, root position (m), and per
// segment the world quaternion (w x y z) and its status.
#pragma once

#include <string>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/log/pose_stream.hpp"

namespace suitkf::log {

struct BvhExport {
  bvh::Clip clip;
  int filled_frames = 0;  // frames inserted for sequence gaps
};

// The suit's skeleton as a BVH clip without frames (the channel layout above, end sites on the
// leaves).
bvh::Clip suit_skeleton(const KnownTopology& suit);

// frame_time_s <= 0: taken from the hello's nominal rate, else from the device timestamps.
BvhExport poses_to_bvh(const PoseStream& stream, const KnownTopology& suit, double frame_time_s);
std::string poses_to_csv(const PoseStream& stream, const KnownTopology& suit);

}  // namespace suitkf::log

// What the device loop needs to know about a suit: its segment table and joint specs (constexpr
// data in flash, boards/common/include/suitkf/boards/suit_definition.hpp), which bus id each
// segment's sensor answers to, and the reference orientation of every segment in each
// calibration pose.
#pragma once

#include <cstdint>

#include "suitkf/estimator/body_model.hpp"

namespace suitkf::firmware {

inline constexpr uint8_t kNoSensorId = 0;  // SuitConfig::sensor_ids: the segment has no sensor

struct SuitConfig {
  const Segment* segments = nullptr;  // parents before children, segment 0 the root
  const JointSpec* joints = nullptr;  // one per segment, or null: every joint free
  int count = 0;
  const uint8_t* sensor_ids = nullptr;  // per segment: bus id of its sensor, kNoSensorId if none
  // q_world_segment of every segment while the wearer stands in the pose (scalar first).
  const float (*n_pose)[4] = nullptr;
  const float (*t_pose)[4] = nullptr;
  uint32_t topology_hash = 0;  // sent in the hello so that the host can check its model
};

// FNV-1a over each segment's name and parent: two suits with the same tree and names hash alike,
// whatever their offsets (the host keeps its own offsets).
constexpr uint32_t topology_hash(const Segment* segments, int count) {
  uint32_t h = 2166136261u;
  for (int i = 0; i < count; ++i) {
    for (const char* c = segments[i].name; *c != '\0'; ++c) {
      h = (h ^ static_cast<uint8_t>(*c)) * 16777619u;
    }
    h = (h ^ static_cast<uint8_t>(segments[i].parent)) * 16777619u;
  }
  return h;
}

}  // namespace suitkf::firmware

// What the device loop needs to know about a suit: its segment table and joint specs (constexpr
// data in flash, boards/common/include/suitkf/boards/suit_definition.hpp), which bus id each
// segment's sensor answers to, and the reference orientation of every segment in each
// calibration pose.
#pragma once

#include <cstdint>

#include "suitkf/estimator/body_model.hpp"
#include "suitkf/estimator/topology_hash.hpp"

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

// The hello's topology_hash is suitkf::topology_hash (estimator/topology_hash.hpp): the same
// fingerprint the host tools look suits up by.
using suitkf::topology_hash;

}  // namespace suitkf::firmware

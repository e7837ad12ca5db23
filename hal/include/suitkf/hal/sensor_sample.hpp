// One segment's orientation sample as the device loop receives it, whatever bus it came over.
#pragma once

#include <cstdint>

#include "suitkf/hal/clock.hpp"

namespace suitkf::hal {

enum class SampleStatus : uint8_t {
  kFresh = 0,  // measured for this sampling instant
  kStale,      // the newest sample is from an earlier instant (late node)
  kMissing,    // nothing from this sensor yet, or it timed out
  kFault,      // the node reported an error (heartbeat/error frame, self-test, bad data)
};

struct SensorSample {
  uint8_t segment = 0;    // index into the suit's segment table
  uint8_t sensor_id = 0;  // bus-level id (CAN node id, serial port index)
  SampleStatus status = SampleStatus::kMissing;
  TimeUs timestamp_us = 0;  // when it was measured, in the board Clock's time base
  // q_world_sensor, scalar first (docs/conventions.md).
  float q_wxyz[4] = {1.0f, 0.0f, 0.0f, 0.0f};
  bool has_rate = false;
  float rate_rad_s[3] = {0.0f, 0.0f, 0.0f};  // sensor frame
};

}  // namespace suitkf::hal

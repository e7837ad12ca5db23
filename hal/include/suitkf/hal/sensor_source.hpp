// Where the device loop gets its samples: the suit's CAN nodes, serial sensors, a simulator.
// One sampling instant at a time: begin_instant() triggers it (the CAN SYNC frame), collect()
// hands over whatever has arrived for it until the deadline.
#pragma once

#include <cstddef>

#include "suitkf/hal/clock.hpp"
#include "suitkf/hal/io_status.hpp"
#include "suitkf/hal/sensor_sample.hpp"

namespace suitkf::hal {

class SensorSource {
 public:
  virtual IoStatus begin_instant(TimeUs now_us) = 0;
  // Writes up to `capacity` samples into `out` and sets *count; returns kOk even when *count is
  // 0 at the deadline (a late sensor is the loop's business: it predicts and flags stale).
  virtual IoStatus collect(SensorSample* out, size_t capacity, size_t* count,
                           TimeUs deadline_us) = 0;

 protected:
  ~SensorSource() = default;
};

}  // namespace suitkf::hal

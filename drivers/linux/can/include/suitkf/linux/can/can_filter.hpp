// An acceptance filter as the board states it, and its CAN_RAW form. A frame passes when
// (frame id & mask) == (id & mask) and its id format (standard / extended) is the filter's:
// standard 0x123 and extended 0x123 are different messages. RTR frames pass like data frames.
#pragma once

#include <linux/can.h>

#include <cstdint>

namespace suitkf::linux_can {

struct CanFilter {
  uint32_t id = 0;
  uint32_t mask = 0;  // the id bits that must match; 0 accepts every id of this format
  bool extended = false;
};

can_filter to_can_raw_filter(const CanFilter& filter);

}  // namespace suitkf::linux_can

// The Linux board's hal::Clock: CLOCK_MONOTONIC in microseconds, and an absolute-deadline sleep
// (clock_nanosleep TIMER_ABSTIME), so that the frame grid does not drift with the work per frame.
#pragma once

#include "suitkf/hal/clock.hpp"

namespace suitkf::linux_board {

class MonotonicClock final : public hal::Clock {
 public:
  hal::TimeUs now_us() const override;
  void sleep_until_us(hal::TimeUs deadline) override;
};

}  // namespace suitkf::linux_board

// The device loop's monotonic time base. Microseconds since an arbitrary start; never goes back.
// 64 bits so that it never wraps in practice (584 000 years), unlike 32-bit sensor counters.
#pragma once

#include <cstdint>

namespace suitkf::hal {

using TimeUs = uint64_t;

class Clock {
 public:
  virtual TimeUs now_us() const = 0;
  // Returns at or after `deadline` (at once if it has passed); boards may sleep or spin.
  virtual void sleep_until_us(TimeUs deadline) = 0;

 protected:
  ~Clock() = default;  // not deleted through the interface: boards own their clocks statically
};

}  // namespace suitkf::hal

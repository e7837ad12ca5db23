// A deadline on CLOCK_MONOTONIC, so that a poll() loop keeps one overall timeout however often
// it wakes up.
#pragma once

#include <cstdint>

namespace suitkf::linux_common {

class MonotonicDeadline {
 public:
  explicit MonotonicDeadline(uint32_t timeout_ms);
  // Milliseconds left, rounded up so that poll() never wakes just before the deadline; 0 once
  // it has passed.
  int remaining_ms() const;

 private:
  int64_t deadline_ns_;
};

}  // namespace suitkf::linux_common

#include "suitkf/linux/common/monotonic_deadline.hpp"

#include <time.h>

namespace suitkf::linux_common {
namespace {

int64_t now_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

}  // namespace

MonotonicDeadline::MonotonicDeadline(uint32_t timeout_ms)
    : deadline_ns_(now_ns() + static_cast<int64_t>(timeout_ms) * 1000000) {}

int MonotonicDeadline::remaining_ms() const {
  const int64_t left_ns = deadline_ns_ - now_ns();
  if (left_ns <= 0) return 0;
  return static_cast<int>((left_ns + 999999) / 1000000);
}

}  // namespace suitkf::linux_common

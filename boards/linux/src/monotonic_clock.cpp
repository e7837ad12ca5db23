#include "suitkf/boards/linux/monotonic_clock.hpp"

#include <time.h>

#include <cerrno>

namespace suitkf::linux_board {

hal::TimeUs MonotonicClock::now_us() const {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<hal::TimeUs>(t.tv_sec) * 1000000u +
         static_cast<hal::TimeUs>(t.tv_nsec) / 1000u;
}

void MonotonicClock::sleep_until_us(hal::TimeUs deadline) {
  timespec t{};
  t.tv_sec = static_cast<time_t>(deadline / 1000000u);
  t.tv_nsec = static_cast<long>((deadline % 1000000u) * 1000u);
  // A signal (SIGTERM) interrupts the sleep: return early, the caller checks its stop flag.
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr);
}

}  // namespace suitkf::linux_board

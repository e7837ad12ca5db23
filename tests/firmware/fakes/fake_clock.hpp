// A clock that moves only when told: by sleep_until_us (the loop's wait for its next instant) and
// by advance() (a fake port or source that "waited"). Deterministic time for host runs of the loop.
#pragma once

#include "suitkf/hal/clock.hpp"

namespace suitkf::fakes {

class FakeClock final : public hal::Clock {
 public:
  hal::TimeUs now_us() const override { return now_; }
  void sleep_until_us(hal::TimeUs deadline) override {
    if (deadline > now_) now_ = deadline;
    ++sleeps_;
  }
  void advance(hal::TimeUs us) { now_ += us; }
  int sleeps() const { return sleeps_; }

 private:
  hal::TimeUs now_ = 1000;  // not 0: a timestamp of 0 must not look special
  int sleeps_ = 0;
};

}  // namespace suitkf::fakes

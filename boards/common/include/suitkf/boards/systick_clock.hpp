// hal::Clock from the Cortex-M SysTick: a 1 kHz interrupt counts milliseconds, the counter's
// current value gives the microseconds within one. Waiting sleeps in WFI (SysTick wakes it).
#pragma once

#include <cstdint>

#include "suitkf/hal/clock.hpp"

namespace suitkf::boards {

class SysTickClock final : public hal::Clock {
 public:
  // Starts SysTick on the processor clock of cpu_hz (a multiple of 1 MHz).
  void start(uint32_t cpu_hz);
  void on_tick() { ms_ = ms_ + 1; }  // from SysTick_Handler (64-bit: read with interrupts off)

  hal::TimeUs now_us() const override;
  void sleep_until_us(hal::TimeUs deadline) override;

  // QEMU test images only (see CmsdkUart::set_paced): time stands still between freeze() and
  // thaw(), which then moves it on by `advance_us`. SysTick itself keeps running.
  void freeze();
  void thaw(hal::TimeUs advance_us);
  hal::TimeUs raw_us() const;  // SysTick time, never frozen

 private:
  hal::TimeUs hidden_us_ = 0;  // frozen time taken out of raw_us()
  hal::TimeUs frozen_at_us_ = 0;
  hal::TimeUs raw_at_freeze_us_ = 0;
  bool frozen_ = false;
  volatile uint64_t ms_ = 0;
  uint32_t ticks_per_us_ = 1;
  uint32_t reload_ = 0;
};

}  // namespace suitkf::boards

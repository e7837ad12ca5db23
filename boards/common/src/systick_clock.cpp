#include "suitkf/boards/systick_clock.hpp"

#include "suitkf/boards/cortex_m.hpp"

namespace suitkf::boards {

using cortex_m::reg;
constexpr uint32_t kIcsr = 0xE000ED04;
constexpr uint32_t kPendStSet = 1u << 26;

void SysTickClock::start(uint32_t cpu_hz) {
  ticks_per_us_ = cpu_hz / 1000000u;
  reload_ = cpu_hz / 1000u - 1u;
  reg(cortex_m::kSysTickLoad) = reload_;
  reg(cortex_m::kSysTickVal) = 0;
  reg(cortex_m::kSysTickCtrl) = 0x7;  // processor clock, interrupt, enable
}

hal::TimeUs SysTickClock::raw_us() const {
  // With interrupts off the tick count cannot move; a wrap of the counter that the interrupt has
  // not counted yet shows as a pending SysTick (ICSR.PENDSTSET): count it here, and re-read the
  // counter so that it pairs with the adjusted milliseconds.
  cortex_m::CriticalSection cs;
  uint64_t ms = ms_;
  uint32_t val = reg(cortex_m::kSysTickVal);
  if ((reg(kIcsr) & kPendStSet) != 0) {
    val = reg(cortex_m::kSysTickVal);
    ++ms;
  }
  return ms * 1000u + (reload_ - val) / ticks_per_us_;
}

hal::TimeUs SysTickClock::now_us() const { return frozen_ ? frozen_at_us_ : raw_us() - hidden_us_; }

void SysTickClock::freeze() {
  frozen_at_us_ = now_us();
  raw_at_freeze_us_ = raw_us();
  frozen_ = true;
}

void SysTickClock::thaw(hal::TimeUs advance_us) {
  hidden_us_ += (raw_us() - raw_at_freeze_us_) - advance_us;
  frozen_ = false;
}

void SysTickClock::sleep_until_us(hal::TimeUs deadline) {
  while (now_us() < deadline) cortex_m::wait_for_interrupt();
}

}  // namespace suitkf::boards

#include "suitkf/boards/cmsdk_uart.hpp"

#include "suitkf/boards/cortex_m.hpp"

namespace suitkf::boards {
namespace {

// Register offsets and bits (ARM DDI 0479, APB UART).
constexpr uint32_t kData = 0x00;
constexpr uint32_t kState = 0x04;  // bit 0 TX full, 1 RX full, 2 TX overrun, 3 RX overrun
constexpr uint32_t kCtrl = 0x08;   // bit 0 TX en, 1 RX en, 2 TX int, 3 RX int, 5 RX overrun int
constexpr uint32_t kIntClear = 0x0C;
constexpr uint32_t kBaudDiv = 0x10;
constexpr uint32_t kTxFull = 1u << 0;
constexpr uint32_t kRxFull = 1u << 1;
constexpr uint32_t kRxOverrun = 1u << 3;
constexpr uint32_t kTxEnable = 1u << 0;
constexpr uint32_t kRxEnable = 1u << 1;
constexpr uint32_t kRxInterrupt = 1u << 3;
constexpr uint32_t kRxIntStatus = 1u << 1;
constexpr uint32_t kSpinsPerClockRead = 256;

}  // namespace

using cortex_m::reg;

void CmsdkUart::start(uint32_t bauddiv, const hal::Clock* clock) {
  clock_ = clock;
  reg(base_ + kBaudDiv) = bauddiv < 16 ? 16 : bauddiv;
  reg(base_ + kCtrl) = kTxEnable | kRxEnable | kRxInterrupt;
  cortex_m::enable_irq(rx_irq_);
}

void CmsdkUart::drain_hardware() {
  // Clear the interrupt before reading, so that a byte arriving after the last read raises it
  // again instead of being left behind unsignalled.
  reg(base_ + kIntClear) = kRxIntStatus;
  for (;;) {
    const uint32_t state = reg(base_ + kState);
    if (state & kRxOverrun) {
      overrun_ = true;
      reg(base_ + kState) = kRxOverrun;  // write 1 to clear
    }
    if (!(state & kRxFull)) break;
    if (ring_.full()) {
      reg(base_ + kCtrl) = reg(base_ + kCtrl) & ~kRxInterrupt;
      rx_masked_ = true;
      return;
    }
    const uint8_t b = static_cast<uint8_t>(reg(base_ + kData));
    ring_.push(b);
    if (paced_ != nullptr) {
      end_.push(b);
      if (end_.seen()) input_ended_ = true;
    }
    received_ = received_ + 1;
  }
}

void CmsdkUart::on_rx_interrupt() { drain_hardware(); }

size_t CmsdkUart::pop_and_refill(uint8_t* dst, size_t capacity, bool* overrun) {
  cortex_m::CriticalSection cs;
  const size_t n = ring_.pop(dst, capacity);
  if (rx_masked_) {  // room again: take what waited in the UART, then let it interrupt
    drain_hardware();
    if (!ring_.full()) {
      rx_masked_ = false;
      reg(base_ + kCtrl) = reg(base_ + kCtrl) | kRxInterrupt;
      // QEMU 7.2's CMSDK UART flags a receive interrupt only for a byte that arrives while it is
      // enabled, not for one already waiting when it is enabled. A byte that came after the
      // drain above would wait unsignalled and keep every later one out: the paced image then
      // waited in WFI for good (issue 8). Drain again, now that any later byte does interrupt.
      drain_hardware();
    }
  }
  *overrun = overrun_;
  overrun_ = false;
  return n;
}

bool CmsdkUart::paced_wait(uint32_t timeout_ms) {
  paced_->freeze();
  for (;;) {
    cortex_m::CriticalSection cs;  // WFI wakes on a pending interrupt even with PRIMASK set
    if (!ring_.empty() || rx_masked_) break;
    if (input_ended_) {
      paced_->thaw(hal::TimeUs{timeout_ms} * 1000u);
      return false;
    }
    cortex_m::wait_for_interrupt();
  }
  paced_->thaw(0);
  return true;
}

hal::IoResult CmsdkUart::read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  bool overrun = false;
  size_t n = pop_and_refill(dst, capacity, &overrun);
  if (n == 0 && !overrun && paced_ != nullptr && timeout_ms > 0) {
    if (!paced_wait(timeout_ms)) return {hal::IoStatus::kTimeout, 0};
    n = pop_and_refill(dst, capacity, &overrun);
  }
  if (n > 0 || overrun || paced_ != nullptr) {
    return {
        overrun ? hal::IoStatus::kOverflow : (n > 0 ? hal::IoStatus::kOk : hal::IoStatus::kTimeout),
        n};
  }
  const hal::TimeUs deadline = clock_->now_us() + hal::TimeUs{timeout_ms} * 1000u;
  for (uint32_t spin = 0;; ++spin) {
    n = pop_and_refill(dst, capacity, &overrun);
    if (n > 0 || overrun) return {overrun ? hal::IoStatus::kOverflow : hal::IoStatus::kOk, n};
    // Spin: the deadline is usually shorter than a SysTick period, which a WFI would wait out.
    // The clock is read every kSpinsPerClockRead turns only: each read is a device access.
    if (spin % kSpinsPerClockRead == kSpinsPerClockRead - 1 && clock_->now_us() >= deadline) {
      return {hal::IoStatus::kTimeout, 0};
    }
  }
}

hal::IoResult CmsdkUart::write(const uint8_t* src, size_t size, uint32_t timeout_ms) {
  const hal::TimeUs deadline = clock_->now_us() + hal::TimeUs{timeout_ms} * 1000u;
  for (size_t i = 0; i < size; ++i) {
    while (reg(base_ + kState) & kTxFull) {
      if (clock_->now_us() >= deadline) return {hal::IoStatus::kTimeout, i};
    }
    reg(base_ + kData) = src[i];
  }
  return {hal::IoStatus::kOk, size};
}

}  // namespace suitkf::boards

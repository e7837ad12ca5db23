#include "stm32_usart.hpp"

#include "suitkf/boards/cortex_m.hpp"

namespace suitkf::boards::stm32 {
namespace {

constexpr uint32_t kSr = 0x00, kDr = 0x04, kBrr = 0x08, kCr1 = 0x0C;
constexpr uint32_t kSrOre = 1u << 3, kSrRxne = 1u << 5, kSrTxe = 1u << 7;
constexpr uint32_t kCr1Re = 1u << 2, kCr1Te = 1u << 3, kCr1Rxneie = 1u << 5, kCr1Ue = 1u << 13;
constexpr uint32_t kSpinsPerClockRead = 256;
constexpr uint32_t kNvicIcer = 0xE000E180;  // NVIC_ICER0.. (ARMv7-M ARM B3.4)

// QEMU 7.2's STM32F2xx USART model raises its interrupt on RXNE with RXNEIE set but lowers it
// only when DR is read: clearing RXNEIE leaves the line high, and the handler would be entered
// again and again (the image then spent all its time there and never served the host). So a
// full ring masks the interrupt in the NVIC as well; on silicon clearing RXNEIE alone would do.
void nvic_disable(int irq) {
  cortex_m::reg(kNvicIcer + 4u * (static_cast<uint32_t>(irq) / 32u)) =
      1u << (static_cast<uint32_t>(irq) % 32u);
}

}  // namespace

using cortex_m::reg;

void Usart::start(uint32_t bus_hz, uint32_t baud, const hal::Clock* clock) {
  clock_ = clock;
  reg(base_ + kBrr) = (bus_hz + baud / 2) / baud;  // oversampling by 16: mantissa.fraction
  reg(base_ + kCr1) = kCr1Ue | kCr1Te | kCr1Re | kCr1Rxneie;
  cortex_m::enable_irq(irq_);
}

void Usart::drain_hardware() {
  for (;;) {
    const uint32_t sr = reg(base_ + kSr);
    if (sr & kSrOre) overrun_ = true;  // cleared by the SR-then-DR read below
    if (!(sr & kSrRxne)) {
      if (sr & kSrOre) {
        const uint32_t discarded = reg(base_ + kDr);  // completes the clear of ORE
        (void)discarded;
      }
      return;
    }
    if (ring_.full()) {
      reg(base_ + kCr1) = reg(base_ + kCr1) & ~kCr1Rxneie;
      nvic_disable(irq_);
      rx_masked_ = true;
      return;
    }
    const uint8_t b = static_cast<uint8_t>(reg(base_ + kDr));
    ring_.push(b);
    if (paced_ != nullptr) end_.push(b);
    received_ = received_ + 1;
  }
}

void Usart::on_interrupt() { drain_hardware(); }

size_t Usart::pop_and_refill(uint8_t* dst, size_t capacity, bool* overrun) {
  cortex_m::CriticalSection cs;
  const size_t n = ring_.pop(dst, capacity);
  if (rx_masked_) {
    drain_hardware();
    if (!ring_.full()) {
      rx_masked_ = false;
      reg(base_ + kCr1) = reg(base_ + kCr1) | kCr1Rxneie;
      cortex_m::enable_irq(irq_);
    }
  }
  *overrun = overrun_;
  overrun_ = false;
  return n;
}

bool Usart::paced_wait(uint32_t timeout_ms) {
  paced_->freeze();
  for (;;) {
    cortex_m::CriticalSection cs;  // WFI wakes on a pending interrupt even with PRIMASK set
    if (!ring_.empty() || rx_masked_) break;
    if (end_.seen()) {  // the stream is over: time out as the host runs' fake port does
      paced_->thaw(hal::TimeUs{timeout_ms} * 1000u);
      return false;
    }
    cortex_m::wait_for_interrupt();
  }
  paced_->thaw(0);
  return true;
}

hal::IoResult Usart::read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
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
    if (spin % kSpinsPerClockRead == kSpinsPerClockRead - 1 && clock_->now_us() >= deadline) {
      return {hal::IoStatus::kTimeout, 0};
    }
  }
}

hal::IoResult Usart::write(const uint8_t* src, size_t size, uint32_t timeout_ms) {
  const hal::TimeUs deadline = clock_->now_us() + hal::TimeUs{timeout_ms} * 1000u;
  for (size_t i = 0; i < size; ++i) {
    while (!(reg(base_ + kSr) & kSrTxe)) {
      if (clock_->now_us() >= deadline) return {hal::IoStatus::kTimeout, i};
    }
    reg(base_ + kDr) = src[i];
  }
  return {hal::IoStatus::kOk, size};
}

}  // namespace suitkf::boards::stm32

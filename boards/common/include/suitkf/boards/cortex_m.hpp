// The few ARMv7-M core registers the boards use (ARMv7-M Architecture Reference Manual, B3):
// SysTick, the NVIC enable registers, PRIMASK for critical sections, SCB for reset.
#pragma once

#include <cstdint>

namespace suitkf::boards::cortex_m {

#if defined(__arm__)
inline volatile uint32_t& reg(uint32_t address) {
  return *reinterpret_cast<volatile uint32_t*>(address);
}
#else
// Host builds of the drivers (their unit tests, tests/firmware/cmsdk_uart_test.cpp): every
// register access, PRIMASK and WFI go to a model of the device that the test links in, so that
// a byte can be made to arrive between any two accesses.
namespace host {
uint32_t read(uint32_t address);
void write(uint32_t address, uint32_t value);
uint32_t primask();
void set_primask(uint32_t value);
void wait_for_interrupt();
}  // namespace host

class HostRegister {
 public:
  explicit HostRegister(uint32_t address) : address_(address) {}
  operator uint32_t() const { return host::read(address_); }
  HostRegister& operator=(uint32_t value) {
    host::write(address_, value);
    return *this;
  }

 private:
  uint32_t address_;
};

inline HostRegister reg(uint32_t address) { return HostRegister(address); }
#endif

inline constexpr uint32_t kSysTickCtrl = 0xE000E010;  // SYST_CSR
inline constexpr uint32_t kSysTickLoad = 0xE000E014;  // SYST_RVR
inline constexpr uint32_t kSysTickVal = 0xE000E018;   // SYST_CVR
inline constexpr uint32_t kNvicIser = 0xE000E100;     // NVIC_ISER0..
inline constexpr uint32_t kScbAircr = 0xE000ED0C;
inline constexpr uint32_t kScbCpacr = 0xE000ED88;

inline void enable_irq(int irq) {
  reg(kNvicIser + 4u * (static_cast<uint32_t>(irq) / 32u)) = 1u
                                                             << (static_cast<uint32_t>(irq) % 32u);
}

// Saves PRIMASK and disables interrupts for the object's lifetime.
class CriticalSection {
 public:
#if defined(__arm__)
  CriticalSection() {
    __asm volatile("mrs %0, primask" : "=r"(primask_));
    __asm volatile("cpsid i" ::: "memory");
  }
  ~CriticalSection() { __asm volatile("msr primask, %0" ::"r"(primask_) : "memory"); }
#else
  CriticalSection() : primask_(host::primask()) { host::set_primask(1); }
  ~CriticalSection() { host::set_primask(primask_); }
#endif
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;

 private:
  uint32_t primask_ = 0;
};

#if defined(__arm__)
inline void wait_for_interrupt() { __asm volatile("wfi"); }
#else
inline void wait_for_interrupt() { host::wait_for_interrupt(); }
#endif

[[noreturn]] inline void system_reset() {
  reg(kScbAircr) = (0x05FAu << 16) | (1u << 2);  // VECTKEY | SYSRESETREQ
  for (;;) {
  }
}

}  // namespace suitkf::boards::cortex_m

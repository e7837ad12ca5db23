// The few ARMv7-M core registers the boards use (ARMv7-M Architecture Reference Manual, B3):
// SysTick, the NVIC enable registers, PRIMASK for critical sections, SCB for reset.
#pragma once

#include <cstdint>

namespace suitkf::boards::cortex_m {

inline volatile uint32_t& reg(uint32_t address) {
  return *reinterpret_cast<volatile uint32_t*>(address);
}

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
  CriticalSection() {
    __asm volatile("mrs %0, primask" : "=r"(primask_));
    __asm volatile("cpsid i" ::: "memory");
  }
  ~CriticalSection() { __asm volatile("msr primask, %0" ::"r"(primask_) : "memory"); }
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;

 private:
  uint32_t primask_ = 0;
};

inline void wait_for_interrupt() { __asm volatile("wfi"); }

[[noreturn]] inline void system_reset() {
  reg(kScbAircr) = (0x05FAu << 16) | (1u << 2);  // VECTKEY | SYSRESETREQ
  for (;;) {
  }
}

}  // namespace suitkf::boards::cortex_m

// Arm semihosting (Arm "Semihosting for AArch32 and AArch64", v2): a BKPT 0xAB with the
// operation in r0 and its argument in r1. QEMU implements it with -semihosting-config
// enable=on: SYS_WRITE0 prints to QEMU's stdout, SYS_EXIT_EXTENDED ends QEMU with the given exit
// status, which is how a QEMU test image hands its result to ctest. On a board without a debugger
// attached BKPT faults, so only images built with SUITKF_SEMIHOSTING use these.
#pragma once

#include <cstdint>

namespace suitkf::boards::semihosting {

inline constexpr uint32_t kSysWrite0 = 0x04;
inline constexpr uint32_t kSysExitExtended = 0x20;
inline constexpr uint32_t kAdpStoppedApplicationExit = 0x20026;

inline uint32_t call(uint32_t op, const void* arg) {
  register uint32_t r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

inline void write(const char* text) { call(kSysWrite0, text); }

[[noreturn]] inline void exit(int status) {
  const uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<uint32_t>(status)};
  call(kSysExitExtended, block);
  for (;;) {
  }
}

// Decimal text of v into buf (at least 11 bytes); returns buf.
inline char* format_u32(uint32_t v, char* buf) {
  char tmp[10];
  int n = 0;
  do {
    tmp[n++] = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v != 0);
  for (int i = 0; i < n; ++i) buf[i] = tmp[n - 1 - i];
  buf[n] = '\0';
  return buf;
}

}  // namespace suitkf::boards::semihosting

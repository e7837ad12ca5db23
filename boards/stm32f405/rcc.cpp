#include "rcc.hpp"

#include "stm32_registers.hpp"
#include "suitkf/boards/cortex_m.hpp"

namespace suitkf::boards::stm32 {

using cortex_m::reg;

namespace {
bool wait_set(uint32_t address, uint32_t mask) {
  for (int i = 0; i < 100000; ++i) {
    if ((reg(address) & mask) == mask) return true;
  }
  return false;
}
}  // namespace

bool start_clocks() {
  // Peripheral clocks first (RM0090 7.3.10, 7.3.13, 7.3.14): GPIOA/B, USART1, USART2, CAN1.
  reg(kRcc + kRccAhb1Enr) |= (1u << 0) | (1u << 1);
  reg(kRcc + kRccApb2Enr) |= 1u << 4;
  reg(kRcc + kRccApb1Enr) |= (1u << 17) | (1u << 25);
  reg(kRcc + kRccCr) |= 1u << 16;                        // HSEON
  if (!wait_set(kRcc + kRccCr, 1u << 17)) return false;  // HSERDY
  // PLL: VCO = 25 MHz / M(25) * N(336) = 336 MHz; SYSCLK = VCO / P(2) = 168; USB = VCO / Q(7) = 48.
  reg(kRcc + kRccPllCfgr) = 25u | (336u << 6) | (0u << 16) | (1u << 22) | (7u << 24);
  reg(kRcc + kRccCr) |= 1u << 24;                            // PLLON
  if (!wait_set(kRcc + kRccCr, 1u << 25)) return false;      // PLLRDY
  reg(kFlashAcr) = 5u | (1u << 8) | (1u << 9) | (1u << 10);  // 5 wait states at 3.3 V, caches
  // AHB /1, APB1 /4, APB2 /2, then switch to the PLL.
  reg(kRcc + kRccCfgr) = (0u << 4) | (5u << 10) | (4u << 13) | 2u;
  for (int i = 0; i < 100000; ++i) {
    if (((reg(kRcc + kRccCfgr) >> 2) & 3u) == 2u) return true;
  }
  return false;
}

}  // namespace suitkf::boards::stm32

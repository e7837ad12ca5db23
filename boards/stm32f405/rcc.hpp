// System clock of the STM32F405 board: 168 MHz from the PLL on a 25 MHz crystal (the Netduino
// Plus 2's), 48 MHz for USB. QEMU models no RCC (its netduinoplus2 runs at 168 MHz regardless),
// so every wait here is bounded and a clock that never locks leaves the chip on its 16 MHz HSI.
#pragma once

#include <cstdint>

namespace suitkf::boards::stm32 {

inline constexpr uint32_t kCpuHz = 168000000;
inline constexpr uint32_t kApb1Hz = kCpuHz / 4;  // 42 MHz: USART2, CAN1
inline constexpr uint32_t kApb2Hz = kCpuHz / 2;  // 84 MHz: USART1

// Returns whether the PLL locked (false under QEMU).
bool start_clocks();

}  // namespace suitkf::boards::stm32

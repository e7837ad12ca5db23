// The STM32F405 registers this board touches, from RM0090 (rev 19): memory map (2.3), RCC (7.3),
// GPIO (8.4), USART (30.6), bxCAN (32.9), USB OTG FS (35.16). Offsets in bytes.
#pragma once

#include <cstdint>

namespace suitkf::boards::stm32 {

inline constexpr uint32_t kRcc = 0x40023800;
inline constexpr uint32_t kRccCr = 0x00, kRccPllCfgr = 0x04, kRccCfgr = 0x08;
inline constexpr uint32_t kRccAhb1Enr = 0x30, kRccAhb2Enr = 0x34, kRccApb1Enr = 0x40,
                          kRccApb2Enr = 0x44;
inline constexpr uint32_t kFlashAcr = 0x40023C00;
inline constexpr uint32_t kGpioA = 0x40020000, kGpioB = 0x40020400;
inline constexpr uint32_t kGpioModer = 0x00, kGpioAfrl = 0x20, kGpioAfrh = 0x24;
inline constexpr uint32_t kUsart1 = 0x40011000, kUsart2 = 0x40004400;
inline constexpr int kUsart1Irq = 37, kUsart2Irq = 38;
inline constexpr uint32_t kCan1 = 0x40006400;
inline constexpr int kCan1Rx0Irq = 20;
inline constexpr uint32_t kOtgFs = 0x50000000;
inline constexpr int kOtgFsIrq = 67;

}  // namespace suitkf::boards::stm32

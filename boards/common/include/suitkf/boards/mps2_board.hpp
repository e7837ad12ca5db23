// The MPS2 family (AN385 Cortex-M3, AN386 Cortex-M4F): the same 25 MHz clock and CMSDK UARTs.
// UART0 carries the sensor bus, UART1 the host link; both at bauddiv 25 (1 Mbaud).
#pragma once

#include "suitkf/boards/board_main.hpp"

namespace suitkf::boards::mps2 {

inline constexpr uint32_t kCpuHz = 25000000;  // AN385/AN386 FPGA system clock
inline constexpr uint32_t kUart0 = 0x40004000;
inline constexpr uint32_t kUart1 = 0x40005000;
inline constexpr int kUart0RxIrq = 0;
inline constexpr int kUart1RxIrq = 2;
inline constexpr uint32_t kBaudDiv = 25;  // 25 MHz / 1 Mbaud

void start();  // clock and UARTs (src/mps2_board.cpp)
BoardIo io(const char* name, uint16_t board_id);

}  // namespace suitkf::boards::mps2

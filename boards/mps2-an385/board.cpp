// MPS2 AN385: Cortex-M3 at 25 MHz without an FPU, so the estimator runs in 32-bit fixed point
// (Fixed32, Q7.24; estimator/include/suitkf/estimator/fixed_point.hpp). Same UARTs as the AN386:
// UART0 the sensor bus, UART1 the host link.
#include "suitkf/boards/board_main.hpp"
#include "suitkf/boards/mps2_board.hpp"
#include "suitkf/estimator/fixed_point.hpp"

int main() {
  suitkf::boards::mps2::start();
  suitkf::boards::run_board<suitkf::Fixed32>(suitkf::boards::mps2::io("mps2-an385", 385));
}

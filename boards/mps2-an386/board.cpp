// MPS2+ AN386: Cortex-M4F at 25 MHz, the float estimator. UART0 (0x40004000, RX IRQ 0) carries
// the sensor bus (Xbus), UART1 (0x40005000, RX IRQ 2) the host link (Arm AN386 and QEMU's
// hw/arm/mps2.c: UART n has RX IRQ 2n). There is no bootloader to reboot into.
#include "suitkf/boards/board_main.hpp"
#include "suitkf/boards/mps2_board.hpp"

int main() {
  suitkf::boards::mps2::start();
  suitkf::boards::run_board<float>(suitkf::boards::mps2::io("mps2-an386", 386));
}

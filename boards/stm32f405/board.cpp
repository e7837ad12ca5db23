// STM32F405 (Cortex-M4F, float estimator), as QEMU's netduinoplus2: USART1 (PA9/PA10) carries
// the sensor bus, USART2 (PA2/PA3) the host link, both at 1 Mbaud. bxcan.cpp and usb_otg_fs.cpp
// hold the CAN and USB drivers of the real board; QEMU models neither controller, so this image
// does not start them and the QEMU test exercises the USART path only.
#include "flash_store.hpp"
#include "rcc.hpp"
#include "stm32_registers.hpp"
#include "stm32_usart.hpp"
#include "suitkf/boards/board_main.hpp"
#include "suitkf/boards/cortex_m.hpp"
#include "suitkf/boards/systick_clock.hpp"
#include "suitkf/boards/uart_host_link.hpp"

namespace {

using namespace suitkf::boards;

constexpr uint32_t kBaud = 1000000;
SysTickClock g_clock;
stm32::Usart g_sensor_uart(stm32::kUsart1, stm32::kUsart1Irq);
stm32::Usart g_host_uart(stm32::kUsart2, stm32::kUsart2Irq);
UartHostLink g_link(&g_host_uart);

// PA9/PA10 (USART1) and PA2/PA3 (USART2) to alternate function 7 (RM0090 8.4, datasheet table 9).
void route_pins() {
  using cortex_m::reg;
  reg(stm32::kGpioA + stm32::kGpioModer) |= (2u << 4) | (2u << 6) | (2u << 18) | (2u << 20);
  reg(stm32::kGpioA + stm32::kGpioAfrl) |= (7u << 8) | (7u << 12);
  reg(stm32::kGpioA + stm32::kGpioAfrh) |= (7u << 4) | (7u << 8);
}

void start_usarts() {
  g_sensor_uart.start(stm32::kApb2Hz, kBaud, &g_clock);
  g_host_uart.start(stm32::kApb1Hz, kBaud, &g_clock);
}

}  // namespace

int main() {
#if defined(SUITKF_SEMIHOSTING)
  // QEMU test images: QEMU 7.2's STM32F2xx USART model takes bytes from its chardev while the
  // USART is disabled (CR1.UE or RE clear) and drops them, where the MPS2 boards' CMSDK UART
  // leaves them waiting (seen here: a Start sent at once is never seen, one sent 0.1 s later is
  // acked). The test host sends Start and the sensor stream once the image's first bytes arrive,
  // and start_clocks() spends 100000 reads of QEMU's unimplemented RCC, so the receivers come
  // first. Once one holds a byte (RXNE) the model takes no more and the rest wait in the socket
  // (docs/firmware.md). BRR is written for the PLL's clock, which QEMU does not model.
  start_usarts();
  g_sensor_uart.set_paced(&g_clock);  // see CmsdkUart::set_paced
  stm32::start_clocks();
  route_pins();
  g_clock.start(stm32::kCpuHz);
#else
  // Hardware: the PLL first, so that the USARTs' baud rates are right from their first byte.
  // If it does not lock the chip stays on the 16 MHz HSI and the constants below are wrong.
  stm32::start_clocks();
  route_pins();
  g_clock.start(stm32::kCpuHz);
  start_usarts();
#endif
  BoardIo io;
  io.clock = &g_clock;
  io.sensor_port = &g_sensor_uart;
  io.link = &g_link;
#if !defined(SUITKF_SEMIHOSTING)
  // The hardware image keeps the calibration in flash sector 11; QEMU does not model the flash
  // interface, so its test images run without a store (flash_store.hpp).
  static stm32::FlashSectorStore store;
  io.store = &store;
#endif
  io.name = "stm32f405";
  io.board_id = 405;
  run_board<float>(io);
}

extern "C" void board_irq(int irq) {
  if (irq == stm32::kUsart1Irq) g_sensor_uart.on_interrupt();
  if (irq == stm32::kUsart2Irq) g_host_uart.on_interrupt();
}
extern "C" void board_systick() { g_clock.on_tick(); }
extern "C" [[noreturn]] void board_fault() {
#if defined(SUITKF_SEMIHOSTING)
  semihosting::write("fault\n");
  semihosting::exit(3);
#else
  cortex_m::system_reset();
#endif
}

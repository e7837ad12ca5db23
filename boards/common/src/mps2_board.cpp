#include "suitkf/boards/mps2_board.hpp"

#include "suitkf/boards/cmsdk_uart.hpp"
#include "suitkf/boards/cortex_m.hpp"
#include "suitkf/boards/systick_clock.hpp"
#include "suitkf/boards/uart_host_link.hpp"

namespace suitkf::boards::mps2 {
namespace {

SysTickClock g_clock;
CmsdkUart g_sensor_uart(kUart0, kUart0RxIrq);
CmsdkUart g_host_uart(kUart1, kUart1RxIrq);
UartHostLink g_link(&g_host_uart);

}  // namespace

void start() {
  g_clock.start(kCpuHz);
  g_sensor_uart.start(kBaudDiv, &g_clock);
#if defined(SUITKF_SEMIHOSTING)
  g_sensor_uart.set_paced(&g_clock);  // QEMU test image: see CmsdkUart::set_paced
#endif
  g_host_uart.start(kBaudDiv, &g_clock);
}

BoardIo io(const char* name, uint16_t board_id) {
  BoardIo b;
  b.clock = &g_clock;
  b.sensor_port = &g_sensor_uart;
  b.link = &g_link;
  b.control = nullptr;  // no bootloader: Reboot is acked kUnsupported
  b.name = name;
  b.board_id = board_id;
  return b;
}

}  // namespace suitkf::boards::mps2

extern "C" void board_irq(int irq) {
  using namespace suitkf::boards::mps2;
  if (irq == kUart0RxIrq) g_sensor_uart.on_rx_interrupt();
  if (irq == kUart1RxIrq) g_host_uart.on_rx_interrupt();
}
extern "C" void board_systick() { suitkf::boards::mps2::g_clock.on_tick(); }
extern "C" [[noreturn]] void board_fault() {
#if defined(SUITKF_SEMIHOSTING)
  suitkf::boards::semihosting::write("fault\n");
  suitkf::boards::semihosting::exit(3);
#else
  suitkf::boards::cortex_m::system_reset();
#endif
}

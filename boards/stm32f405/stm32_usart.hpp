// STM32F4 USART (RM0090 30) as a hal::BytePort: receive interrupt (RXNE) into a ring, polled
// transmit. The same ring, masking and QEMU pacing (the clock frozen while the sensor UART waits,
// until the stream's end marker, firmware/end_of_input.hpp) as the MPS2 boards' CMSDK UART
// (boards/common/include/suitkf/boards/cmsdk_uart.hpp explains them).
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/boards/byte_ring.hpp"
#include "suitkf/boards/systick_clock.hpp"
#include "suitkf/firmware/end_of_input.hpp"
#include "suitkf/hal/byte_port.hpp"

namespace suitkf::boards::stm32 {

class Usart final : public hal::BytePort {
 public:
  static constexpr size_t kRxRing = 1024;

  Usart(uint32_t base, int irq) : base_(base), irq_(irq) {}
  void start(uint32_t bus_hz, uint32_t baud, const hal::Clock* clock);
  void set_paced(SysTickClock* clock) { paced_ = clock; }
  void on_interrupt();

  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;
  hal::IoResult write(const uint8_t* src, size_t size, uint32_t timeout_ms) override;
  uint32_t bytes_received() const { return received_; }

 private:
  void drain_hardware();
  size_t pop_and_refill(uint8_t* dst, size_t capacity, bool* overrun);
  bool paced_wait(uint32_t timeout_ms);

  uint32_t base_;
  int irq_;
  const hal::Clock* clock_ = nullptr;
  SysTickClock* paced_ = nullptr;
  firmware::EndOfInputMatcher end_;  // paced images only
  ByteRing<kRxRing> ring_;
  volatile uint32_t received_ = 0;
  volatile bool overrun_ = false;
  volatile bool rx_masked_ = false;
};

}  // namespace suitkf::boards::stm32

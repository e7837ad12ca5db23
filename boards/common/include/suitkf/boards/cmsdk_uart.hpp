// The Arm CMSDK APB UART (Cortex-M System Design Kit Technical Reference Manual, ARM DDI 0479,
// "APB UART") of the MPS2 boards, as a hal::BytePort. Receive is interrupt-driven into a ring, so
// that nothing is lost while the loop runs the filter; when the ring is full the receive
// interrupt is masked and the byte waits in the UART (on QEMU's model the sender then waits too;
// on silicon the UART would overrun, which the next read reports as kOverflow).
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/boards/byte_ring.hpp"
#include "suitkf/boards/systick_clock.hpp"
#include "suitkf/firmware/end_of_input.hpp"
#include "suitkf/hal/byte_port.hpp"
#include "suitkf/hal/clock.hpp"

namespace suitkf::boards {

class CmsdkUart final : public hal::BytePort {
 public:
  static constexpr size_t kRxRing = 1024;

  CmsdkUart(uint32_t base, int rx_irq) : base_(base), rx_irq_(rx_irq) {}
  // bauddiv = UART clock / baud rate; at least 16 (the TRM's minimum).
  void start(uint32_t bauddiv, const hal::Clock* clock);
  void on_rx_interrupt();

  // QEMU test images: QEMU's UART models take a byte per host main-loop iteration (about
  // 10 kB/s of wall time), far below the 1 Mbaud of the suit's bus in the image's virtual time,
  // so a test would see samples late depending on the host's load. With a paced clock, a read
  // that finds nothing waits (WFI) with the clock frozen, as if the byte came on time, for as
  // long as it takes; once the stream's end marker (firmware/end_of_input.hpp) has arrived,
  // reads time out and move the clock on by their timeout, which is what the host runs' fake
  // port does when its stream is exhausted. Same input, same frames, whatever the host's load.
  void set_paced(SysTickClock* clock) { paced_ = clock; }

  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;
  hal::IoResult write(const uint8_t* src, size_t size, uint32_t timeout_ms) override;
  uint32_t bytes_received() const { return received_; }

 private:
  void drain_hardware();  // moves received bytes into the ring; interrupts off
  size_t pop_and_refill(uint8_t* dst, size_t capacity, bool* overrun);
  bool paced_wait(uint32_t timeout_ms);  // false: input over, clock moved on by the timeout

  SysTickClock* paced_ = nullptr;
  firmware::EndOfInputMatcher end_;    // paced images only; fed by the interrupt
  volatile bool input_ended_ = false;  // volatile: set by the interrupt, polled around WFI
  uint32_t base_;
  int rx_irq_;
  const hal::Clock* clock_ = nullptr;
  ByteRing<kRxRing> ring_;
  volatile uint32_t received_ = 0;
  volatile bool overrun_ = false;
  volatile bool rx_masked_ = false;
};

}  // namespace suitkf::boards

// The STM32F405's USB OTG FS core (RM0090 rev 19, chapter 34) as a full-speed USB device carrying
// the suit link: one vendor-specific interface (class 0xFF) with a bulk OUT and a bulk IN endpoint
// of 64 bytes (EP1), which the host tools find by its USB ids (`suitkf log --device usb`,
// drivers/linux/usb: the first class-0xFF interface with a bulk IN and OUT pair). As a
// hal::HostLink: attached once the host has configured the device; a wire frame goes out as one
// bulk IN transfer (COBS-framed, so the host reads a stream); received bytes are queued by the
// interrupt handler.
//
// QEMU's netduinoplus2 models no USB controller (nor CAN: bxcan.cpp is in the same position), so
// this driver has never run: it is written against the reference manual only and compiled by the
// boards build (boards/CMakeLists.txt) to keep it compilable. Not linked into the image yet.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/hal/clock.hpp"
#include "suitkf/hal/host_link.hpp"

namespace suitkf::boards::stm32 {

class UsbOtgFsDevice final : public hal::HostLink {
 public:
  static constexpr uint16_t kPacketSize = 64;  // full-speed bulk and EP0 maximum
  static constexpr size_t kRxRing = 1024;

  UsbOtgFsDevice(uint32_t base, int irq, const hal::Clock* clock)
      : base_(base), irq_(irq), clock_(clock) {}
  // Clocks and pins (PA11 DM, PA12 DP, AF10), core reset, device mode at full speed, FIFOs,
  // interrupts; then connects (pull-up on DP). Needs the 48 MHz clock (rcc.hpp: PLL Q = 7).
  // false if the core does not come out of reset.
  bool start(const char* serial);
  void on_interrupt();  // from the OTG_FS interrupt (IRQ 67)

  bool host_attached() const override { return configured_; }
  hal::IoStatus send_frame(const uint8_t* frame, size_t size) override;
  hal::IoResult receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;

 private:
  struct Setup {
    uint8_t request_type, request;
    uint16_t value, index, length;
  };
  void on_reset();
  void on_enumeration_done();
  void on_rx_fifo();
  void on_setup(const Setup& s);
  void ep0_send(const uint8_t* data, size_t size, uint16_t max);
  void ep0_stall();
  void arm_ep0_out();
  void arm_ep1_out();
  void write_fifo(int ep, const uint8_t* data, size_t size);
  size_t string_descriptor(uint8_t index, uint8_t* out) const;
  volatile uint32_t& r(uint32_t offset) const;
  size_t rx_room() const { return kRxRing - (rx_head_ - rx_tail_); }

  uint32_t base_;
  int irq_;
  const hal::Clock* clock_;
  const char* serial_ = "";
  uint32_t setup_words_[2] = {};
  volatile bool configured_ = false;
  volatile bool rx_full_ = false;  // EP1 OUT left NAKing until the ring has a packet's room
  // Received bytes (single producer: the interrupt; single consumer: receive()).
  volatile uint32_t rx_head_ = 0, rx_tail_ = 0;
  uint8_t rx_buf_[kRxRing] = {};
};

}  // namespace suitkf::boards::stm32

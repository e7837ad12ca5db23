// hal::HostLink over a byte port (a UART to the host, or a USB CDC-ACM pipe): the suit link is
// COBS-framed, so a stream carries its frames as they are. A UART cannot tell whether a host
// listens, so it always counts as attached.
#pragma once

#include "suitkf/hal/byte_port.hpp"
#include "suitkf/hal/host_link.hpp"

namespace suitkf::boards {

class UartHostLink final : public hal::HostLink {
 public:
  explicit UartHostLink(hal::BytePort* port) : port_(port) {}
  bool host_attached() const override { return true; }
  hal::IoStatus send_frame(const uint8_t* frame, size_t size) override {
    // 20 ms: a 325-byte frame needs 3 ms at 1 Mbaud; a stalled UART gives up within two frames.
    // A frame cut short is closed by the next 0x00, costing the host only that frame.
    return port_->write(frame, size, 20).status;
  }
  hal::IoResult receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override {
    return port_->read(dst, capacity, timeout_ms);
  }

 private:
  hal::BytePort* port_;
};

}  // namespace suitkf::boards

// A host link over any byte stream the board does not manage itself (`--host-serial PATH`, a
// UART): frames go out whole or not at all as far as the port allows, and the link always
// counts as attached (a UART cannot tell whether anybody listens).
#pragma once

#include "suitkf/boards/linux/session_link.hpp"
#include "suitkf/hal/byte_port.hpp"

namespace suitkf::linux_board {

class BytePortLink final : public SessionLink {
 public:
  BytePortLink(hal::BytePort* port, const char* name) : port_(port), name_(name) {}
  bool host_attached() const override { return true; }
  hal::IoStatus send_frame(const uint8_t* frame, size_t size) override {
    return port_->write(frame, size, 20).status;
  }
  hal::IoResult receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override {
    return port_->read(dst, capacity, timeout_ms);
  }
  const char* name() const override { return name_; }

 private:
  hal::BytePort* port_;
  const char* name_;
};

}  // namespace suitkf::linux_board

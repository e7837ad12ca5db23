// The link from the suit controller to the host: it carries suit-link wire frames (COBS-framed,
// so a stream transport such as a UART and a packet transport such as USB bulk or HID carry the
// same bytes; docs/protocol.md). The device loop sends whole wire frames and feeds received
// bytes into a protocol::FrameDecoder.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/hal/io_status.hpp"

namespace suitkf::hal {

class HostLink {
 public:
  // Whether a host is attached (USB configured, DTR raised, ...). A loop with no host keeps
  // estimating and drops its frames, counting them in diagnostics.
  virtual bool host_attached() const = 0;
  // Sends one complete wire frame or nothing (kTimeout / kDisconnected): never half a frame.
  virtual IoStatus send_frame(const uint8_t* frame, size_t size) = 0;
  // Non-blocking when timeout_ms == 0: the bytes that have arrived, or kTimeout.
  virtual IoResult receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) = 0;

 protected:
  ~HostLink() = default;
};

}  // namespace suitkf::hal

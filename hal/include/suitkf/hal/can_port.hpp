// A CAN controller as the device loop sees it: send a frame, receive one with its arrival time.
// Acceptance filtering is the port's job (configured at construction by the board).
#pragma once

#include "suitkf/hal/can_frame.hpp"
#include "suitkf/hal/clock.hpp"
#include "suitkf/hal/io_status.hpp"

namespace suitkf::hal {

class CanPort {
 public:
  virtual IoStatus send(const CanFrame& frame, uint32_t timeout_ms) = 0;
  // kOk with *frame and *arrival_us (the port's best timestamp, in the board Clock's time base),
  // kTimeout when nothing arrived, kDisconnected when the interface went down.
  virtual IoStatus receive(CanFrame* frame, TimeUs* arrival_us, uint32_t timeout_ms) = 0;

 protected:
  ~CanPort() = default;
};

}  // namespace suitkf::hal

// hal::CanFrame <-> SocketCAN's struct can_frame (linux/can.h): the id flags, DLC and the error
// frame convention (CAN_ERR_FLAG, class bits in the id, details in data).
#pragma once

#include <linux/can.h>

#include "suitkf/hal/can_frame.hpp"
#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_can {

// kInvalidArgument for what CAN 2.0 cannot carry: an id beyond 11/29 bits, more than 8 bytes,
// or an error frame (controllers report those; nobody sends them).
hal::IoStatus encode_can_frame(const hal::CanFrame& in, can_frame* out);
hal::CanFrame decode_can_frame(const can_frame& in);

}  // namespace suitkf::linux_can

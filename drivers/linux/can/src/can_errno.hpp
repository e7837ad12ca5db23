// errno -> hal::IoStatus for CAN sockets, in one place.
#pragma once

#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_can {

// For creating and binding: ENODEV is "no such interface", ENETDOWN "there but down".
hal::IoStatus open_status_from_errno(int error_number);
// For send and receive: ENETDOWN / ENODEV / a hung-up peer mean the interface went away.
hal::IoStatus io_status_from_errno(int error_number);

}  // namespace suitkf::linux_can

// errno -> hal::IoStatus for serial ports, in one place.
#pragma once

#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_serial {

// For open(): the device is absent, held by someone else, or not ours to open.
hal::IoStatus open_status_from_errno(int error_number);
// For read, write and ioctls on an open port: EIO and friends mean the device went away.
hal::IoStatus io_status_from_errno(int error_number);

}  // namespace suitkf::linux_serial

// errno values left by a failed hidapi call (hidraw ioctls, read, write) as hal::IoStatus.
#pragma once

#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_hid {

// hidraw answers ENODEV once its device is gone (drivers/hid/hidraw.c); EIO and ESHUTDOWN are
// what usbhid gives for a device that is being unplugged.
hal::IoStatus status_from_errno(int err);

}  // namespace suitkf::linux_hid

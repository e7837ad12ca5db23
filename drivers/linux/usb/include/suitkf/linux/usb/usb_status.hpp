// libusb's error codes as hal::IoStatus values: the one place the mapping is written down.
#pragma once

#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_usb {

// `libusb_error` is an int in libusb's API (negative on failure, 0 on success).
hal::IoStatus status_from_libusb(int libusb_error);

}  // namespace suitkf::linux_usb

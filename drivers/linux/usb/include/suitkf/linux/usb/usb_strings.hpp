// Reads a device's string descriptors (manufacturer, product, serial) as ASCII.
#pragma once

#include <cstdint>
#include <string>

struct libusb_device_handle;

namespace suitkf::linux_usb {

// The string at descriptor index `index` (from the device descriptor), or "" when the index is 0
// or the device does not answer; `*libusb_error` (if given) says why it is empty.
std::string read_string_descriptor(libusb_device_handle* handle, uint8_t index,
                                   int* libusb_error = nullptr);

}  // namespace suitkf::linux_usb

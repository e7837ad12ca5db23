#include "suitkf/linux/usb/usb_strings.hpp"

#include <libusb.h>

namespace suitkf::linux_usb {

std::string read_string_descriptor(libusb_device_handle* handle, uint8_t index, int* libusb_error) {
  if (libusb_error != nullptr) *libusb_error = LIBUSB_SUCCESS;
  if (index == 0) return {};
  // A string descriptor is at most 255 bytes: 126 UTF-16 units, so 127 with the terminator.
  unsigned char text[128];
  const int n = libusb_get_string_descriptor_ascii(handle, index, text, sizeof text);
  if (n < 0) {
    if (libusb_error != nullptr) *libusb_error = n;
    return {};
  }
  return std::string(reinterpret_cast<const char*>(text), static_cast<size_t>(n));
}

}  // namespace suitkf::linux_usb

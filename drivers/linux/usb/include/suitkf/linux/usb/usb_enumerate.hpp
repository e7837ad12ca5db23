// Which USB devices are the suit's: match by VID/PID (and optionally the serial string), list the
// matches for the logger, open the first one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/hal/io_status.hpp"

struct libusb_context;
struct libusb_device_handle;

namespace suitkf::linux_usb {

struct UsbMatch {
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  std::string serial;  // empty: any serial
};

struct UsbDeviceInfo {
  uint8_t bus = 0;
  uint8_t address = 0;  // changes on every re-enumeration (replug)
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  std::string manufacturer;
  std::string product;
  std::string serial;
  // The strings need the device opened: kPermission here (strings empty) means no udev rule.
  hal::IoStatus strings_status = hal::IoStatus::kOk;
};

// Every attached device matching `match`, in libusb's order. Uses its own libusb context.
// With a serial in `match`, devices whose serial cannot be read are left out.
hal::IoStatus enumerate(const UsbMatch& match, std::vector<UsbDeviceInfo>* devices);

// Opens the first matching device in `ctx`. kNotFound if none matches; if some matched by
// VID/PID but could not be opened, the reason (kPermission, kBusy, ...) instead.
hal::IoStatus open_first_match(libusb_context* ctx, const UsbMatch& match,
                               libusb_device_handle** handle);

}  // namespace suitkf::linux_usb

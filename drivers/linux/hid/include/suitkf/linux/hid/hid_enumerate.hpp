// Which hidraw devices are the suit's: match by VID/PID, optionally usage page and serial; list
// them with the strings from the enumeration (sysfs), which need no open device.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/hal/io_status.hpp"

namespace suitkf::linux_hid {

struct HidMatch {
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  uint16_t usage_page = 0;  // 0: any (a device lists one entry per top-level collection)
  std::string serial;       // empty: any
};

struct HidDeviceInfo {
  std::string path;  // /dev/hidrawN, for open_path()
  uint16_t vendor_id = 0;
  uint16_t product_id = 0;
  uint16_t usage_page = 0;
  uint16_t usage = 0;
  int interface_number = -1;
  std::string manufacturer;
  std::string product;
  std::string serial;
};

// Every matching device in hidapi's order. kOk with an empty list when none matches.
hal::IoStatus enumerate(const HidMatch& match, std::vector<HidDeviceInfo>* devices);

}  // namespace suitkf::linux_hid

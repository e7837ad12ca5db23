#include "transport_devices.hpp"

#include <cstdio>

#include "suitkf/protocol/usb_ids.hpp"

namespace suitkf::logger {
namespace {

std::string ids(uint16_t vid, uint16_t pid, const std::string& serial) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%04x:%04x", vid, pid);
  return std::string(buf) + (serial.empty() ? "" : ":" + serial);
}

}  // namespace

std::string UsbTransport::describe() const {
  return "usb:" + ids(match_.vendor_id, match_.product_id, match_.serial);
}

HidTransport::HidTransport(linux_hid::HidMatch match)
    : match_(match), device_(match, linux_hid::HidReportLayout{0, protocol::kHidReportSize}) {}

std::string HidTransport::describe() const {
  return "hid:" + ids(match_.vendor_id, match_.product_id, match_.serial);
}

}  // namespace suitkf::logger

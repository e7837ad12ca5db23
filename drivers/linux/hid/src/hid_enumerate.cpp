#include "suitkf/linux/hid/hid_enumerate.hpp"

#include <hidapi/hidapi.h>

#include <cwchar>

namespace suitkf::linux_hid {
namespace {

// hidapi gives wide strings; USB string descriptors of our devices are ASCII, and anything else
// is kept as '?' rather than depending on the locale.
std::string narrow(const wchar_t* text) {
  std::string out;
  if (text == nullptr) return out;
  for (; *text != L'\0'; ++text) {
    const wchar_t c = *text;
    out.push_back(c >= 0x20 && c < 0x7F ? static_cast<char>(c) : '?');
  }
  return out;
}

}  // namespace

hal::IoStatus enumerate(const HidMatch& match, std::vector<HidDeviceInfo>* devices) {
  devices->clear();
  if (hid_init() != 0) return hal::IoStatus::kIoError;
  hid_device_info* list = hid_enumerate(match.vendor_id, match.product_id);
  for (const hid_device_info* d = list; d != nullptr; d = d->next) {
    // hid_enumerate(0, 0) means "all devices"; a match always names the device.
    if (d->vendor_id != match.vendor_id || d->product_id != match.product_id) continue;
    if (match.usage_page != 0 && d->usage_page != match.usage_page) continue;
    HidDeviceInfo info;
    info.path = d->path != nullptr ? d->path : "";
    info.vendor_id = d->vendor_id;
    info.product_id = d->product_id;
    info.usage_page = d->usage_page;
    info.usage = d->usage;
    info.interface_number = d->interface_number;
    info.manufacturer = narrow(d->manufacturer_string);
    info.product = narrow(d->product_string);
    info.serial = narrow(d->serial_number);
    if (!match.serial.empty() && info.serial != match.serial) continue;
    devices->push_back(std::move(info));
  }
  hid_free_enumeration(list);
  return hal::IoStatus::kOk;
}

}  // namespace suitkf::linux_hid

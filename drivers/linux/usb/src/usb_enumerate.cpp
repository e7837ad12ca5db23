#include "suitkf/linux/usb/usb_enumerate.hpp"

#include <libusb.h>

#include "suitkf/linux/usb/usb_status.hpp"
#include "suitkf/linux/usb/usb_strings.hpp"

namespace suitkf::linux_usb {
namespace {

bool ids_match(libusb_device* dev, const UsbMatch& match, libusb_device_descriptor* desc) {
  if (libusb_get_device_descriptor(dev, desc) != LIBUSB_SUCCESS) return false;
  return desc->idVendor == match.vendor_id && desc->idProduct == match.product_id;
}

// Owns the list from libusb_get_device_list so that every return path frees it.
class DeviceList {
 public:
  explicit DeviceList(libusb_context* ctx) : count_(libusb_get_device_list(ctx, &list_)) {}
  ~DeviceList() {
    if (list_ != nullptr) libusb_free_device_list(list_, 1);
  }
  DeviceList(const DeviceList&) = delete;
  DeviceList& operator=(const DeviceList&) = delete;

  ssize_t count() const { return count_; }
  libusb_device* operator[](ssize_t i) const { return list_[i]; }

 private:
  libusb_device** list_ = nullptr;
  ssize_t count_;
};

}  // namespace

hal::IoStatus open_first_match(libusb_context* ctx, const UsbMatch& match,
                               libusb_device_handle** handle) {
  *handle = nullptr;
  DeviceList list(ctx);
  if (list.count() < 0) return status_from_libusb(static_cast<int>(list.count()));
  hal::IoStatus first_failure = hal::IoStatus::kNotFound;
  for (ssize_t i = 0; i < list.count(); ++i) {
    libusb_device_descriptor desc;
    if (!ids_match(list[i], match, &desc)) continue;
    libusb_device_handle* candidate = nullptr;
    const int r = libusb_open(list[i], &candidate);
    if (r != LIBUSB_SUCCESS) {
      if (first_failure == hal::IoStatus::kNotFound) first_failure = status_from_libusb(r);
      continue;
    }
    if (!match.serial.empty() &&
        read_string_descriptor(candidate, desc.iSerialNumber) != match.serial) {
      libusb_close(candidate);
      continue;
    }
    *handle = candidate;
    return hal::IoStatus::kOk;
  }
  return first_failure;
}

hal::IoStatus enumerate(const UsbMatch& match, std::vector<UsbDeviceInfo>* devices) {
  devices->clear();
  libusb_context* ctx = nullptr;
  const int init = libusb_init(&ctx);
  if (init != LIBUSB_SUCCESS) return status_from_libusb(init);
  hal::IoStatus status = hal::IoStatus::kOk;
  {
    DeviceList list(ctx);
    if (list.count() < 0) status = status_from_libusb(static_cast<int>(list.count()));
    for (ssize_t i = 0; i < list.count(); ++i) {
      libusb_device_descriptor desc;
      if (!ids_match(list[i], match, &desc)) continue;
      UsbDeviceInfo info;
      info.bus = libusb_get_bus_number(list[i]);
      info.address = libusb_get_device_address(list[i]);
      info.vendor_id = desc.idVendor;
      info.product_id = desc.idProduct;
      libusb_device_handle* handle = nullptr;
      const int r = libusb_open(list[i], &handle);
      if (r == LIBUSB_SUCCESS) {
        info.manufacturer = read_string_descriptor(handle, desc.iManufacturer);
        info.product = read_string_descriptor(handle, desc.iProduct);
        int serial_error = LIBUSB_SUCCESS;
        info.serial = read_string_descriptor(handle, desc.iSerialNumber, &serial_error);
        info.strings_status = status_from_libusb(serial_error);
        libusb_close(handle);
      } else {
        info.strings_status = status_from_libusb(r);
      }
      if (!match.serial.empty() && info.serial != match.serial) continue;
      devices->push_back(std::move(info));
    }
  }
  libusb_exit(ctx);
  return status;
}

}  // namespace suitkf::linux_usb

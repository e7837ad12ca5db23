#include "umockdev_hid_device.hpp"

#include <linux/hidraw.h>
#include <sys/ioctl.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace suitkf::test {
namespace {

// Vendor collection: usage page 0xFF00, usage 1; 64-byte input, 64-byte output, 8-byte feature
// report, no report ids.
constexpr uint8_t kVendorDescriptor[] = {
    0x06, 0x00, 0xFF,  // Usage Page (0xFF00)
    0x09, 0x01,        // Usage (1)
    0xA1, 0x01,        // Collection (Application)
    0x15, 0x00,        //   Logical Minimum (0)
    0x26, 0xFF, 0x00,  //   Logical Maximum (255)
    0x75, 0x08,        //   Report Size (8)
    0x95, 0x40,        //   Report Count (64)
    0x09, 0x01,        //   Usage (1)
    0x81, 0x02,        //   Input (Data, Variable, Absolute)
    0x95, 0x40,        //   Report Count (64)
    0x09, 0x01,        //   Usage (1)
    0x91, 0x02,        //   Output (Data, Variable, Absolute)
    0x95, 0x08,        //   Report Count (8)
    0x09, 0x01,        //   Usage (1)
    0xB1, 0x02,        //   Feature (Data, Variable, Absolute)
    0xC0,              // End Collection
};

// A boot keyboard's modifier byte: usage page 1 (Generic Desktop), usage 6 (Keyboard).
constexpr uint8_t kKeyboardDescriptor[] = {
    0x05, 0x01, 0x09, 0x06, 0xA1, 0x01, 0x05, 0x07, 0x19, 0xE0, 0x29, 0xE7,
    0x15, 0x00, 0x25, 0x01, 0x75, 0x01, 0x95, 0x08, 0x81, 0x02, 0xC0,
};

std::string hex(const uint8_t* data, size_t size) {
  std::string out;
  char byte[3];
  for (size_t i = 0; i < size; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", data[i]);
    out += byte;
  }
  return out;
}

// One hidraw node, its hid device and its usb_interface (umockdev's format: child first).
std::string hidraw_description(int interface_number, const uint8_t* descriptor, size_t size) {
  char text[2048];
  std::snprintf(text, sizeof text,
                "P: /devices/pci0000:00/usb1/1-1/1-1:1.%d/0003:1209:0002.000%d/hidraw/hidraw%d\n"
                "N: hidraw%d\n"
                "E: SUBSYSTEM=hidraw\n"
                "E: DEVNAME=/dev/hidraw%d\n"
                "L: device=../../\n"  // hidapi reads <hidraw>/device/report_descriptor
                "\n"
                "P: /devices/pci0000:00/usb1/1-1/1-1:1.%d/0003:1209:0002.000%d\n"
                "E: SUBSYSTEM=hid\n"
                "E: DRIVER=hid-generic\n"
                "E: HID_ID=0003:00001209:00000002\n"
                "E: HID_NAME=suitkf umockdev hid\n"
                "E: HID_UNIQ=%s\n"
                "H: report_descriptor=%s\n"
                "\n"
                "P: /devices/pci0000:00/usb1/1-1/1-1:1.%d\n"
                "E: SUBSYSTEM=usb\n"
                "E: DEVTYPE=usb_interface\n"
                "E: DRIVER=usbhid\n"
                "A: bInterfaceNumber=%02d\\n\n"
                "A: bInterfaceClass=03\\n\n",
                interface_number, interface_number + 1, interface_number, interface_number,
                interface_number, interface_number, interface_number + 1,
                UmockdevHidDevice::kSerial, hex(descriptor, size).c_str(), interface_number,
                interface_number);
  return text;
}

// The usb_device both interfaces belong to: described once, after the first interface.
std::string usb_device_description() {
  char text[1024];
  std::snprintf(text, sizeof text,
                "\n"
                "P: /devices/pci0000:00/usb1/1-1\n"
                "E: SUBSYSTEM=usb\n"
                "E: DEVTYPE=usb_device\n"
                "E: BUSNUM=001\n"
                "E: DEVNUM=002\n"
                "A: idVendor=1209\\n\n"
                "A: idProduct=0002\\n\n"
                "A: bcdDevice=0100\\n\n"
                "A: manufacturer=%s\\n\n"
                "A: product=%s\\n\n"
                "A: serial=%s\\n\n",
                UmockdevHidDevice::kManufacturer, UmockdevHidDevice::kProduct,
                UmockdevHidDevice::kSerial);
  return text;
}

gboolean on_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer self) {
  return static_cast<UmockdevHidDevice*>(self)->handle_ioctl(client) ? TRUE : FALSE;
}

}  // namespace

UmockdevHidDevice::UmockdevHidDevice(UMockdevTestbed* testbed)
    : testbed_(testbed), handler_(umockdev_ioctl_base_new()), feature_(kFeatureReportSize) {
  g_signal_connect_after(handler_, "handle-ioctl", G_CALLBACK(on_ioctl), this);
  for (size_t i = 0; i < feature_.size(); ++i) feature_[i] = static_cast<uint8_t>(0xA0 + i);
}

UmockdevHidDevice::~UmockdevHidDevice() { g_object_unref(handler_); }

void UmockdevHidDevice::plug() {
  umockdev_testbed_attach_ioctl(testbed_, kVendorNode, handler_, nullptr);
  umockdev_testbed_attach_ioctl(testbed_, kKeyboardNode, handler_, nullptr);
  umockdev_testbed_add_from_string(
      testbed_,
      (hidraw_description(0, kVendorDescriptor, sizeof kVendorDescriptor) +
       usb_device_description())
          .c_str(),
      nullptr);
  umockdev_testbed_add_from_string(
      testbed_, hidraw_description(1, kKeyboardDescriptor, sizeof kKeyboardDescriptor).c_str(),
      nullptr);
}

int UmockdevHidDevice::vendor_fd() const {
  return umockdev_testbed_get_dev_fd(testbed_, kVendorNode);
}

std::vector<uint8_t> UmockdevHidDevice::feature_report() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return feature_;
}

void UmockdevHidDevice::set_feature_report(std::vector<uint8_t> report) {
  std::lock_guard<std::mutex> lock(mutex_);
  feature_ = std::move(report);
}

void UmockdevHidDevice::fail_feature_with(int err) {
  std::lock_guard<std::mutex> lock(mutex_);
  feature_errno_ = err;
}

int UmockdevHidDevice::report_descriptor_requests() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return descriptor_requests_;
}

bool UmockdevHidDevice::handle_ioctl(UMockdevIoctlClient* client) {
  std::lock_guard<std::mutex> lock(mutex_);
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
  const bool vendor = std::strcmp(umockdev_ioctl_client_get_devnode(client), kVendorNode) == 0;
  const uint8_t* descriptor = vendor ? kVendorDescriptor : kKeyboardDescriptor;
  const int descriptor_size = vendor ? static_cast<int>(sizeof kVendorDescriptor)
                                     : static_cast<int>(sizeof kKeyboardDescriptor);

  if (request == HIDIOCGRDESCSIZE) {
    ++descriptor_requests_;
    UMockdevIoctlData* d = umockdev_ioctl_data_resolve(arg, 0, sizeof(int), nullptr);
    std::memcpy(d->data, &descriptor_size, sizeof descriptor_size);
    umockdev_ioctl_data_unref(d);
    umockdev_ioctl_client_complete(client, 0, 0);
    return true;
  }
  if (request == HIDIOCGRDESC) {
    UMockdevIoctlData* d =
        umockdev_ioctl_data_resolve(arg, 0, sizeof(hidraw_report_descriptor), nullptr);
    auto* rd = reinterpret_cast<hidraw_report_descriptor*>(d->data);
    const uint32_t wanted = rd->size < static_cast<uint32_t>(descriptor_size)
                                ? rd->size
                                : static_cast<uint32_t>(descriptor_size);
    std::memcpy(rd->value, descriptor, wanted);
    umockdev_ioctl_data_unref(d);
    umockdev_ioctl_client_complete(client, 0, 0);
    return true;
  }
  // HIDIOCGFEATURE(len) / HIDIOCSFEATURE(len) carry the buffer length in the request.
  if (_IOC_TYPE(request) == 'H' && (_IOC_NR(request) == 0x07 || _IOC_NR(request) == 0x06)) {
    if (feature_errno_ != 0) {
      umockdev_ioctl_client_complete(client, -1, feature_errno_);
      return true;
    }
    const size_t length = _IOC_SIZE(request);
    UMockdevIoctlData* d = umockdev_ioctl_data_resolve(arg, 0, length, nullptr);
    if (d->data[0] != 0) {  // this device has no numbered reports: only id 0 exists
      umockdev_ioctl_data_unref(d);
      umockdev_ioctl_client_complete(client, -1, EINVAL);
      return true;
    }
    // On the wire and in hidraw's buffer the report id comes first.
    size_t n = 0;
    if (_IOC_NR(request) == 0x07) {
      n = std::min(length, 1 + feature_.size());
      std::memcpy(d->data + 1, feature_.data(), n - 1);
    } else {
      feature_.assign(d->data + 1, d->data + length);
      n = length;
    }
    umockdev_ioctl_data_unref(d);
    umockdev_ioctl_client_complete(client, static_cast<glong>(n), 0);
    return true;
  }
  return false;  // read/write and terminal ioctls go to the pty
}

}  // namespace suitkf::test

#include "umockdev_cdc_acm_device.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace suitkf::test {
namespace {

// The usb_device, its cdc_acm interface and the tty below it, as /sys shows a real one.
std::string sysfs_description(const std::string& tty_name, int usb_port) {
  char usb[128];
  std::snprintf(usb, sizeof usb, "/devices/pci0000:00/0000:00:14.0/usb1/1-%d", usb_port);
  const std::string dev(usb);
  const std::string intf = dev + "/1-" + std::to_string(usb_port) + ":1.0";
  char ids[160];
  std::snprintf(ids, sizeof ids, "A: idVendor=%04x\nA: idProduct=%04x\n",
                UmockdevCdcAcmDevice::kVendorId, UmockdevCdcAcmDevice::kProductId);
  return "P: " + dev +
         "\n"
         "E: SUBSYSTEM=usb\nE: DEVTYPE=usb_device\nE: BUSNUM=001\nE: DEVNUM=00" +
         std::to_string(usb_port + 1) + "\nA: busnum=1\nA: devnum=" + std::to_string(usb_port + 1) +
         "\n" + ids + "A: manufacturer=" + UmockdevCdcAcmDevice::kManufacturer +
         "\n"
         "A: product=" +
         UmockdevCdcAcmDevice::kProduct +
         "\n"
         "A: serial=" +
         UmockdevCdcAcmDevice::kSerial +
         "\n\n"
         "P: " +
         intf +
         "\n"
         "E: SUBSYSTEM=usb\nE: DEVTYPE=usb_interface\nE: DRIVER=cdc_acm\n"
         "A: bInterfaceClass=02\nA: bInterfaceSubClass=02\nA: bInterfaceNumber=00\n\n"
         "P: " +
         intf + "/tty/" + tty_name + "\nN: " + tty_name +
         "\n"
         // libserialport walks up from /sys/class/tty/<name>/device to the usb_device.
         "L: device=../..\n"
         "E: SUBSYSTEM=tty\nE: DEVNAME=/dev/" +
         tty_name + "\nE: MAJOR=166\nE: MINOR=0\n";
}

}  // namespace

UmockdevCdcAcmDevice::UmockdevCdcAcmDevice(UMockdevTestbed* testbed, const std::string& tty_name,
                                           int usb_port)
    : testbed_(testbed), dev_path_("/dev/" + tty_name) {
  handler_ = umockdev_ioctl_base_new();
  g_signal_connect(handler_, "handle-ioctl", G_CALLBACK(&UmockdevCdcAcmDevice::on_ioctl), this);
  GError* error = nullptr;
  // The handler must be attached before the node exists.
  if (!umockdev_testbed_attach_ioctl(testbed_, dev_path_.c_str(), handler_, &error)) {
    std::fprintf(stderr, "umockdev attach_ioctl: %s\n", error->message);
    g_clear_error(&error);
    return;
  }
  const std::string description = sysfs_description(tty_name, usb_port);
  if (!umockdev_testbed_add_from_string(testbed_, description.c_str(), &error)) {
    std::fprintf(stderr, "umockdev add_from_string: %s\n", error->message);
    g_clear_error(&error);
    return;
  }
  sys_path_ = "/sys/devices/pci0000:00/0000:00:14.0/usb1/1-" + std::to_string(usb_port) + "/1-" +
              std::to_string(usb_port) + ":1.0/tty/" + tty_name;
  added_ = true;
}

UmockdevCdcAcmDevice::~UmockdevCdcAcmDevice() {
  remove();
  if (handler_ != nullptr) g_object_unref(handler_);
}

int UmockdevCdcAcmDevice::device_fd() const {
  return umockdev_testbed_get_dev_fd(testbed_, dev_path_.c_str());
}

void UmockdevCdcAcmDevice::remove() {
  if (!added_) return;
  umockdev_testbed_remove_device(testbed_, sys_path_.c_str());
  // umockdev keeps the node; the kernel removes it with the device.
  const std::string node = std::string(umockdev_testbed_get_root_dir(testbed_)) + dev_path_;
  unlink(node.c_str());
  umockdev_testbed_detach_ioctl(testbed_, dev_path_.c_str(), nullptr);
  added_ = false;
}

void UmockdevCdcAcmDevice::fail_next_ioctl(unsigned long request, int error_number) {
  std::lock_guard<std::mutex> lock(mutex_);
  fail_request_ = request;
  fail_errno_ = error_number;
}

unsigned UmockdevCdcAcmDevice::ioctl_count(unsigned long request) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = ioctl_counts_.find(request);
  return it == ioctl_counts_.end() ? 0 : it->second;
}

gboolean UmockdevCdcAcmDevice::on_ioctl(UMockdevIoctlBase*, UMockdevIoctlClient* client,
                                        gpointer self) {
  return static_cast<UmockdevCdcAcmDevice*>(self)->handle(client);
}

gboolean UmockdevCdcAcmDevice::handle(UMockdevIoctlClient* client) {
  const unsigned long request = umockdev_ioctl_client_get_request(client);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++ioctl_counts_[request];
    if (fail_request_ != 0 && request == fail_request_) {
      fail_request_ = 0;
      umockdev_ioctl_client_complete(client, -1, fail_errno_);
      return TRUE;
    }
  }
  switch (request) {
    case TIOCMGET:
    case TIOCMSET:
    case TIOCMBIS:
    case TIOCMBIC: {
      GError* error = nullptr;
      UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
      UMockdevIoctlData* bits = umockdev_ioctl_data_resolve(arg, 0, sizeof(int), &error);
      if (bits == nullptr) {
        g_clear_error(&error);
        umockdev_ioctl_client_complete(client, -1, EFAULT);
        return TRUE;
      }
      int value = 0;
      std::memcpy(&value, bits->data, sizeof value);
      if (request == TIOCMGET) {
        value = modem_bits_.load();
        std::memcpy(bits->data, &value, sizeof value);
      } else if (request == TIOCMSET) {
        modem_bits_.store(value);
      } else if (request == TIOCMBIS) {
        modem_bits_.fetch_or(value);
      } else {
        modem_bits_.fetch_and(~value);
      }
      umockdev_ioctl_client_complete(client, 0, 0);
      return TRUE;
    }
    default: {
      // Everything else is the pty's business (TCGETS, TCSETS, TIOCEXCL, TCSBRK, ...).
      int error_number = 0;
      GError* error = nullptr;
      const int result = umockdev_ioctl_client_execute(client, &error_number, &error);
      g_clear_error(&error);
      umockdev_ioctl_client_complete(client, result, error_number);
      return TRUE;
    }
  }
}

}  // namespace suitkf::test

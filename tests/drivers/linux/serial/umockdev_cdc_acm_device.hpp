// A USB CDC-ACM serial device emulated with umockdev, as testing-without-hardware.md describes:
// sysfs entries for the usb_device, its cdc_acm interface and the tty, so that libserialport
// lists /dev/ttyACMn with the VID/PID and strings; the node is a pty, and an ioctl handler
// emulates the modem-control ioctls a pty rejects (TIOCMGET/TIOCMBIS/TIOCMBIC/TIOCMSET) and
// passes every other ioctl to the pty. Any ioctl can be made to fail with an errno.
#pragma once

#include <umockdev.h>

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace suitkf::test {

class UmockdevCdcAcmDevice {
 public:
  static constexpr uint16_t kVendorId = 0x1209;  // pid.codes test ids, for tests only
  static constexpr uint16_t kProductId = 0x0001;
  static constexpr const char* kManufacturer = "suitkf";
  static constexpr const char* kProduct = "suitkf umockdev suit";
  static constexpr const char* kSerial = "umockdev-0001";

  // Adds the device as /dev/<tty_name> ("ttyACM0") on USB port 1-<usb_port>.
  UmockdevCdcAcmDevice(UMockdevTestbed* testbed, const std::string& tty_name, int usb_port = 1);
  ~UmockdevCdcAcmDevice();
  UmockdevCdcAcmDevice(const UmockdevCdcAcmDevice&) = delete;
  UmockdevCdcAcmDevice& operator=(const UmockdevCdcAcmDevice&) = delete;

  bool added() const { return added_; }
  const std::string& dev_path() const { return dev_path_; }
  // The far side of the pty: what the device sends is written here, what the host sent is
  // read here.
  int device_fd() const;
  // Removes the sysfs entries and the node, as the kernel does when the device is unplugged.
  void remove();

  // The next ioctl `request` on the node fails with `error_number`.
  void fail_next_ioctl(unsigned long request, int error_number);
  int modem_bits() const { return modem_bits_.load(); }
  unsigned ioctl_count(unsigned long request) const;

 private:
  static gboolean on_ioctl(UMockdevIoctlBase* handler, UMockdevIoctlClient* client, gpointer self);
  gboolean handle(UMockdevIoctlClient* client);

  UMockdevTestbed* testbed_;
  UMockdevIoctlBase* handler_ = nullptr;
  std::string dev_path_;
  std::string sys_path_;
  bool added_ = false;
  std::atomic<int> modem_bits_{0};
  mutable std::mutex mutex_;  // the handler runs on umockdev's worker thread
  unsigned long fail_request_ = 0;
  int fail_errno_ = 0;
  std::map<unsigned long, unsigned> ioctl_counts_;
};

}  // namespace suitkf::test

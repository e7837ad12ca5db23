// Two hidraw devices of one USB device emulated with umockdev, for the in-process hidapi tests:
// interface 0 a vendor collection (usage page 0xFF00, 64-byte input and output reports, an
// 8-byte feature report) on /dev/hidraw0, interface 1 a keyboard (usage page 0x01) on
// /dev/hidraw1. Reads and writes go through the pty umockdev puts behind each node; the ioctl
// handler answers the report descriptor and feature report ioctls. It runs on umockdev's worker
// thread, so its state is under a mutex.
#pragma once

#include <umockdev.h>

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace suitkf::test {

class UmockdevHidDevice {
 public:
  static constexpr uint16_t kVendorId = 0x1209;
  static constexpr uint16_t kProductId = 0x0002;
  static constexpr uint16_t kVendorUsagePage = 0xFF00;
  static constexpr uint16_t kKeyboardUsagePage = 0x0001;
  static constexpr size_t kReportSize = 64;
  static constexpr size_t kFeatureReportSize = 8;
  static constexpr const char* kVendorNode = "/dev/hidraw0";
  static constexpr const char* kKeyboardNode = "/dev/hidraw1";
  static constexpr const char* kManufacturer = "suitkf";
  static constexpr const char* kProduct = "umockdev hid";
  static constexpr const char* kSerial = "mock-hid-0001";

  explicit UmockdevHidDevice(UMockdevTestbed* testbed);
  ~UmockdevHidDevice();
  UmockdevHidDevice(const UmockdevHidDevice&) = delete;
  UmockdevHidDevice& operator=(const UmockdevHidDevice&) = delete;

  void plug();

  // The device side of /dev/hidraw0: what the host wrote, and input reports to send it.
  int vendor_fd() const;

  // Feature report 0 as the device holds it (what GET returns, what SET replaced).
  std::vector<uint8_t> feature_report() const;
  void set_feature_report(std::vector<uint8_t> report);
  // Makes the feature report ioctls fail with this errno (0 for none).
  void fail_feature_with(int err);
  int report_descriptor_requests() const;

  bool handle_ioctl(UMockdevIoctlClient* client);

 private:
  UMockdevTestbed* testbed_;
  UMockdevIoctlBase* handler_;  // serves both nodes

  mutable std::mutex mutex_;
  std::vector<uint8_t> feature_;
  int feature_errno_ = 0;
  int descriptor_requests_ = 0;
};

}  // namespace suitkf::test

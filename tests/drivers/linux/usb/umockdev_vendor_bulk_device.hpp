// A vendor bulk echo device emulated with umockdev, for the in-process libusb tests: sysfs
// entries and a usbdevfs ioctl handler that libusb's real Linux backend talks to. It answers
// string descriptor requests, echoes each OUT transfer on the IN pipe with real transfer
// boundaries (a transfer ends with a short or zero-length packet), and injects the failures the
// tests ask for. The handler runs on umockdev's worker thread, so all state is under a mutex.
#pragma once

#include <umockdev.h>

#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

namespace suitkf::test {

class UmockdevVendorBulkDevice {
 public:
  static constexpr uint16_t kVendorId = 0x1209;
  static constexpr uint16_t kProductId = 0x0001;
  static constexpr uint16_t kMaxPacketSize = 512;  // high speed bulk
  static constexpr uint8_t kInEndpoint = 0x81;
  static constexpr uint8_t kOutEndpoint = 0x01;
  static constexpr uint8_t kVendorInterface = 2;  // 0 is HID, 1 vendor without bulk pipes
  static constexpr const char* kManufacturer = "suitkf";
  static constexpr const char* kProduct = "umockdev bulk echo";
  static constexpr const char* kSerial = "mock-0001";

  explicit UmockdevVendorBulkDevice(UMockdevTestbed* testbed);
  ~UmockdevVendorBulkDevice();
  UmockdevVendorBulkDevice(const UmockdevVendorBulkDevice&) = delete;
  UmockdevVendorBulkDevice& operator=(const UmockdevVendorBulkDevice&) = delete;

  // Plugs the device in at bus 1, address `address`; unplug() removes it again.
  void plug(int address);
  void unplug();

  // Failure injection (errno values, 0 for none).
  void fail_claim_with(int err);
  void fail_submit_with(int err);
  void stall_next_in_transfer();
  // Pretends a kernel driver of that name is bound to the vendor interface.
  void bind_kernel_driver(const char* name);

  // What the host did.
  int claims() const;
  int kernel_driver_disconnects() const;
  std::vector<uint8_t> cleared_halts() const;

  // Called by umockdev on its thread.
  bool handle_ioctl(UMockdevIoctlClient* client);

 private:
  void submit(UMockdevIoctlClient* client);
  void reap(UMockdevIoctlClient* client);
  void discard(UMockdevIoctlClient* client);
  void answer_control(UMockdevIoctlData* urb_data);
  void out_packet(const uint8_t* data, int length);
  void serve_pending_in();
  void complete(UMockdevIoctlData* urb_data, int status, int actual_length);

  UMockdevTestbed* testbed_;
  UMockdevIoctlBase* handler_;
  std::string syspath_;
  std::string devnode_;

  mutable std::mutex mutex_;
  int claim_errno_ = 0;
  int submit_errno_ = 0;
  bool stall_next_in_ = false;
  std::string bound_driver_;
  int claims_ = 0;
  int disconnects_ = 0;
  std::vector<uint8_t> cleared_halts_;
  std::vector<uint8_t> out_transfer_;            // OUT transfer being received
  std::deque<std::vector<uint8_t>> echo_queue_;  // whole transfers to send back
  std::deque<UMockdevIoctlData*> pending_in_;    // IN URBs waiting for data (ref held)
  std::deque<UMockdevIoctlData*> completed_;     // URBs ready to reap (ref held)
};

}  // namespace suitkf::test

// suitkf::linux_usb against a device emulated with umockdev: libusb's real Linux usbfs backend
// runs unchanged, only the kernel's side of the ioctls is the emulated device of
// umockdev_vendor_bulk_device.hpp.
#include <gtest/gtest.h>
#include <libusb.h>
#include <umockdev.h>

#include <cerrno>
#include <chrono>
#include <numeric>
#include <vector>

#include "suitkf/linux/usb/usb_bulk_device.hpp"
#include "suitkf/linux/usb/usb_enumerate.hpp"
#include "suitkf/linux/usb/usb_status.hpp"
#include "umockdev_vendor_bulk_device.hpp"

namespace suitkf {
namespace {

using hal::IoStatus;
using linux_usb::UsbBulkDevice;
using linux_usb::UsbMatch;
using test::UmockdevVendorBulkDevice;

constexpr uint32_t kTimeoutMs = 1000;

UsbMatch emulated_device() {
  return {UmockdevVendorBulkDevice::kVendorId, UmockdevVendorBulkDevice::kProductId, ""};
}

std::vector<uint8_t> pattern(size_t n) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(i * 7 + 3);
  return v;
}

class UsbBulkUmockdev : public ::testing::Test {
 protected:
  UsbBulkUmockdev() : testbed_(umockdev_testbed_new()), device_(testbed_) {}
  ~UsbBulkUmockdev() override {
    device_.unplug();
    g_object_unref(testbed_);
  }

  // Writes `data` and reads the echo back into a buffer of `capacity` bytes.
  void expect_echo(UsbBulkDevice& usb, const std::vector<uint8_t>& data, size_t capacity) {
    const hal::IoResult w = usb.write(data.data(), data.size(), kTimeoutMs);
    ASSERT_EQ(w.status, IoStatus::kOk) << to_string(w.status);
    EXPECT_EQ(w.bytes, data.size());
    std::vector<uint8_t> back(capacity);
    const hal::IoResult r = usb.read(back.data(), back.size(), kTimeoutMs);
    ASSERT_EQ(r.status, IoStatus::kOk) << to_string(r.status);
    ASSERT_EQ(r.bytes, data.size());
    back.resize(r.bytes);
    EXPECT_EQ(back, data);
  }

  UMockdevTestbed* testbed_;
  UmockdevVendorBulkDevice device_;
};

TEST_F(UsbBulkUmockdev, EnumerateListsTheDeviceWithBusAddressAndStrings) {
  device_.plug(5);
  std::vector<linux_usb::UsbDeviceInfo> found;
  ASSERT_EQ(linux_usb::enumerate(emulated_device(), &found), IoStatus::kOk);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].bus, 1);
  EXPECT_EQ(found[0].address, 5);
  EXPECT_EQ(found[0].manufacturer, UmockdevVendorBulkDevice::kManufacturer);
  EXPECT_EQ(found[0].product, UmockdevVendorBulkDevice::kProduct);
  EXPECT_EQ(found[0].serial, UmockdevVendorBulkDevice::kSerial);
  EXPECT_EQ(found[0].strings_status, IoStatus::kOk);

  UsbMatch other_serial = emulated_device();
  other_serial.serial = "someone-else";
  ASSERT_EQ(linux_usb::enumerate(other_serial, &found), IoStatus::kOk);
  EXPECT_TRUE(found.empty());
}

TEST_F(UsbBulkUmockdev, OpenPicksTheFirstVendorInterfaceWithBothBulkPipesAndClaimsIt) {
  device_.plug(2);
  UsbBulkDevice usb(emulated_device());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  EXPECT_TRUE(usb.is_open());
  EXPECT_EQ(usb.pipe().interface_number, UmockdevVendorBulkDevice::kVendorInterface);
  EXPECT_EQ(usb.pipe().in_endpoint, UmockdevVendorBulkDevice::kInEndpoint);
  EXPECT_EQ(usb.pipe().out_endpoint, UmockdevVendorBulkDevice::kOutEndpoint);
  EXPECT_EQ(usb.pipe().in_max_packet_size, UmockdevVendorBulkDevice::kMaxPacketSize);
  EXPECT_EQ(usb.pipe().out_max_packet_size, UmockdevVendorBulkDevice::kMaxPacketSize);
  EXPECT_EQ(usb.bus(), 1);
  EXPECT_EQ(usb.address(), 2);
  EXPECT_EQ(device_.claims(), 1);
  EXPECT_FALSE(usb.detached_kernel_driver());
}

TEST_F(UsbBulkUmockdev, OpenBySerialNeedsTheRightSerial) {
  device_.plug(2);
  UsbMatch by_serial = emulated_device();
  by_serial.serial = UmockdevVendorBulkDevice::kSerial;
  UsbBulkDevice right(by_serial);
  EXPECT_EQ(right.open(), IoStatus::kOk);
  right.close();

  by_serial.serial = "someone-else";
  UsbBulkDevice wrong(by_serial);
  EXPECT_EQ(wrong.open(), IoStatus::kNotFound);
  EXPECT_FALSE(wrong.is_open());
}

TEST_F(UsbBulkUmockdev, NoMatchingDeviceIsNotFound) {
  UsbBulkDevice usb(emulated_device());
  EXPECT_EQ(usb.open(), IoStatus::kNotFound);
  uint8_t byte = 0;
  EXPECT_EQ(usb.read(&byte, 1, 10).status, IoStatus::kDisconnected);
}

TEST_F(UsbBulkUmockdev, BulkOutThenInReturnsEachTransferWhole) {
  device_.plug(2);
  UsbBulkDevice usb(emulated_device());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  for (size_t size : {1u, 64u, 100u, 511u, 513u, 2000u}) {
    SCOPED_TRACE(size);
    expect_echo(usb, pattern(size), 4096);
  }
}

TEST_F(UsbBulkUmockdev, WriteOfWholePacketsEndsWithAZeroLengthPacket) {
  device_.plug(2);
  UsbBulkDevice usb(emulated_device());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  // 1024 = 2 full packets: without the ZLP the device would still wait for the transfer's end,
  // and a read with room for more would time out.
  expect_echo(usb, pattern(2 * UmockdevVendorBulkDevice::kMaxPacketSize), 4096);
}

TEST_F(UsbBulkUmockdev, WithoutTheZeroLengthPacketTheDeviceWaitsForMore) {
  device_.plug(2);
  UsbBulkDevice usb(emulated_device(), linux_usb::UsbBulkOptions{false});
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  const std::vector<uint8_t> full = pattern(UmockdevVendorBulkDevice::kMaxPacketSize);
  ASSERT_EQ(usb.write(full.data(), full.size(), kTimeoutMs).status, IoStatus::kOk);
  std::vector<uint8_t> back(4096);
  EXPECT_EQ(usb.read(back.data(), back.size(), 100).status, IoStatus::kTimeout);
}

TEST_F(UsbBulkUmockdev, ZeroLengthTransferIsSkippedByRead) {
  device_.plug(2);
  UsbBulkDevice usb(emulated_device());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  ASSERT_EQ(usb.write(nullptr, 0, kTimeoutMs).status, IoStatus::kOk);  // echoed as a ZLP
  uint8_t buffer[512];
  EXPECT_EQ(usb.read(buffer, sizeof buffer, 100).status, IoStatus::kTimeout);
  ASSERT_EQ(usb.write(nullptr, 0, kTimeoutMs).status, IoStatus::kOk);
  expect_echo(usb, pattern(5), sizeof buffer);
}

TEST_F(UsbBulkUmockdev, ReadWithNothingPendingTimesOut) {
  device_.plug(2);
  UsbBulkDevice usb(emulated_device());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  uint8_t buffer[512];
  const auto start = std::chrono::steady_clock::now();
  const hal::IoResult r = usb.read(buffer, sizeof buffer, 100);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.status, IoStatus::kTimeout);
  EXPECT_EQ(r.bytes, 0u);
  EXPECT_GE(elapsed, std::chrono::milliseconds(100));
  EXPECT_LT(elapsed, std::chrono::milliseconds(2000));
  EXPECT_TRUE(usb.is_open());
  expect_echo(usb, pattern(10), 512);  // the discarded transfer left the pipe usable
}

TEST_F(UsbBulkUmockdev, StalledEndpointIsClearedAndReportedThenWorksAgain) {
  device_.plug(2);
  UsbBulkDevice usb(emulated_device());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  device_.stall_next_in_transfer();
  uint8_t buffer[512];
  EXPECT_EQ(usb.read(buffer, sizeof buffer, kTimeoutMs).status, IoStatus::kIoError);
  EXPECT_EQ(usb.stalls_cleared(), 1u);
  EXPECT_EQ(device_.cleared_halts(), std::vector<uint8_t>{UmockdevVendorBulkDevice::kInEndpoint});
  EXPECT_TRUE(usb.is_open());
  expect_echo(usb, pattern(33), 512);
}

TEST_F(UsbBulkUmockdev, TransferLargerThanTheReadBufferIsAnOverflow) {
  device_.plug(2);
  UsbBulkDevice usb(emulated_device());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  const std::vector<uint8_t> data = pattern(300);
  ASSERT_EQ(usb.write(data.data(), data.size(), kTimeoutMs).status, IoStatus::kOk);
  uint8_t small[100];
  EXPECT_EQ(usb.read(small, sizeof small, kTimeoutMs).status, IoStatus::kOverflow);
}

TEST_F(UsbBulkUmockdev, ClaimFailingWithEbusyIsBusy) {
  device_.plug(2);
  device_.fail_claim_with(EBUSY);
  UsbBulkDevice usb(emulated_device());
  EXPECT_EQ(usb.open(), IoStatus::kBusy);
  EXPECT_FALSE(usb.is_open());
  device_.fail_claim_with(0);
  EXPECT_EQ(usb.open(), IoStatus::kOk);  // once the other holder lets go
}

TEST_F(UsbBulkUmockdev, BoundKernelDriverIsDetachedBeforeClaiming) {
  device_.plug(2);
  device_.bind_kernel_driver("some_driver");
  UsbBulkDevice usb(emulated_device());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  EXPECT_TRUE(usb.detached_kernel_driver());
  EXPECT_EQ(device_.kernel_driver_disconnects(), 1);
  EXPECT_EQ(device_.claims(), 1);
}

TEST_F(UsbBulkUmockdev, SubmitFailingWithEnodevIsDisconnectedAndReconnectFindsTheNewAddress) {
  device_.plug(2);
  UsbBulkDevice usb(emulated_device());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  device_.fail_submit_with(ENODEV);
  const std::vector<uint8_t> data = pattern(8);
  EXPECT_EQ(usb.write(data.data(), data.size(), kTimeoutMs).status, IoStatus::kDisconnected);
  EXPECT_FALSE(usb.is_open());
  EXPECT_EQ(usb.write(data.data(), data.size(), kTimeoutMs).status, IoStatus::kDisconnected);

  device_.unplug();
  EXPECT_EQ(usb.reconnect(), IoStatus::kNotFound);
  device_.fail_submit_with(0);
  device_.plug(7);  // re-enumerated: another address
  ASSERT_EQ(usb.reconnect(), IoStatus::kOk);
  EXPECT_EQ(usb.address(), 7);
  expect_echo(usb, data, 512);
}

TEST(UsbStatus, LibusbErrorsMapToIoStatus) {
  using linux_usb::status_from_libusb;
  EXPECT_EQ(status_from_libusb(LIBUSB_SUCCESS), IoStatus::kOk);
  EXPECT_EQ(status_from_libusb(LIBUSB_ERROR_NO_DEVICE), IoStatus::kDisconnected);
  EXPECT_EQ(status_from_libusb(LIBUSB_ERROR_TIMEOUT), IoStatus::kTimeout);
  EXPECT_EQ(status_from_libusb(LIBUSB_ERROR_ACCESS), IoStatus::kPermission);
  EXPECT_EQ(status_from_libusb(LIBUSB_ERROR_BUSY), IoStatus::kBusy);
  EXPECT_EQ(status_from_libusb(LIBUSB_ERROR_NOT_FOUND), IoStatus::kNotFound);
  EXPECT_EQ(status_from_libusb(LIBUSB_ERROR_OVERFLOW), IoStatus::kOverflow);
  EXPECT_EQ(status_from_libusb(LIBUSB_ERROR_PIPE), IoStatus::kIoError);
  EXPECT_EQ(status_from_libusb(LIBUSB_ERROR_INVALID_PARAM), IoStatus::kInvalidArgument);
  EXPECT_EQ(status_from_libusb(LIBUSB_ERROR_OTHER), IoStatus::kIoError);
}

}  // namespace
}  // namespace suitkf

// suitkf::linux_hid against hidraw nodes emulated with umockdev: hidapi's real hidraw backend
// (libudev enumeration, open, poll/read/write, the HIDIOC* ioctls) runs unchanged; the kernel's
// side is umockdev_hid_device.hpp. Reads and writes pass through a pty, which keeps no report
// boundaries, so each test reads exactly one report's length.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <umockdev.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <vector>

#include "suitkf/linux/hid/hid_device.hpp"
#include "suitkf/linux/hid/hid_enumerate.hpp"
#include "suitkf/linux/hid/hid_status.hpp"
#include "umockdev_hid_device.hpp"

namespace suitkf {
namespace {

using hal::IoStatus;
using linux_hid::HidDevice;
using linux_hid::HidMatch;
using test::UmockdevHidDevice;

HidMatch vendor_collection() {
  return {UmockdevHidDevice::kVendorId, UmockdevHidDevice::kProductId,
          UmockdevHidDevice::kVendorUsagePage, ""};
}

// Reads exactly `n` bytes from the device side, or fewer if nothing more comes within 1 s.
std::vector<uint8_t> read_device_side(int fd, size_t n) {
  std::vector<uint8_t> got;
  while (got.size() < n) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 1000) != 1) break;
    uint8_t buffer[256];
    const ssize_t r = ::read(fd, buffer, std::min(sizeof buffer, n - got.size()));
    if (r <= 0) break;
    got.insert(got.end(), buffer, buffer + r);
  }
  return got;
}

class HidUmockdev : public ::testing::Test {
 protected:
  HidUmockdev() : testbed_(umockdev_testbed_new()), device_(testbed_) { device_.plug(); }
  ~HidUmockdev() override { g_object_unref(testbed_); }

  UMockdevTestbed* testbed_;
  UmockdevHidDevice device_;
};

TEST_F(HidUmockdev, EnumerateByUsagePageListsOnlyTheVendorCollection) {
  std::vector<linux_hid::HidDeviceInfo> found;
  ASSERT_EQ(linux_hid::enumerate(vendor_collection(), &found), IoStatus::kOk);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].path, UmockdevHidDevice::kVendorNode);
  EXPECT_EQ(found[0].usage_page, UmockdevHidDevice::kVendorUsagePage);
  EXPECT_EQ(found[0].usage, 1);
  EXPECT_EQ(found[0].interface_number, 0);
  EXPECT_EQ(found[0].manufacturer, UmockdevHidDevice::kManufacturer);
  EXPECT_EQ(found[0].product, UmockdevHidDevice::kProduct);
  EXPECT_EQ(found[0].serial, UmockdevHidDevice::kSerial);

  HidMatch any_page = vendor_collection();
  any_page.usage_page = 0;
  ASSERT_EQ(linux_hid::enumerate(any_page, &found), IoStatus::kOk);
  EXPECT_EQ(found.size(), 2u);  // the keyboard collection too

  HidMatch other_serial = vendor_collection();
  other_serial.serial = "someone-else";
  ASSERT_EQ(linux_hid::enumerate(other_serial, &found), IoStatus::kOk);
  EXPECT_TRUE(found.empty());
}

TEST_F(HidUmockdev, OpenByMatchOpensTheVendorNodeAndReadsItsDescriptor) {
  HidDevice hid(vendor_collection());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  EXPECT_TRUE(hid.is_open());
  EXPECT_EQ(hid.info().path, UmockdevHidDevice::kVendorNode);
  EXPECT_EQ(hid.info().serial, UmockdevHidDevice::kSerial);
  EXPECT_GE(device_.report_descriptor_requests(), 1);  // hidapi checks it is a hidraw node
}

TEST_F(HidUmockdev, OpenPathOfAMissingNodeIsNotFound) {
  HidDevice hid(vendor_collection());
  EXPECT_EQ(hid.open_path("/dev/hidraw9"), IoStatus::kNotFound);
  EXPECT_FALSE(hid.is_open());
}

TEST_F(HidUmockdev, WriteSendsZeroPaddedOutputReportsWithTheReportIdFirst) {
  HidDevice hid(vendor_collection());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  std::vector<uint8_t> data(100);
  for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>(i + 1);
  const hal::IoResult w = hid.write(data.data(), data.size(), 1000);
  ASSERT_EQ(w.status, IoStatus::kOk);
  EXPECT_EQ(w.bytes, data.size());

  // Two reports as hidraw receives them: report id 0, then 64 bytes each.
  const std::vector<uint8_t> got = read_device_side(device_.vendor_fd(), 2 * 65);
  ASSERT_EQ(got.size(), 2u * 65u);
  std::vector<uint8_t> expected;
  expected.push_back(0);
  expected.insert(expected.end(), data.begin(), data.begin() + 64);
  expected.push_back(0);
  expected.insert(expected.end(), data.begin() + 64, data.end());
  expected.resize(2 * 65, 0);
  EXPECT_EQ(got, expected);
}

TEST_F(HidUmockdev, ReadReturnsTheInputReportTheDeviceSent) {
  HidDevice hid(vendor_collection());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  std::vector<uint8_t> report(UmockdevHidDevice::kReportSize);
  for (size_t i = 0; i < report.size(); ++i) report[i] = static_cast<uint8_t>(0xFF - i);
  ASSERT_EQ(::write(device_.vendor_fd(), report.data(), report.size()),
            static_cast<ssize_t>(report.size()));
  std::vector<uint8_t> back(UmockdevHidDevice::kReportSize);
  const hal::IoResult r = hid.read(back.data(), back.size(), 1000);
  ASSERT_EQ(r.status, IoStatus::kOk);
  ASSERT_EQ(r.bytes, report.size());
  EXPECT_EQ(back, report);
}

TEST_F(HidUmockdev, ReadWithNothingPendingTimesOut) {
  HidDevice hid(vendor_collection());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  uint8_t report[UmockdevHidDevice::kReportSize];
  const auto start = std::chrono::steady_clock::now();
  const hal::IoResult r = hid.read(report, sizeof report, 100);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.status, IoStatus::kTimeout);
  EXPECT_EQ(r.bytes, 0u);
  EXPECT_GE(elapsed, std::chrono::milliseconds(100));
  EXPECT_TRUE(hid.is_open());
}

TEST_F(HidUmockdev, FeatureReportsRoundTripThroughTheIoctls) {
  HidDevice hid(vendor_collection());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  uint8_t got[1 + UmockdevHidDevice::kFeatureReportSize] = {};
  const hal::IoResult g = hid.get_feature_report(0, got, sizeof got);
  ASSERT_EQ(g.status, IoStatus::kOk);
  ASSERT_EQ(g.bytes, sizeof got);
  EXPECT_EQ(got[0], 0);
  const std::vector<uint8_t> held = device_.feature_report();
  EXPECT_EQ(std::vector<uint8_t>(got + 1, got + sizeof got), held);

  const uint8_t sent[1 + UmockdevHidDevice::kFeatureReportSize] = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  const hal::IoResult s = hid.send_feature_report(sent, sizeof sent);
  ASSERT_EQ(s.status, IoStatus::kOk);
  EXPECT_EQ(s.bytes, sizeof sent);
  EXPECT_EQ(device_.feature_report(), std::vector<uint8_t>(sent + 1, sent + sizeof sent));
}

TEST_F(HidUmockdev, FeatureIoctlErrorsBecomeStatuses) {
  HidDevice hid(vendor_collection());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  uint8_t report[1 + UmockdevHidDevice::kFeatureReportSize] = {};
  device_.fail_feature_with(EPIPE);  // the device stalled the control request
  EXPECT_EQ(hid.get_feature_report(0, report, sizeof report).status, IoStatus::kIoError);
  EXPECT_TRUE(hid.is_open());
  device_.fail_feature_with(ENODEV);  // hidraw's answer once the device is gone
  EXPECT_EQ(hid.send_feature_report(report, sizeof report).status, IoStatus::kDisconnected);
  EXPECT_FALSE(hid.is_open());
  EXPECT_EQ(hid.read(report, sizeof report, 10).status, IoStatus::kDisconnected);

  device_.fail_feature_with(0);  // the node is still there: reconnect opens it again
  ASSERT_EQ(hid.reconnect(), IoStatus::kOk);
  EXPECT_EQ(hid.info().path, UmockdevHidDevice::kVendorNode);
  EXPECT_EQ(hid.get_feature_report(0, report, sizeof report).status, IoStatus::kOk);
}

TEST_F(HidUmockdev, HangupOnTheNodeIsDisconnectedAndClosesTheHandle) {
  HidDevice hid(vendor_collection());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  // Replacing the device side of the pty with /dev/null hangs the node up, as an unplug does.
  const int null_fd = ::open("/dev/null", O_RDWR);
  ASSERT_GE(null_fd, 0);
  ASSERT_GE(::dup2(null_fd, device_.vendor_fd()), 0);
  ::close(null_fd);
  uint8_t report[UmockdevHidDevice::kReportSize];
  EXPECT_EQ(hid.read(report, sizeof report, 1000).status, IoStatus::kDisconnected);
  EXPECT_FALSE(hid.is_open());
}

TEST(HidStatus, ErrnoValuesMapToIoStatus) {
  using linux_hid::status_from_errno;
  EXPECT_EQ(status_from_errno(0), IoStatus::kOk);
  EXPECT_EQ(status_from_errno(ENODEV), IoStatus::kDisconnected);
  EXPECT_EQ(status_from_errno(ETIMEDOUT), IoStatus::kTimeout);
  EXPECT_EQ(status_from_errno(EACCES), IoStatus::kPermission);
  EXPECT_EQ(status_from_errno(EBUSY), IoStatus::kBusy);
  EXPECT_EQ(status_from_errno(ENOENT), IoStatus::kNotFound);
  EXPECT_EQ(status_from_errno(EPIPE), IoStatus::kIoError);
}

}  // namespace
}  // namespace suitkf

// suitkf::linux_hid inside the QEMU kernel guest (tests/guest): the real hidraw, usbhid and
// dummy_hcd, against the f_hid echo gadget of gadget_env.hpp. Run by suitkf_add_guest_test,
// never on the host.
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "gadget_env.hpp"
#include "suitkf/linux/hid/hid_device.hpp"
#include "suitkf/linux/hid/hid_enumerate.hpp"

namespace suitkf {
namespace {

namespace g = guest;
using hal::IoStatus;
using linux_hid::HidDevice;
using linux_hid::HidMatch;

constexpr uint32_t kReadTimeoutMs = 3000;  // the guest is emulated without KVM
constexpr long kReplugWaitMs = 5000;

HidMatch gadget() { return {g::kVendorId, g::kProductId, g::kHidUsagePage, ""}; }

std::vector<uint8_t> pattern(unsigned seed) {
  std::vector<uint8_t> v(g::kHidReportSize);
  for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<uint8_t>(seed + 3 * i + 1);
  return v;
}

// One output report out, the peer's input report back.
void expect_echo(HidDevice& hid, unsigned seed) {
  const std::vector<uint8_t> report = pattern(seed);
  const hal::IoResult w = hid.write(report.data(), report.size(), kReadTimeoutMs);
  ASSERT_EQ(w.status, IoStatus::kOk) << to_string(w.status);
  EXPECT_EQ(w.bytes, report.size());
  std::vector<uint8_t> back(g::kHidReportSize);
  const hal::IoResult r = hid.read(back.data(), back.size(), kReadTimeoutMs);
  ASSERT_EQ(r.status, IoStatus::kOk) << to_string(r.status);
  ASSERT_EQ(r.bytes, report.size());
  EXPECT_EQ(back, report);
}

TEST(HidGuest, EnumerateByVidPidAndVendorUsagePage) {
  std::vector<linux_hid::HidDeviceInfo> found;
  ASSERT_EQ(linux_hid::enumerate(gadget(), &found), IoStatus::kOk);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].path.rfind("/dev/hidraw", 0), 0u) << found[0].path;
  EXPECT_EQ(found[0].usage_page, g::kHidUsagePage);
  EXPECT_EQ(found[0].usage, 0x01);
  EXPECT_EQ(found[0].manufacturer, g::kManufacturer);
  EXPECT_EQ(found[0].product, g::kProduct);
  EXPECT_EQ(found[0].serial, g::kSerial);

  HidMatch other_page = gadget();
  other_page.usage_page = 0x0001;  // Generic Desktop: not this device
  ASSERT_EQ(linux_hid::enumerate(other_page, &found), IoStatus::kOk);
  EXPECT_TRUE(found.empty());
}

TEST(HidGuest, WriteThenReadEchoesTheReport) {
  HidDevice hid(gadget());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  expect_echo(hid, 1);
  expect_echo(hid, 2);
}

TEST(HidGuest, FeatureReportIsAnsweredByTheGadget) {
  HidDevice hid(gadget());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  std::vector<uint8_t> report(1 + g::kHidReportSize, 0xEE);
  const hal::IoResult r = hid.get_feature_report(0, report.data(), report.size());
  ASSERT_EQ(r.status, IoStatus::kOk) << to_string(r.status);
  // Report id 0 first, then what f_hid answered to GET_REPORT (up to report_length bytes).
  EXPECT_EQ(report[0], 0);
  EXPECT_GE(r.bytes, 2u);
  EXPECT_LE(r.bytes, report.size());
}

TEST(HidGuest, ReadWithNothingPendingTimesOut) {
  HidDevice hid(gadget());
  ASSERT_EQ(hid.open(), IoStatus::kOk);
  std::vector<uint8_t> back(g::kHidReportSize);
  const auto start = std::chrono::steady_clock::now();
  const hal::IoResult r = hid.read(back.data(), back.size(), 300);
  EXPECT_EQ(r.status, IoStatus::kTimeout);
  EXPECT_EQ(r.bytes, 0u);
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(300));
  EXPECT_TRUE(hid.is_open());
}

TEST(HidGuest, UnplugIsDisconnectedAndReplugReconnects) {
  HidDevice hid(gadget());
  ASSERT_EQ(hid.open(), IoStatus::kOk);

  ASSERT_TRUE(g::unplug());
  std::vector<uint8_t> back(g::kHidReportSize);
  IoStatus status = IoStatus::kTimeout;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(kReplugWaitMs);
  while (status == IoStatus::kTimeout && std::chrono::steady_clock::now() < give_up) {
    status = hid.read(back.data(), back.size(), 200).status;
  }
  EXPECT_EQ(status, IoStatus::kDisconnected) << to_string(status);
  EXPECT_FALSE(hid.is_open());

  ASSERT_TRUE(g::replug());
  IoStatus reconnected = IoStatus::kNotFound;
  for (long waited = 0; waited <= kReplugWaitMs && reconnected != IoStatus::kOk; waited += 100) {
    reconnected = hid.reconnect();
    if (reconnected != IoStatus::kOk) g::sleep_ms(100);
  }
  ASSERT_EQ(reconnected, IoStatus::kOk) << to_string(reconnected);
  expect_echo(hid, 3);
}

}  // namespace
}  // namespace suitkf

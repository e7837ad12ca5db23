// suitkf::linux_usb inside the QEMU kernel guest (tests/guest): the real Linux USB host stack on
// dummy_hcd, against the FunctionFS vendor-bulk echo gadget of gadget_env.hpp. Run by
// suitkf_add_guest_test, never on the host.
#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <vector>

#include "gadget_env.hpp"
#include "suitkf/linux/usb/usb_bulk_device.hpp"
#include "suitkf/linux/usb/usb_enumerate.hpp"

namespace suitkf {
namespace {

namespace g = guest;
using hal::IoStatus;
using linux_usb::UsbBulkDevice;
using linux_usb::UsbMatch;

// The guest is emulated without KVM: keep every wait generous.
constexpr uint32_t kTransferTimeoutMs = 3000;
constexpr long kReplugWaitMs = 5000;

UsbMatch gadget() { return {g::kVendorId, g::kProductId, g::kSerial}; }

std::vector<uint8_t> pattern(size_t n, unsigned seed) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(seed + 13 * i);
  return v;
}

// The echo peer reads one packet at a time and writes it straight back, blocking until the host
// takes it; so the IN transfer must be pending while the OUT transfer runs (as a logger's reader
// thread would be), or a transfer over one packet stalls both directions.
std::vector<uint8_t> echo(UsbBulkDevice& usb, const std::vector<uint8_t>& data, size_t capacity,
                          IoStatus* read_status) {
  auto reader = std::async(std::launch::async, [&usb, capacity] {
    std::vector<uint8_t> back(capacity);
    const hal::IoResult r = usb.read(back.data(), back.size(), kTransferTimeoutMs);
    back.resize(r.bytes);
    return std::make_pair(r.status, back);
  });
  const hal::IoResult w = usb.write(data.data(), data.size(), kTransferTimeoutMs);
  EXPECT_EQ(w.status, IoStatus::kOk) << to_string(w.status);
  EXPECT_EQ(w.bytes, data.size());
  auto [status, back] = reader.get();
  *read_status = status;
  return back;
}

// Drains whatever a previous test left in flight (nothing, normally).
void drain(UsbBulkDevice& usb) {
  uint8_t buffer[4096];
  while (usb.read(buffer, sizeof buffer, 50).ok()) {
  }
}

TEST(UsbGuest, EnumerateListsTheGadgetWithItsStrings) {
  std::vector<linux_usb::UsbDeviceInfo> found;
  ASSERT_EQ(linux_usb::enumerate(gadget(), &found), IoStatus::kOk);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].manufacturer, g::kManufacturer);
  EXPECT_EQ(found[0].product, g::kProduct);
  EXPECT_EQ(found[0].serial, g::kSerial);
  EXPECT_NE(found[0].address, 0);
}

TEST(UsbGuest, OpenFindsTheVendorInterfaceAndBothBulkEndpointsAndClaimsIt) {
  UsbBulkDevice usb(gadget());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  EXPECT_EQ(usb.pipe().in_endpoint, g::kBulkInEndpoint);
  // dummy_hcd assigns the OUT address (gadget_env.hpp): whatever it is, it came from the
  // descriptors, and it is an OUT endpoint.
  EXPECT_EQ(usb.pipe().out_endpoint, g::kGuestBulkOutEndpoint);
  EXPECT_EQ(usb.pipe().out_endpoint & 0x80, 0);
  // dummy_hcd runs at high speed: 512-byte bulk packets.
  EXPECT_EQ(usb.pipe().in_max_packet_size, 512);
  EXPECT_EQ(usb.pipe().out_max_packet_size, 512);
  EXPECT_FALSE(usb.detached_kernel_driver());  // no kernel driver binds a vendor interface
}

TEST(UsbGuest, BulkOutThenInEchoesSeveralSizes) {
  UsbBulkDevice usb(gadget());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  drain(usb);
  const size_t packet = usb.pipe().in_max_packet_size;
  // Short transfers, one packet less one, and more than one packet with a short tail.
  for (size_t size : {size_t{1}, size_t{64}, packet - 1, packet + 1, 3 * packet + 17}) {
    SCOPED_TRACE(size);
    IoStatus status = IoStatus::kIoError;
    const std::vector<uint8_t> data = pattern(size, static_cast<unsigned>(size));
    EXPECT_EQ(echo(usb, data, 4096, &status), data);
    EXPECT_EQ(status, IoStatus::kOk) << to_string(status);
  }
}

TEST(UsbGuest, TransfersOfWholePacketsEchoWithTheZeroLengthPacket) {
  UsbBulkDevice usb(gadget());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  drain(usb);
  const size_t packet = usb.pipe().in_max_packet_size;
  for (size_t size : {packet, 2 * packet}) {
    SCOPED_TRACE(size);
    IoStatus status = IoStatus::kIoError;
    const std::vector<uint8_t> data = pattern(size, 5);
    // Exactly the transfer's size: the read ends when it is full, whether or not the peer
    // ends its IN transfer with a zero-length packet (read() skips that one if it comes).
    EXPECT_EQ(echo(usb, data, size, &status), data);
    EXPECT_EQ(status, IoStatus::kOk) << to_string(status);
  }
  // Whatever terminator the peer sent is gone: a short transfer comes back on its own.
  IoStatus status = IoStatus::kIoError;
  const std::vector<uint8_t> tail = pattern(9, 1);
  EXPECT_EQ(echo(usb, tail, 4096, &status), tail);
  EXPECT_EQ(status, IoStatus::kOk);
}

TEST(UsbGuest, ReadWithNothingPendingTimesOut) {
  UsbBulkDevice usb(gadget());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  drain(usb);
  uint8_t buffer[512];
  const auto start = std::chrono::steady_clock::now();
  const hal::IoResult r = usb.read(buffer, sizeof buffer, 300);
  EXPECT_EQ(r.status, IoStatus::kTimeout);
  EXPECT_EQ(r.bytes, 0u);
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(300));
  EXPECT_TRUE(usb.is_open());
}

TEST(UsbGuest, UnplugIsDisconnectedAndReplugReconnects) {
  UsbBulkDevice usb(gadget());
  ASSERT_EQ(usb.open(), IoStatus::kOk);
  const uint8_t address_before = usb.address();

  ASSERT_TRUE(g::unplug());
  // The host notices asynchronously: reads time out until it does.
  uint8_t buffer[512];
  IoStatus status = IoStatus::kTimeout;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(kReplugWaitMs);
  while (status == IoStatus::kTimeout && std::chrono::steady_clock::now() < give_up) {
    status = usb.read(buffer, sizeof buffer, 200).status;
  }
  EXPECT_EQ(status, IoStatus::kDisconnected) << to_string(status);
  EXPECT_FALSE(usb.is_open());
  EXPECT_EQ(usb.write(buffer, 1, 100).status, IoStatus::kDisconnected);

  ASSERT_TRUE(g::replug());
  IoStatus reconnected = IoStatus::kNotFound;
  for (long waited = 0; waited <= kReplugWaitMs && reconnected != IoStatus::kOk; waited += 100) {
    reconnected = usb.reconnect();
    if (reconnected != IoStatus::kOk) g::sleep_ms(100);
  }
  ASSERT_EQ(reconnected, IoStatus::kOk) << to_string(reconnected);
  EXPECT_NE(usb.address(), address_before);  // a new enumeration, a new address
  const std::vector<uint8_t> data = pattern(100, 42);
  EXPECT_EQ(echo(usb, data, 4096, &status), data);
  EXPECT_EQ(status, IoStatus::kOk) << to_string(status);
}

}  // namespace
}  // namespace suitkf

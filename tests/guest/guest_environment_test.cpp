// The smoke test of the guest contract (gadget_env.hpp), run inside the kernel guest: every
// transport is there and its echo peer answers through the real kernel drivers, and an
// unplug/replug takes the device away and brings it back with every peer still answering.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <hidapi/hidapi.h>
#include <libusb-1.0/libusb.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "gadget_env.hpp"

namespace {

namespace g = suitkf::guest;
using Bytes = std::vector<unsigned char>;

Bytes pattern(size_t size, unsigned seed) {
  Bytes b(size);
  for (size_t i = 0; i < size; ++i) b[i] = static_cast<unsigned char>(seed + 7 * i);
  return b;
}

bool exists(const char* path) {
  struct stat st {};
  return ::stat(path, &st) == 0;
}

// Polls cond every 50 ms until it holds or timeout_ms have passed (counting cond's own time).
template <typename Cond>
bool wait_until(long timeout_ms, Cond cond) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (!cond()) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    g::sleep_ms(50);
  }
  return true;
}

// Reads exactly size bytes from fd, waiting at most timeout_ms in all.
Bytes read_exactly(int fd, size_t size, long timeout_ms) {
  Bytes got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  unsigned char buf[512];
  while (got.size() < size) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) break;
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(left)) <= 0) break;
    const ssize_t n = ::read(fd, buf, std::min(sizeof buf, size - got.size()));
    if (n <= 0) break;
    got.insert(got.end(), buf, buf + n);
  }
  return got;
}

int open_raw_tty(const char* path) {
  const int fd = ::open(path, O_RDWR | O_NOCTTY);
  if (fd < 0) return -1;
  termios t{};
  tcgetattr(fd, &t);
  cfmakeraw(&t);
  cfsetspeed(&t, B115200);
  tcsetattr(fd, TCSANOW, &t);
  tcflush(fd, TCIOFLUSH);
  return fd;
}

// Writes data to a raw tty and returns what comes back.
Bytes tty_round_trip(const char* path, const Bytes& data) {
  const int fd = open_raw_tty(path);
  if (fd < 0) return {};
  Bytes got;
  if (::write(fd, data.data(), data.size()) == static_cast<ssize_t>(data.size())) {
    got = read_exactly(fd, data.size(), 3000);
  }
  ::close(fd);
  return got;
}

// One 64-byte output report through hidapi, and the input report the peer answers with.
Bytes hid_round_trip(const Bytes& report) {
  Bytes got;
  hid_device_info* list = hid_enumerate(g::kVendorId, g::kProductId);
  for (hid_device_info* d = list; d != nullptr; d = d->next) {
    if (d->usage_page != g::kHidUsagePage) continue;
    hid_device* dev = hid_open_path(d->path);
    if (dev == nullptr) break;
    Bytes out(1, 0);  // report id 0: the device has no numbered reports
    out.insert(out.end(), report.begin(), report.end());
    if (hid_write(dev, out.data(), out.size()) == static_cast<int>(out.size())) {
      Bytes in(g::kHidReportSize);
      const int n = hid_read_timeout(dev, in.data(), in.size(), 3000);
      if (n > 0) got.assign(in.begin(), in.begin() + n);
    }
    hid_close(dev);
    break;
  }
  hid_free_enumeration(list);
  return got;
}

// The vendor interface: its number, or -1 if the device has no class-0xFF interface with
// bulk OUT kGuestBulkOutEndpoint and bulk IN kBulkInEndpoint.
int vendor_interface(libusb_device_handle* h) {
  libusb_config_descriptor* config = nullptr;
  if (libusb_get_active_config_descriptor(libusb_get_device(h), &config) != 0) return -1;
  int found = -1;
  for (int i = 0; i < config->bNumInterfaces && found < 0; ++i) {
    const libusb_interface_descriptor& alt = config->interface[i].altsetting[0];
    if (alt.bInterfaceClass != g::kVendorInterfaceClass || alt.bNumEndpoints != 2) continue;
    const bool out_ok = alt.endpoint[0].bEndpointAddress == g::kGuestBulkOutEndpoint ||
                        alt.endpoint[1].bEndpointAddress == g::kGuestBulkOutEndpoint;
    const bool in_ok = alt.endpoint[0].bEndpointAddress == g::kBulkInEndpoint ||
                       alt.endpoint[1].bEndpointAddress == g::kBulkInEndpoint;
    if (out_ok && in_ok) found = alt.bInterfaceNumber;
  }
  libusb_free_config_descriptor(config);
  return found;
}

// One bulk OUT transfer through libusb (ended by a zero-length packet when it is a whole number
// of packets, as a device needs to see its end) and the IN transfer the FunctionFS peer echoes.
Bytes vendor_round_trip(Bytes data) {
  libusb_context* ctx = nullptr;
  if (libusb_init(&ctx) != 0) return {};
  Bytes got;
  libusb_device_handle* h = libusb_open_device_with_vid_pid(ctx, g::kVendorId, g::kProductId);
  const int intf = h != nullptr ? vendor_interface(h) : -1;
  if (intf >= 0 && libusb_claim_interface(h, intf) == 0) {
    int sent = 0;
    int r = libusb_bulk_transfer(h, g::kGuestBulkOutEndpoint, data.data(),
                                 static_cast<int>(data.size()), &sent, 3000);
    if (r == 0 && data.size() % 512 == 0) {
      int zlp = 0;
      r = libusb_bulk_transfer(h, g::kGuestBulkOutEndpoint, nullptr, 0, &zlp, 3000);
    }
    if (r == 0 && sent == static_cast<int>(data.size())) {
      // More room than was sent: the transfer must end at the peer's short or zero-length packet.
      Bytes in(data.size() + 512);
      int n = 0;
      r = libusb_bulk_transfer(h, g::kBulkInEndpoint, in.data(), static_cast<int>(in.size()), &n,
                               3000);
      if (r == 0) got.assign(in.begin(), in.begin() + n);
    }
    if (r != 0) std::fprintf(stderr, "vendor bulk: %s\n", libusb_error_name(r));
    libusb_release_interface(h, intf);
  }
  if (h != nullptr) libusb_close(h);
  libusb_exit(ctx);
  return got;
}

TEST(GuestEnvironment, Vcan0IsUpAndCarriesAFrameBetweenTwoRawSockets) {
  auto open_bound = []() {
    const int s = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (s < 0) return -1;
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(if_nametoindex(g::kCanInterface));
    if (addr.can_ifindex == 0 || ::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      ::close(s);
      return -1;
    }
    return s;
  };
  const int tx = open_bound();
  const int rx = open_bound();
  ASSERT_GE(tx, 0) << "CAN_RAW on " << g::kCanInterface << ": " << std::strerror(errno);
  ASSERT_GE(rx, 0);
  ifreq ifr{};
  std::snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", g::kCanInterface);
  ASSERT_EQ(::ioctl(tx, SIOCGIFFLAGS, &ifr), 0);
  EXPECT_TRUE(ifr.ifr_flags & IFF_UP);

  can_frame frame{};
  frame.can_id = 0x123;
  frame.can_dlc = 4;
  frame.data[0] = 0xde;
  frame.data[3] = 0xef;
  ASSERT_EQ(::write(tx, &frame, sizeof frame), static_cast<ssize_t>(sizeof frame));
  can_frame got{};
  pollfd p{rx, POLLIN, 0};
  ASSERT_EQ(::poll(&p, 1, 2000), 1);
  ASSERT_EQ(::read(rx, &got, sizeof got), static_cast<ssize_t>(sizeof got));
  EXPECT_EQ(got.can_id, 0x123u);
  EXPECT_EQ(got.can_dlc, 4);
  EXPECT_EQ(got.data[0], 0xde);
  EXPECT_EQ(got.data[3], 0xef);
  ::close(tx);
  ::close(rx);
}

TEST(GuestEnvironment, AcmHostTtyEchoesThroughTheGadgetPeer) {
  ASSERT_TRUE(exists(g::kAcmHostPath));
  const Bytes data = pattern(300, 1);
  EXPECT_EQ(tty_round_trip(g::kAcmHostPath, data), data);
}

TEST(GuestEnvironment, HidrawNodeWithVendorUsagePageEchoesA64ByteReport) {
  ASSERT_EQ(hid_init(), 0);
  const Bytes report = pattern(g::kHidReportSize, 2);
  EXPECT_EQ(hid_round_trip(report), report);
  hid_exit();
}

TEST(GuestEnvironment, UsbDeviceIsInDevBusUsbWithTheGadgetIds) {
  libusb_context* ctx = nullptr;
  ASSERT_EQ(libusb_init(&ctx), 0);
  libusb_device** list = nullptr;
  const ssize_t n = libusb_get_device_list(ctx, &list);
  bool found = false;
  for (ssize_t i = 0; i < n; ++i) {
    libusb_device_descriptor d{};
    if (libusb_get_device_descriptor(list[i], &d) != 0) continue;
    if (d.idVendor != g::kVendorId || d.idProduct != g::kProductId) continue;
    char node[64];
    std::snprintf(node, sizeof node, "/dev/bus/usb/%03u/%03u", libusb_get_bus_number(list[i]),
                  libusb_get_device_address(list[i]));
    found = exists(node);
  }
  libusb_free_device_list(list, 1);
  libusb_exit(ctx);
  EXPECT_TRUE(found);
}

TEST(GuestEnvironment, VendorBulkEchoesShortAndPacketMultipleTransfers) {
  const Bytes short_transfer = pattern(100, 3);
  EXPECT_EQ(vendor_round_trip(short_transfer), short_transfer);
  const Bytes two_packets = pattern(1024, 4);
  EXPECT_EQ(vendor_round_trip(two_packets), two_packets);
}

TEST(GuestEnvironment, UartTtyS1EchoesEveryByte) {
  ASSERT_TRUE(exists(g::kUartPath));
  const Bytes data = pattern(256, 5);
  EXPECT_EQ(tty_round_trip(g::kUartPath, data), data);
}

TEST(GuestEnvironment, UnplugRemovesTheAcmTtyAndReplugBringsBackEveryPeer) {
  ASSERT_TRUE(g::unplug());
  EXPECT_TRUE(wait_until(5000, [] { return !exists(g::kAcmHostPath); }));
  ASSERT_TRUE(g::replug());
  ASSERT_TRUE(wait_until(10000, [] { return exists(g::kAcmHostPath); }));

  const Bytes data = pattern(64, 6);
  EXPECT_TRUE(wait_until(5000, [&] { return tty_round_trip(g::kAcmHostPath, data) == data; }));
  ASSERT_EQ(hid_init(), 0);
  const Bytes report = pattern(g::kHidReportSize, 7);
  EXPECT_TRUE(wait_until(5000, [&] { return hid_round_trip(report) == report; }));
  hid_exit();
  const Bytes bulk = pattern(700, 8);
  EXPECT_TRUE(wait_until(5000, [&] { return vendor_round_trip(bulk) == bulk; }));
}

}  // namespace

// suitkf::linux_serial inside the QEMU kernel guest (tests/guest): the real cdc-acm driver on
// dummy_hcd, whose gadget side (/dev/ttyGS0) echoes every byte, and a 16550 UART (/dev/ttyS1)
// whose far end echoes too. Unplug and replug are the gadget's unbind and bind (gadget_env.hpp).
// Not discovered by gtest: run_guest.sh runs the whole binary in the guest.
#include <gtest/gtest.h>
#include <termios.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "gadget_env.hpp"
#include "suitkf/linux/serial/serial_port.hpp"

namespace suitkf {
namespace {

using hal::IoResult;
using hal::IoStatus;
using linux_serial::SerialPort;
using linux_serial::SerialPortInfo;
using linux_serial::SerialPortMatch;
using linux_serial::SerialTransport;
using Clock = std::chrono::steady_clock;

SerialPortMatch the_gadget() {
  return SerialPortMatch::by_usb(guest::kVendorId, guest::kProductId, guest::kSerial);
}

std::vector<uint8_t> pattern(size_t n, uint8_t seed) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(i * 31 + seed);
  return v;
}

// Writes `data` in chunks and reads the echo back as it comes, so that neither side's buffer
// fills up; fails the test if the echo differs or stalls for `stall_ms`.
void expect_echo(SerialPort& port, const std::vector<uint8_t>& data, uint32_t stall_ms = 3000) {
  std::vector<uint8_t> back;
  back.reserve(data.size());
  size_t sent = 0;
  auto last_progress = Clock::now();
  while (back.size() < data.size()) {
    if (sent < data.size()) {
      const size_t chunk = std::min<size_t>(1024, data.size() - sent);
      const IoResult w = port.write(data.data() + sent, chunk, 10);
      ASSERT_TRUE(w.status == IoStatus::kOk || w.status == IoStatus::kTimeout)
          << to_string(w.status) << " after " << sent << " bytes sent";
      sent += w.bytes;
    }
    uint8_t buf[4096];
    const IoResult r = port.read(buf, sizeof buf, sent < data.size() ? 0 : 100);
    if (r.status == IoStatus::kOk) {
      back.insert(back.end(), buf, buf + r.bytes);
      last_progress = Clock::now();
    } else {
      ASSERT_EQ(r.status, IoStatus::kTimeout) << to_string(r.status);
    }
    ASSERT_LT(Clock::now() - last_progress, std::chrono::milliseconds(stall_ms))
        << "echo stalled: " << sent << " sent, " << back.size() << " back";
  }
  EXPECT_EQ(back, data);
}

TEST(SerialGuestCdcAcm, ListsTheGadgetByVidPidWithItsStrings) {
  std::vector<SerialPortInfo> ports;
  ASSERT_EQ(linux_serial::list_serial_ports(&ports), IoStatus::kOk);
  const SerialPortInfo* acm = nullptr;
  for (const SerialPortInfo& p : ports) {
    std::printf("port %s (%s) %s %04x:%04x\n", p.path.c_str(), to_string(p.transport),
                p.description.c_str(), p.usb_vid, p.usb_pid);
    if (the_gadget().matches(p)) acm = &p;
  }
  ASSERT_NE(acm, nullptr);
  EXPECT_EQ(acm->transport, SerialTransport::kUsb);
  EXPECT_EQ(acm->path, guest::kAcmHostPath);
  EXPECT_EQ(acm->usb_manufacturer, guest::kManufacturer);
  EXPECT_EQ(acm->usb_product, guest::kProduct);
  EXPECT_EQ(acm->usb_serial, guest::kSerial);
}

TEST(SerialGuestCdcAcm, EchoAtOneMegabaud8N1) {
  SerialPort port(the_gadget());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  expect_echo(port, pattern(64, 1));
}

TEST(SerialGuestCdcAcm, LargeTransferComesBackIntact) {
  SerialPort port(the_gadget());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  const auto start = Clock::now();
  const std::vector<uint8_t> data = pattern(256 * 1024, 7);
  expect_echo(port, data);
  const double s = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("256 KiB echoed in %.2f s (%.0f KiB/s each way)\n", s, 256 / s);
}

TEST(SerialGuestCdcAcm, ReadTimesOutWhenThePeerIsSilent) {
  SerialPort port(the_gadget());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  uint8_t buf[16];
  const auto start = Clock::now();
  EXPECT_EQ(port.read(buf, sizeof buf, 200).status, IoStatus::kTimeout);
  EXPECT_GE(Clock::now() - start, std::chrono::milliseconds(195));
  EXPECT_TRUE(port.is_open());
}

TEST(SerialGuestCdcAcm, UnplugIsDisconnectedAndReplugReconnectsWithinFiveSeconds) {
  SerialPort port(the_gadget());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  expect_echo(port, pattern(32, 3));

  ASSERT_TRUE(guest::unplug());
  IoStatus status = IoStatus::kTimeout;
  const auto unplugged = Clock::now();
  uint8_t buf[64];
  while (status == IoStatus::kTimeout && Clock::now() - unplugged < std::chrono::seconds(5)) {
    status = port.read(buf, sizeof buf, 100).status;
  }
  EXPECT_EQ(status, IoStatus::kDisconnected) << to_string(status);
  EXPECT_FALSE(port.is_open());
  std::printf("unplug seen after %.0f ms\n",
              std::chrono::duration<double, std::milli>(Clock::now() - unplugged).count());

  ASSERT_TRUE(guest::replug());
  const auto replugged = Clock::now();
  status = port.reconnect();
  while (status != IoStatus::kOk && Clock::now() - replugged < std::chrono::seconds(5)) {
    guest::sleep_ms(100);
    status = port.reconnect();
  }
  ASSERT_EQ(status, IoStatus::kOk) << to_string(status);
  std::printf("reconnected as %s after %.0f ms\n", port.info().path.c_str(),
              std::chrono::duration<double, std::milli>(Clock::now() - replugged).count());
  expect_echo(port, pattern(64, 9));
}

constexpr uint32_t kUartBaud = 115200;  // a 16550's highest standard rate (1.8432 MHz / 16)

TEST(SerialGuestUart, IsANativePort) {
  SerialPortInfo info;
  ASSERT_EQ(linux_serial::describe_serial_port(guest::kUartPath, &info), IoStatus::kOk);
  EXPECT_EQ(info.transport, SerialTransport::kNative);
}

TEST(SerialGuestUart, LineSettingsReachTheRealDriver) {
  // The settings a pty ignores (serial_umockdev_test): data bits, parity, RTS/CTS.
  linux_serial::SerialConfig config;
  config.baud_rate = kUartBaud;
  config.data_bits = 7;
  config.parity = linux_serial::Parity::kEven;
  config.stop_bits = 2;
  config.flow_control = linux_serial::FlowControl::kRtsCts;
  SerialPort port(SerialPortMatch::by_path(guest::kUartPath), config);
  ASSERT_EQ(port.open(), IoStatus::kOk);
  termios t{};
  ASSERT_EQ(tcgetattr(port.native_handle(), &t), 0);
  EXPECT_EQ(cfgetospeed(&t), static_cast<speed_t>(B115200));
  EXPECT_EQ(t.c_cflag & CSIZE, static_cast<tcflag_t>(CS7));
  EXPECT_NE(t.c_cflag & PARENB, 0u);
  EXPECT_EQ(t.c_cflag & PARODD, 0u);
  EXPECT_NE(t.c_cflag & CSTOPB, 0u);
  EXPECT_NE(t.c_cflag & CRTSCTS, 0u);
}

TEST(SerialGuestUart, EchoAndTimeout) {
  linux_serial::SerialConfig config;
  config.baud_rate = kUartBaud;
  SerialPort port(SerialPortMatch::by_path(guest::kUartPath), config);
  ASSERT_EQ(port.open(), IoStatus::kOk);
  ASSERT_EQ(port.flush_input(), IoStatus::kOk);
  expect_echo(port, pattern(256, 5));
  uint8_t buf[16];
  EXPECT_EQ(port.read(buf, sizeof buf, 200).status, IoStatus::kTimeout);
}

}  // namespace
}  // namespace suitkf

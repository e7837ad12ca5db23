// suitkf::linux_serial against a CDC-ACM port emulated with umockdev: libserialport's real Linux
// code enumerates sysfs and configures the tty; the node is a pty whose far side the test holds
// (umockdev_cdc_acm_device.hpp). What a pty cannot show (a real hang-up of cdc-acm) is covered
// by serial_guest_test in the kernel guest.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <umockdev.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <memory>
#include <vector>

#include "suitkf/linux/serial/serial_port.hpp"
#include "umockdev_cdc_acm_device.hpp"

// The kernel's struct termios2 (asm-generic/termbits.h), declared here because
// <asm/termbits.h> clashes with glibc's <termios.h>; TCGETS2 needs the complete type.
struct termios2 {
  tcflag_t c_iflag;
  tcflag_t c_oflag;
  tcflag_t c_cflag;
  tcflag_t c_lflag;
  cc_t c_line;
  cc_t c_cc[19];
  speed_t c_ispeed;
  speed_t c_ospeed;
};

namespace suitkf {
namespace {

using hal::IoResult;
using hal::IoStatus;
using linux_serial::SerialPort;
using linux_serial::SerialPortInfo;
using linux_serial::SerialPortMatch;
using linux_serial::SerialTransport;
using test::UmockdevCdcAcmDevice;

constexpr uint32_t kTimeoutMs = 1000;

SerialPortMatch emulated_port() {
  return SerialPortMatch::by_usb(UmockdevCdcAcmDevice::kVendorId, UmockdevCdcAcmDevice::kProductId,
                                 UmockdevCdcAcmDevice::kSerial);
}

std::vector<uint8_t> pattern(size_t n) {
  std::vector<uint8_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(i * 13 + 5);
  return v;
}

// The line rate the tty really has: libserialport sets it with TCSETS2 (BOTHER), which
// glibc's cfgetospeed() cannot show. The pty master answers for its slave.
speed_t output_baud(int master_fd) {
  termios2 t{};
  return ioctl(master_fd, TCGETS2, &t) == 0 ? t.c_ospeed : 0;
}

// Reads exactly n bytes from the device side of the pty, or fewer at the timeout.
std::vector<uint8_t> read_device_side(int fd, size_t n) {
  std::vector<uint8_t> out;
  while (out.size() < n) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, static_cast<int>(kTimeoutMs)) <= 0) break;
    uint8_t buf[4096];
    const ssize_t got = ::read(fd, buf, sizeof buf < n - out.size() ? sizeof buf : n - out.size());
    if (got <= 0) break;
    out.insert(out.end(), buf, buf + got);
  }
  return out;
}

class SerialUmockdev : public ::testing::Test {
 protected:
  SerialUmockdev()
      : testbed_(umockdev_testbed_new()),
        device_(std::make_unique<UmockdevCdcAcmDevice>(testbed_, "ttyACM0")) {}
  ~SerialUmockdev() override {
    device_.reset();
    g_object_unref(testbed_);
  }

  UMockdevTestbed* testbed_;
  std::unique_ptr<UmockdevCdcAcmDevice> device_;
};

TEST_F(SerialUmockdev, ListsTheCdcAcmPortWithItsUsbIdsAndStrings) {
  ASSERT_TRUE(device_->added());
  std::vector<SerialPortInfo> ports;
  ASSERT_EQ(linux_serial::list_serial_ports(&ports), IoStatus::kOk);
  const SerialPortInfo* acm = nullptr;
  for (const SerialPortInfo& p : ports) {
    if (p.path == "/dev/ttyACM0") acm = &p;
  }
  ASSERT_NE(acm, nullptr) << ports.size() << " ports listed, none is /dev/ttyACM0";
  EXPECT_EQ(acm->transport, SerialTransport::kUsb);
  EXPECT_EQ(acm->usb_vid, UmockdevCdcAcmDevice::kVendorId);
  EXPECT_EQ(acm->usb_pid, UmockdevCdcAcmDevice::kProductId);
  EXPECT_EQ(acm->usb_manufacturer, UmockdevCdcAcmDevice::kManufacturer);
  EXPECT_EQ(acm->usb_product, UmockdevCdcAcmDevice::kProduct);
  EXPECT_EQ(acm->usb_serial, UmockdevCdcAcmDevice::kSerial);
  EXPECT_NE(acm->description.find(UmockdevCdcAcmDevice::kProduct), std::string::npos)
      << acm->description;

  SerialPortInfo found;
  EXPECT_EQ(linux_serial::find_serial_port(emulated_port(), &found), IoStatus::kOk);
  EXPECT_EQ(found.path, "/dev/ttyACM0");
  EXPECT_EQ(linux_serial::find_serial_port(SerialPortMatch::by_usb(0x1209, 0x0002), &found),
            IoStatus::kNotFound);
  EXPECT_EQ(linux_serial::find_serial_port(
                SerialPortMatch::by_usb(UmockdevCdcAcmDevice::kVendorId,
                                        UmockdevCdcAcmDevice::kProductId, "another-serial"),
                &found),
            IoStatus::kNotFound);
}

TEST_F(SerialUmockdev, OpensAtOneMegabaud8N1WithoutFlowControlAndRaisesDtr) {
  SerialPort port(emulated_port());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  EXPECT_EQ(port.info().path, "/dev/ttyACM0");
  // The pty master reports the termios of its slave: what libserialport really set. (A pty
  // forces CS8 and clears PARENB whatever is asked: the guest test checks those on a UART.)
  EXPECT_EQ(output_baud(device_->device_fd()), 1000000u);
  termios t{};
  ASSERT_EQ(tcgetattr(device_->device_fd(), &t), 0) << errno;
  EXPECT_EQ(t.c_cflag & (CSTOPB | CRTSCTS), 0u);
  EXPECT_EQ(t.c_iflag & (IXON | IXOFF), 0u);
  EXPECT_EQ(t.c_lflag & (ICANON | ECHO), 0u);  // raw: bytes pass unchanged
  EXPECT_NE(device_->modem_bits() & TIOCM_DTR, 0);
  EXPECT_GE(device_->ioctl_count(TIOCMGET), 1u);
}

// Parity and data bits are checked on a real UART in serial_guest_test: a pty forces CS8 and no
// parity whatever is asked.
TEST_F(SerialUmockdev, ConfiguredBaudStopBitsAndFlowControlReachTheTty) {
  linux_serial::SerialConfig config;
  config.baud_rate = 115200;
  config.stop_bits = 2;
  config.flow_control = linux_serial::FlowControl::kRtsCts;
  SerialPort port(emulated_port(), config);
  ASSERT_EQ(port.open(), IoStatus::kOk);
  EXPECT_EQ(output_baud(device_->device_fd()), 115200u);
  termios t{};
  ASSERT_EQ(tcgetattr(device_->device_fd(), &t), 0) << errno;
  EXPECT_NE(t.c_cflag & CSTOPB, 0u);
  EXPECT_NE(t.c_cflag & CRTSCTS, 0u);
}

TEST_F(SerialUmockdev, BytesPassBothWays) {
  SerialPort port(emulated_port());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  const int device = device_->device_fd();

  const std::vector<uint8_t> to_device = pattern(3000);
  const IoResult w = port.write(to_device.data(), to_device.size(), kTimeoutMs);
  ASSERT_EQ(w.status, IoStatus::kOk) << to_string(w.status);
  EXPECT_EQ(w.bytes, to_device.size());
  EXPECT_EQ(port.drain(), IoStatus::kOk);
  EXPECT_EQ(read_device_side(device, to_device.size()), to_device);

  const std::vector<uint8_t> to_host = pattern(200);
  ASSERT_EQ(::write(device, to_host.data(), to_host.size()), static_cast<ssize_t>(to_host.size()));
  std::vector<uint8_t> got;
  while (got.size() < to_host.size()) {
    uint8_t buf[64];
    const IoResult r = port.read(buf, sizeof buf, kTimeoutMs);
    ASSERT_EQ(r.status, IoStatus::kOk) << to_string(r.status) << " after " << got.size();
    ASSERT_GE(r.bytes, 1u);
    ASSERT_LE(r.bytes, sizeof buf);
    got.insert(got.end(), buf, buf + r.bytes);
  }
  EXPECT_EQ(got, to_host);
}

TEST_F(SerialUmockdev, ReadTimesOutWhenNothingArrives) {
  SerialPort port(emulated_port());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  uint8_t buf[16];
  const auto start = std::chrono::steady_clock::now();
  const IoResult r = port.read(buf, sizeof buf, 100);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.status, IoStatus::kTimeout);
  EXPECT_EQ(r.bytes, 0u);
  EXPECT_GE(elapsed, std::chrono::milliseconds(95));
  EXPECT_LT(elapsed, std::chrono::milliseconds(1000));
  EXPECT_TRUE(port.is_open());  // a timeout is not a disconnect
  EXPECT_EQ(port.read(buf, sizeof buf, 0).status, IoStatus::kTimeout);
}

TEST_F(SerialUmockdev, FlushInputDiscardsWhatArrivedBefore) {
  SerialPort port(emulated_port());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  const uint8_t stale[4] = {1, 2, 3, 4};
  ASSERT_EQ(::write(device_->device_fd(), stale, sizeof stale), 4);
  usleep(20000);  // let the pty move the bytes to the slave's input queue
  EXPECT_EQ(port.flush_input(), IoStatus::kOk);
  uint8_t buf[8];
  EXPECT_EQ(port.read(buf, sizeof buf, 50).status, IoStatus::kTimeout);
}

TEST_F(SerialUmockdev, SecondOpenOfTheSamePortIsBusy) {
  SerialPort first(emulated_port());
  ASSERT_EQ(first.open(), IoStatus::kOk);
  SerialPort second(emulated_port());
  EXPECT_EQ(second.open(), IoStatus::kBusy);
  EXPECT_FALSE(second.is_open());
  first.close();
  EXPECT_EQ(second.open(), IoStatus::kOk);
}

TEST_F(SerialUmockdev, AbsentDeviceIsNotFound) {
  SerialPort by_ids(SerialPortMatch::by_usb(0x1209, 0x0002));
  EXPECT_EQ(by_ids.open(), IoStatus::kNotFound);
  SerialPort by_path(SerialPortMatch::by_path("/dev/ttyACM7"));
  EXPECT_EQ(by_path.open(), IoStatus::kNotFound);
  uint8_t buf[1];
  EXPECT_EQ(by_ids.read(buf, 1, 0).status, IoStatus::kDisconnected);  // never opened
}

TEST_F(SerialUmockdev, InvalidSettingIsRejectedBeforeTouchingTheDevice) {
  linux_serial::SerialConfig config;
  config.data_bits = 9;
  SerialPort port(emulated_port(), config);
  EXPECT_EQ(port.open(), IoStatus::kInvalidArgument);
  EXPECT_EQ(device_->ioctl_count(TIOCMGET), 0u);
}

TEST_F(SerialUmockdev, IoctlErrorInjectedDuringOpenIsReportedAndLeavesThePortClosed) {
  device_->fail_next_ioctl(TIOCMGET, EIO);
  SerialPort port(emulated_port());
  EXPECT_EQ(port.open(), IoStatus::kIoError);
  EXPECT_FALSE(port.is_open());
  EXPECT_EQ(port.open(), IoStatus::kOk);  // the port itself is fine
}

TEST_F(SerialUmockdev, ModemLinesComeFromTiocmget) {
  SerialPort port(emulated_port());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  linux_serial::ModemLines lines;
  ASSERT_EQ(port.modem_lines(&lines), IoStatus::kOk);
  EXPECT_FALSE(lines.dcd);
  int bits = device_->modem_bits() | TIOCM_CAR | TIOCM_DSR;  // the device raises DCD and DSR
  ASSERT_EQ(ioctl(port.native_handle(), TIOCMSET, &bits), 0);
  ASSERT_EQ(port.modem_lines(&lines), IoStatus::kOk);
  EXPECT_TRUE(lines.dcd);
  EXPECT_TRUE(lines.dsr);
  EXPECT_FALSE(lines.ri);
}

TEST_F(SerialUmockdev, EioInjectedIntoAnIoctlMeansDisconnectedAndReconnectReopens) {
  SerialPort port(emulated_port());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  // EIO is what every call on a hung-up cdc-acm tty returns.
  device_->fail_next_ioctl(TIOCMGET, EIO);
  linux_serial::ModemLines lines;
  EXPECT_EQ(port.modem_lines(&lines), IoStatus::kDisconnected);
  EXPECT_FALSE(port.is_open());
  uint8_t buf[1] = {0x55};
  EXPECT_EQ(port.write(buf, 1, 0).status, IoStatus::kDisconnected);
  ASSERT_EQ(port.reconnect(), IoStatus::kOk);
  ASSERT_EQ(port.write(buf, 1, kTimeoutMs).status, IoStatus::kOk);
  EXPECT_EQ(read_device_side(device_->device_fd(), 1), std::vector<uint8_t>{0x55});
}

TEST_F(SerialUmockdev, VanishedNodeIsDisconnectedAndReconnectFindsTheDeviceUnderItsNewName) {
  SerialPort port(emulated_port());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  device_->remove();  // unplugged: sysfs entries and /dev/ttyACM0 are gone
  uint8_t buf[8];
  EXPECT_EQ(port.read(buf, sizeof buf, 50).status, IoStatus::kDisconnected);
  EXPECT_FALSE(port.is_open());
  EXPECT_EQ(port.reconnect(), IoStatus::kNotFound);  // not back yet

  // Back on another port while the old node was still held: the kernel names it ttyACM1.
  device_ = std::make_unique<UmockdevCdcAcmDevice>(testbed_, "ttyACM1", 2);
  ASSERT_TRUE(device_->added());
  ASSERT_EQ(port.reconnect(), IoStatus::kOk);
  EXPECT_EQ(port.info().path, "/dev/ttyACM1");
  const uint8_t hello[3] = {'h', 'i', '!'};
  ASSERT_EQ(::write(device_->device_fd(), hello, sizeof hello), 3);
  std::vector<uint8_t> got;
  while (got.size() < sizeof hello) {
    const IoResult r = port.read(buf, sizeof buf, kTimeoutMs);
    ASSERT_EQ(r.status, IoStatus::kOk) << to_string(r.status);
    got.insert(got.end(), buf, buf + r.bytes);
  }
  EXPECT_EQ(got, std::vector<uint8_t>(hello, hello + 3));
}

}  // namespace
}  // namespace suitkf

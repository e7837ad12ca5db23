// SocketCanPort on a real vcan0, where the kernel has AF_CAN and the interface exists
// (`ip link add dev vcan0 type vcan && ip link set vcan0 up`). Skips, saying why, where it does
// not (this project's build machine has no AF_CAN: testing-without-hardware.md). The kernel
// guest test (can_guest_test) runs the full set on a real vcan0 every time.
#include <gtest/gtest.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "suitkf/linux/can/socket_can_port.hpp"

namespace suitkf {
namespace {

using hal::IoStatus;

// Empty when the test can run, otherwise why not.
std::string why_vcan0_is_unusable() {
  const int fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) {
    return std::string("no SocketCAN in this kernel: socket(PF_CAN) failed with ") +
           std::strerror(errno);
  }
  close(fd);
  if (if_nametoindex("vcan0") == 0) return "no vcan0 (ip link add dev vcan0 type vcan)";
  return {};
}

TEST(SocketCanVcan, FramesPassBetweenTwoPortsOnVcan0) {
  const std::string reason = why_vcan0_is_unusable();
  if (!reason.empty()) GTEST_SKIP() << reason;
  linux_can::KernelCanSocketFactory kernel;
  linux_can::SocketCanConfig config;
  config.interface = "vcan0";
  linux_can::SocketCanPort a(kernel, config);
  linux_can::SocketCanPort b(kernel, config);
  const IoStatus opened = a.open();
  if (opened == IoStatus::kDisconnected) GTEST_SKIP() << "vcan0 is down (ip link set vcan0 up)";
  ASSERT_EQ(opened, IoStatus::kOk);
  ASSERT_EQ(b.open(), IoStatus::kOk);
  hal::CanFrame out;
  out.id = 0x1234567;
  out.extended = true;
  out.dlc = 3;
  out.data[0] = 0xCA;
  out.data[1] = 0xFE;
  out.data[2] = 0x01;
  ASSERT_EQ(a.send(out, 500), IoStatus::kOk);
  hal::CanFrame in;
  hal::TimeUs at = 0;
  ASSERT_EQ(b.receive(&in, &at, 500), IoStatus::kOk);
  EXPECT_EQ(in.id, out.id);
  EXPECT_TRUE(in.extended);
  EXPECT_EQ(in.dlc, 3);
  EXPECT_EQ(in.data[1], 0xFE);
  EXPECT_EQ(a.receive(&in, &at, 20), IoStatus::kTimeout);  // no loopback to the sender
}

}  // namespace
}  // namespace suitkf

// suitkf::linux_can inside the QEMU kernel guest (tests/guest): real CAN_RAW sockets on a real
// vcan0 that nobody else uses. Not discovered by gtest: run_guest.sh runs the whole binary.
//
// What vcan can and cannot do: it loops every frame back to the other CAN_RAW sockets on the
// interface, with the kernel's real filters, 16-byte write rule, SO_TIMESTAMP, SO_RXQ_OVFL and
// ENETDOWN on `ip link set vcan0 down`. It has no controller: it never raises an error frame
// itself (no bus-off, no error counters, no missing-ACK error with nobody listening). Error
// frames are tested by writing one with CAN_ERR_FLAG through a raw socket, which vcan carries
// to the sockets whose CAN_RAW_ERR_FILTER selects its class, as a controller's would be.
#include <gtest/gtest.h>
#include <linux/can/error.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "gadget_env.hpp"
#include "suitkf/linux/can/socket_can_port.hpp"

namespace suitkf {
namespace {

using hal::CanFrame;
using hal::IoStatus;
using hal::TimeUs;
using linux_can::CanFilter;
using linux_can::KernelCanSocketFactory;
using linux_can::SocketCanConfig;
using linux_can::SocketCanPort;

constexpr uint32_t kTimeoutMs = 1000;

SocketCanConfig vcan() {
  SocketCanConfig c;
  c.interface = guest::kCanInterface;
  return c;
}

CanFrame frame(uint32_t id, bool extended, std::initializer_list<uint8_t> data) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.dlc = static_cast<uint8_t>(data.size());
  std::copy(data.begin(), data.end(), f.data);  // memcpy from an empty list would pass null
  return f;
}

TimeUs monotonic_us() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<TimeUs>(t.tv_sec) * 1000000 + static_cast<TimeUs>(t.tv_nsec) / 1000;
}

bool ip_link(const char* state) {
  const std::string cmd = std::string("ip link set ") + guest::kCanInterface + " " + state;
  return std::system(cmd.c_str()) == 0;
}

class SocketCanGuest : public ::testing::Test {
 protected:
  void TearDown() override { ip_link("up"); }  // whatever a test did, leave vcan0 up
  KernelCanSocketFactory kernel_;
};

TEST_F(SocketCanGuest, FramesPassBothWaysWithStandardAndExtendedIds) {
  SocketCanPort a(kernel_, vcan());
  SocketCanPort b(kernel_, vcan());
  ASSERT_EQ(a.open(), IoStatus::kOk) << std::strerror(a.last_open_errno());
  ASSERT_EQ(b.open(), IoStatus::kOk);

  const CanFrame standard = frame(0x123, false, {1, 2, 3, 4, 5, 6, 7, 8});
  const CanFrame extended = frame(0x1ABCDEF0, true, {0xEE});
  ASSERT_EQ(a.send(standard, kTimeoutMs), IoStatus::kOk);
  ASSERT_EQ(a.send(extended, kTimeoutMs), IoStatus::kOk);
  CanFrame got;
  TimeUs at = 0;
  ASSERT_EQ(b.receive(&got, &at, kTimeoutMs), IoStatus::kOk);
  EXPECT_EQ(got.id, 0x123u);
  EXPECT_FALSE(got.extended);
  EXPECT_EQ(got.dlc, 8);
  EXPECT_EQ(got.data[7], 8);
  const TimeUs now = monotonic_us();
  EXPECT_LE(at, now);
  EXPECT_GT(at + 1000000, now);  // stamped by the kernel within the last second
  ASSERT_EQ(b.receive(&got, &at, kTimeoutMs), IoStatus::kOk);
  EXPECT_EQ(got.id, 0x1ABCDEF0u);
  EXPECT_TRUE(got.extended);
  EXPECT_EQ(got.data[0], 0xEE);

  ASSERT_EQ(b.send(frame(0x7FF, false, {0x42}), kTimeoutMs), IoStatus::kOk);
  ASSERT_EQ(a.receive(&got, &at, kTimeoutMs), IoStatus::kOk);
  EXPECT_EQ(got.id, 0x7FFu);
  EXPECT_EQ(a.receive(&got, &at, 50), IoStatus::kTimeout);  // nothing of its own looped back
}

TEST_F(SocketCanGuest, KernelFiltersPassOnlyMatchingFrames) {
  SocketCanPort sender(kernel_, vcan());
  SocketCanConfig filtered = vcan();
  filtered.filters.push_back(CanFilter{0x100, 0x700, false});
  filtered.filters.push_back(CanFilter{0x18FF0000, 0x1FFF0000, true});
  SocketCanPort receiver(kernel_, filtered);
  ASSERT_EQ(sender.open(), IoStatus::kOk);
  ASSERT_EQ(receiver.open(), IoStatus::kOk);
  const CanFrame sent[] = {frame(0x100, false, {1}),     frame(0x200, false, {2}),
                           frame(0x100, true, {3}),      frame(0x18FF0001, true, {4}),
                           frame(0x18FE0001, true, {5}), frame(0x1FF, false, {6})};
  for (const CanFrame& f : sent) ASSERT_EQ(sender.send(f, kTimeoutMs), IoStatus::kOk);
  CanFrame got;
  TimeUs at = 0;
  for (uint8_t expected : {1, 4, 6}) {
    ASSERT_EQ(receiver.receive(&got, &at, kTimeoutMs), IoStatus::kOk);
    EXPECT_EQ(got.data[0], expected);
  }
  EXPECT_EQ(receiver.receive(&got, &at, 50), IoStatus::kTimeout);
}

TEST_F(SocketCanGuest, ErrorFrameReachesOnlySocketsWhoseErrorMaskSelectsIt) {
  SocketCanPort all_errors(kernel_, vcan());
  SocketCanConfig no_errors_config = vcan();
  no_errors_config.error_mask = 0;
  SocketCanPort no_errors(kernel_, no_errors_config);
  ASSERT_EQ(all_errors.open(), IoStatus::kOk);
  ASSERT_EQ(no_errors.open(), IoStatus::kOk);

  // What a controller would report on bus-off, written through a raw socket (see the top).
  can_frame err{};
  err.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  err.len = CAN_ERR_DLC;
  SocketCanPort writer(kernel_, vcan());
  ASSERT_EQ(writer.open(), IoStatus::kOk);
  ASSERT_EQ(write(writer.native_handle(), &err, sizeof err), static_cast<ssize_t>(sizeof err))
      << std::strerror(errno);

  CanFrame got;
  TimeUs at = 0;
  ASSERT_EQ(all_errors.receive(&got, &at, kTimeoutMs), IoStatus::kBusError);
  EXPECT_TRUE(got.error);
  EXPECT_EQ(got.id, static_cast<uint32_t>(CAN_ERR_BUSOFF));
  EXPECT_TRUE(all_errors.bus_off());
  EXPECT_EQ(no_errors.receive(&got, &at, 50), IoStatus::kTimeout);
  // The port itself refuses to send one: error frames come from controllers.
  CanFrame as_hal;
  as_hal.error = true;
  EXPECT_EQ(writer.send(as_hal, kTimeoutMs), IoStatus::kInvalidArgument);
}

TEST_F(SocketCanGuest, ShortWriteIsRejectedByTheKernel) {
  SocketCanPort port(kernel_, vcan());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  const uint8_t five[5] = {1, 2, 3, 4, 5};
  errno = 0;
  EXPECT_EQ(write(port.native_handle(), five, sizeof five), -1);
  EXPECT_EQ(errno, EINVAL);
}

CanFrame numbered(uint32_t i) {
  return frame(0x0AB, false,
               {static_cast<uint8_t>(i >> 24), static_cast<uint8_t>(i >> 16),
                static_cast<uint8_t>(i >> 8), static_cast<uint8_t>(i)});
}

uint32_t sequence_of(const CanFrame& f) {
  return (uint32_t{f.data[0]} << 24) | (uint32_t{f.data[1]} << 16) | (uint32_t{f.data[2]} << 8) |
         f.data[3];
}

// A node thread sends frames numbered 0..count-1 as fast as the kernel takes them, then, after
// a pause, one more (number `count`). The kernel reports drops (SO_RXQ_OVFL) only with a frame
// queued after them, as continuing bus traffic would bring: the last frame makes every loss
// visible.
void babble(KernelCanSocketFactory& kernel, uint32_t count, std::atomic<uint32_t>* sent) {
  SocketCanPort node(kernel, vcan());
  if (node.open() != IoStatus::kOk) return;
  for (uint32_t i = 0; i < count; ++i) {
    if (node.send(numbered(i), kTimeoutMs) != IoStatus::kOk) return;
    sent->store(i + 1);
  }
  guest::sleep_ms(250);
  if (node.send(numbered(count), kTimeoutMs) == IoStatus::kOk) sent->store(count + 1);
}

struct FloodResult {
  uint32_t received = 0;
  uint32_t overflow_reports = 0;
  uint32_t gaps = 0;  // frames missing between consecutive sequence numbers
  bool in_order = true;
};

// Reads until the bus has been quiet for a second, after `initial_delay_ms` of not reading.
FloodResult drain(SocketCanPort& port, int initial_delay_ms) {
  guest::sleep_ms(initial_delay_ms);
  FloodResult r;
  int64_t last = -1;
  for (;;) {
    CanFrame f;
    TimeUs at = 0;
    const IoStatus s = port.receive(&f, &at, 1000);
    if (s == IoStatus::kTimeout) break;
    if (s == IoStatus::kOverflow) {
      ++r.overflow_reports;
      continue;
    }
    if (s != IoStatus::kOk) break;
    const int64_t seq = sequence_of(f);
    if (seq <= last) r.in_order = false;
    if (seq > last + 1) r.gaps += static_cast<uint32_t>(seq - last - 1);
    last = seq;
    ++r.received;
  }
  return r;
}

constexpr uint32_t kFloodFrames = 5000;

TEST_F(SocketCanGuest, SlowReaderUnderABabblingNodeReportsOverflowWithTheCount) {
  SocketCanConfig small = vcan();
  small.receive_buffer_bytes = 4096;  // a few frames' worth of skbs: the queue must overflow
  SocketCanPort receiver(kernel_, small);
  ASSERT_EQ(receiver.open(), IoStatus::kOk);
  std::atomic<uint32_t> sent{0};
  std::thread node(babble, std::ref(kernel_), kFloodFrames, &sent);
  const FloodResult r = drain(receiver, 200);
  node.join();
  std::printf(
      "slow reader: %u sent, %u received, %llu dropped (SO_RXQ_OVFL), %u overflow "
      "reports, %u missing by sequence number\n",
      sent.load(), r.received, static_cast<unsigned long long>(receiver.dropped_frames()),
      r.overflow_reports, r.gaps);
  ASSERT_EQ(sent.load(), kFloodFrames + 1);
  EXPECT_TRUE(r.in_order);
  EXPECT_GE(r.overflow_reports, 1u);
  EXPECT_GT(receiver.dropped_frames(), 0u);
  // Every frame the socket lost is counted, and every frame is either received or counted.
  EXPECT_EQ(r.gaps, receiver.dropped_frames());
  EXPECT_EQ(r.received + receiver.dropped_frames(), kFloodFrames + 1);
}

TEST_F(SocketCanGuest, ReaderThatKeepsUpLosesNothingOrSaysHowMuch) {
  SocketCanPort receiver(kernel_, vcan());
  ASSERT_EQ(receiver.open(), IoStatus::kOk);
  std::atomic<uint32_t> sent{0};
  std::thread node(babble, std::ref(kernel_), kFloodFrames, &sent);
  const FloodResult r = drain(receiver, 0);
  node.join();
  std::printf("reading along: %u sent, %u received, %llu dropped, %u overflow reports\n",
              sent.load(), r.received, static_cast<unsigned long long>(receiver.dropped_frames()),
              r.overflow_reports);
  ASSERT_EQ(sent.load(), kFloodFrames + 1);
  EXPECT_TRUE(r.in_order);
  EXPECT_EQ(r.gaps, receiver.dropped_frames());
  EXPECT_EQ(r.overflow_reports > 0, receiver.dropped_frames() > 0);
  EXPECT_EQ(r.received + receiver.dropped_frames(), kFloodFrames + 1);
}

TEST_F(SocketCanGuest, InterfaceDownIsDisconnectedAndUpAgainReconnects) {
  SocketCanPort a(kernel_, vcan());
  SocketCanPort b(kernel_, vcan());
  ASSERT_EQ(a.open(), IoStatus::kOk);
  ASSERT_EQ(b.open(), IoStatus::kOk);

  ASSERT_TRUE(ip_link("down"));
  CanFrame got;
  TimeUs at = 0;
  EXPECT_EQ(b.receive(&got, &at, kTimeoutMs), IoStatus::kDisconnected);
  EXPECT_FALSE(b.is_open());
  EXPECT_EQ(a.send(frame(0x1, false, {1}), kTimeoutMs), IoStatus::kDisconnected);
  EXPECT_FALSE(a.is_open());
  EXPECT_EQ(a.reconnect(), IoStatus::kDisconnected);  // still down
  EXPECT_EQ(a.last_open_errno(), ENETDOWN);

  ASSERT_TRUE(ip_link("up"));
  ASSERT_EQ(a.reconnect(), IoStatus::kOk);
  ASSERT_EQ(b.reconnect(), IoStatus::kOk);
  ASSERT_EQ(a.send(frame(0x2, false, {2}), kTimeoutMs), IoStatus::kOk);
  ASSERT_EQ(b.receive(&got, &at, kTimeoutMs), IoStatus::kOk);
  EXPECT_EQ(got.id, 0x2u);
}

TEST_F(SocketCanGuest, MissingInterfaceIsNotFound) {
  SocketCanConfig config = vcan();
  config.interface = "vcan9";
  SocketCanPort port(kernel_, config);
  EXPECT_EQ(port.open(), IoStatus::kNotFound);
  EXPECT_EQ(port.last_open_errno(), ENODEV);
}

}  // namespace
}  // namespace suitkf

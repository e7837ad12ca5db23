// SocketCanPort against the CAN_RAW contract peer (can_raw_contract_peer.hpp): the port's own
// send, recvmsg, SO_TIMESTAMP and filter code runs unchanged; the peer stands in for the kernel
// and the bus because this machine's kernel has no AF_CAN.
#include <gtest/gtest.h>
#include <linux/can/error.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "can_raw_contract_peer.hpp"
#include "suitkf/linux/can/socket_can_port.hpp"

namespace suitkf {
namespace {

using hal::CanFrame;
using hal::IoStatus;
using hal::TimeUs;
using linux_can::CanFilter;
using linux_can::SocketCanConfig;
using linux_can::SocketCanPort;
using test::CanRawContractPeer;

constexpr uint32_t kTimeoutMs = 500;

SocketCanConfig config_for(const char* interface = "vcan0") {
  SocketCanConfig c;
  c.interface = interface;
  return c;
}

can_frame raw_frame(canid_t id, std::initializer_list<uint8_t> data) {
  can_frame f{};
  f.can_id = id;
  f.len = static_cast<uint8_t>(data.size());
  std::copy(data.begin(), data.end(), f.data);  // memcpy from an empty list would pass null
  return f;
}

TimeUs monotonic_us() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<TimeUs>(t.tv_sec) * 1000000 + static_cast<TimeUs>(t.tv_nsec) / 1000;
}

TEST(CanRawContractPeer, EveryFrameIsSentAsOneSixteenByteCanFrame) {
  CanRawContractPeer peer;
  SocketCanPort port(peer, config_for());
  ASSERT_EQ(port.open(), IoStatus::kOk);

  CanFrame standard;
  standard.id = 0x123;
  standard.dlc = 8;
  for (uint8_t i = 0; i < 8; ++i) standard.data[i] = static_cast<uint8_t>(0xA0 + i);
  CanFrame extended;
  extended.id = 0x18FF1234;
  extended.extended = true;
  extended.dlc = 2;
  extended.data[0] = 0x5A;
  extended.data[1] = 0xA5;
  CanFrame remote;
  remote.id = 0x7FF;
  remote.rtr = true;
  remote.dlc = 4;  // an RTR frame requests 4 bytes and carries none
  CanFrame empty;
  empty.id = 0;

  for (const CanFrame* f : {&standard, &extended, &remote, &empty}) {
    ASSERT_EQ(port.send(*f, kTimeoutMs), IoStatus::kOk);
  }
  can_frame got{};
  ASSERT_TRUE(peer.take_sent(&got, kTimeoutMs));
  EXPECT_EQ(got.can_id, 0x123u);
  EXPECT_EQ(got.len, 8);
  EXPECT_EQ(got.data[7], 0xA7);
  ASSERT_TRUE(peer.take_sent(&got, kTimeoutMs));
  EXPECT_EQ(got.can_id, 0x18FF1234u | CAN_EFF_FLAG);
  EXPECT_EQ(got.len, 2);
  EXPECT_EQ(got.data[1], 0xA5);
  ASSERT_TRUE(peer.take_sent(&got, kTimeoutMs));
  EXPECT_EQ(got.can_id, 0x7FFu | CAN_RTR_FLAG);
  EXPECT_EQ(got.len, 4);
  ASSERT_TRUE(peer.take_sent(&got, kTimeoutMs));
  EXPECT_EQ(got.can_id, 0u);
  EXPECT_EQ(got.len, 0);
  EXPECT_EQ(peer.violations(), 0u);
}

TEST(CanRawContractPeer, ShortWriteIsAViolationTheKernelWouldReject) {
  // The peer's own check, so that the zero-violation results above mean something.
  CanRawContractPeer peer;
  SocketCanPort port(peer, config_for());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  const uint8_t five[5] = {1, 2, 3, 4, 5};
  ASSERT_EQ(::write(port.native_handle(), five, sizeof five), 5);
  can_frame got{};
  EXPECT_FALSE(peer.take_sent(&got, kTimeoutMs));
  EXPECT_EQ(peer.violations(), 1u);
}

TEST(CanRawContractPeer, ReceivesStandardExtendedAndRemoteFrames) {
  CanRawContractPeer peer;
  SocketCanPort port(peer, config_for());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  ASSERT_TRUE(peer.deliver(raw_frame(0x321, {1, 2, 3})));
  ASSERT_TRUE(peer.deliver(raw_frame(0x1ABCDE01 | CAN_EFF_FLAG, {9, 8, 7, 6, 5, 4, 3, 2})));
  can_frame rtr = raw_frame(0x055 | CAN_RTR_FLAG, {});
  rtr.len = 1;
  ASSERT_TRUE(peer.deliver(rtr));

  CanFrame f;
  TimeUs at = 0;
  ASSERT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kOk);
  EXPECT_EQ(f.id, 0x321u);
  EXPECT_FALSE(f.extended);
  EXPECT_FALSE(f.rtr);
  EXPECT_FALSE(f.error);
  ASSERT_EQ(f.dlc, 3);
  EXPECT_EQ(f.data[2], 3);
  ASSERT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kOk);
  EXPECT_EQ(f.id, 0x1ABCDE01u);
  EXPECT_TRUE(f.extended);
  ASSERT_EQ(f.dlc, 8);
  EXPECT_EQ(f.data[7], 2);
  ASSERT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kOk);
  EXPECT_EQ(f.id, 0x055u);
  EXPECT_TRUE(f.rtr);
  EXPECT_EQ(f.dlc, 1);
}

TEST(CanRawContractPeer, AcceptanceFiltersPassOnlyMatchingIdsOfTheirFormat) {
  CanRawContractPeer peer;
  SocketCanConfig config = config_for();
  config.filters.push_back(CanFilter{0x100, 0x700, false});           // standard 0x100..0x1FF
  config.filters.push_back(CanFilter{0x18FF0000, 0x1FFF0000, true});  // extended 0x18FFxxxx
  SocketCanPort port(peer, config);
  ASSERT_EQ(port.open(), IoStatus::kOk);

  EXPECT_TRUE(peer.deliver(raw_frame(0x100, {1})));
  EXPECT_TRUE(peer.deliver(raw_frame(0x1FF, {2})));
  EXPECT_FALSE(peer.deliver(raw_frame(0x200, {3})));
  EXPECT_FALSE(peer.deliver(raw_frame(0x100 | CAN_EFF_FLAG, {4})));  // same bits, other format
  EXPECT_TRUE(peer.deliver(raw_frame(0x18FF00AA | CAN_EFF_FLAG, {5})));
  EXPECT_FALSE(peer.deliver(raw_frame(0x18FE00AA | CAN_EFF_FLAG, {6})));
  EXPECT_TRUE(peer.deliver(raw_frame(0x150 | CAN_RTR_FLAG, {})));  // RTR passes like data

  CanFrame f;
  TimeUs at = 0;
  for (uint32_t expected : {0x100u, 0x1FFu, 0x18FF00AAu, 0x150u}) {
    ASSERT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kOk);
    EXPECT_EQ(f.id, expected);
  }
  EXPECT_EQ(port.receive(&f, &at, 20), IoStatus::kTimeout);
}

TEST(CanRawContractPeer, ErrorFramesAreBusErrorsWithTheirClassAndBusOffIsTracked) {
  CanRawContractPeer peer;
  SocketCanPort port(peer, config_for());  // default: every error class
  ASSERT_EQ(port.open(), IoStatus::kOk);
  can_frame err = raw_frame(CAN_ERR_FLAG | CAN_ERR_CRTL | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0});
  err.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  ASSERT_TRUE(peer.deliver(err));
  ASSERT_TRUE(peer.deliver(raw_frame(CAN_ERR_FLAG | CAN_ERR_RESTARTED, {0, 0, 0, 0, 0, 0, 0, 0})));

  CanFrame f;
  TimeUs at = 0;
  ASSERT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kBusError);
  EXPECT_TRUE(f.error);
  EXPECT_EQ(f.id, static_cast<uint32_t>(CAN_ERR_CRTL | CAN_ERR_BUSOFF));
  EXPECT_EQ(f.data[1], CAN_ERR_CRTL_TX_PASSIVE);
  EXPECT_TRUE(port.bus_off());
  ASSERT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kBusError);
  EXPECT_EQ(f.id, static_cast<uint32_t>(CAN_ERR_RESTARTED));
  EXPECT_FALSE(port.bus_off());
}

TEST(CanRawContractPeer, ErrorMaskSelectsWhichErrorClassesArrive) {
  CanRawContractPeer peer;
  SocketCanConfig config = config_for();
  config.error_mask = CAN_ERR_BUSOFF;
  SocketCanPort port(peer, config);
  ASSERT_EQ(port.open(), IoStatus::kOk);
  EXPECT_FALSE(peer.deliver(raw_frame(CAN_ERR_FLAG | CAN_ERR_PROT, {0, 0, 0, 0, 0, 0, 0, 0})));
  EXPECT_TRUE(peer.deliver(raw_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0})));
  CanFrame f;
  TimeUs at = 0;
  ASSERT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kBusError);
  EXPECT_EQ(f.id, static_cast<uint32_t>(CAN_ERR_BUSOFF));

  SocketCanConfig none = config_for();
  none.error_mask = 0;
  SocketCanPort quiet(peer, none);
  ASSERT_EQ(quiet.open(), IoStatus::kOk);
  EXPECT_FALSE(peer.deliver(raw_frame(CAN_ERR_FLAG | CAN_ERR_BUSOFF, {0, 0, 0, 0, 0, 0, 0, 0})));
}

TEST(CanRawContractPeer, ArrivalTimeIsWhenTheFrameWasQueuedNotWhenItWasRead) {
  CanRawContractPeer peer;
  SocketCanPort port(peer, config_for());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  const TimeUs sent_at = monotonic_us();
  ASSERT_TRUE(peer.deliver(raw_frame(0x10, {1})));
  usleep(80000);  // the reader is 80 ms late
  CanFrame f;
  TimeUs at = 0;
  ASSERT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kOk);
  const TimeUs read_at = monotonic_us();
  EXPECT_GE(at + 2000, sent_at);  // SO_TIMESTAMP has microseconds; allow clock-read jitter
  EXPECT_LT(at, sent_at + 20000) << "arrival " << (read_at - at) << " us before the read";

  linux_can::SocketCanConfig late = config_for();
  late.timestamps = linux_can::TimestampSource::kReadTime;
  SocketCanPort reader(peer, late);
  ASSERT_EQ(reader.open(), IoStatus::kOk);
  const TimeUs sent2 = monotonic_us();
  ASSERT_TRUE(peer.deliver(raw_frame(0x11, {2})));
  usleep(80000);
  ASSERT_EQ(reader.receive(&f, &at, kTimeoutMs), IoStatus::kOk);
  EXPECT_GE(at, sent2 + 79000);  // read time: includes the reader's delay
}

TEST(CanRawContractPeer, ReceiveTimesOutWhenTheBusIsQuiet) {
  CanRawContractPeer peer;
  SocketCanPort port(peer, config_for());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  CanFrame f;
  TimeUs at = 0;
  const TimeUs start = monotonic_us();
  EXPECT_EQ(port.receive(&f, &at, 50), IoStatus::kTimeout);
  EXPECT_GE(monotonic_us() - start, 49000u);
  EXPECT_EQ(port.receive(&f, &at, 0), IoStatus::kTimeout);
  EXPECT_TRUE(port.is_open());
}

TEST(CanRawContractPeer, FramesCan20CannotCarryAreRejectedBeforeTheBus) {
  CanRawContractPeer peer;
  SocketCanPort port(peer, config_for());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  CanFrame too_long;
  too_long.dlc = 9;
  CanFrame wide_standard;
  wide_standard.id = 0x800;
  CanFrame wide_extended;
  wide_extended.id = 0x20000000;
  wide_extended.extended = true;
  CanFrame error;
  error.error = true;
  for (const CanFrame* f : {&too_long, &wide_standard, &wide_extended, &error}) {
    EXPECT_EQ(port.send(*f, kTimeoutMs), IoStatus::kInvalidArgument);
  }
  can_frame got{};
  EXPECT_FALSE(peer.take_sent(&got, 20));
  EXPECT_EQ(peer.violations(), 0u);
}

TEST(CanRawContractPeer, InterfaceDownIsDisconnectedAndReconnectWaitsUntilItIsUp) {
  CanRawContractPeer peer;
  SocketCanPort port(peer, config_for());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  peer.set_down();
  CanFrame f;
  TimeUs at = 0;
  EXPECT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kDisconnected);
  EXPECT_FALSE(port.is_open());
  EXPECT_EQ(port.send(f, kTimeoutMs), IoStatus::kDisconnected);
  EXPECT_EQ(port.reconnect(), IoStatus::kDisconnected);  // ENETDOWN: still down
  EXPECT_EQ(port.last_open_errno(), ENETDOWN);
  peer.set_up();
  ASSERT_EQ(port.reconnect(), IoStatus::kOk);
  EXPECT_EQ(peer.opens(), 2);
  ASSERT_TRUE(peer.deliver(raw_frame(0x42, {4, 2})));
  ASSERT_EQ(port.receive(&f, &at, kTimeoutMs), IoStatus::kOk);
  EXPECT_EQ(f.id, 0x42u);
}

TEST(CanRawContractPeer, SendAfterTheInterfaceWentDownIsDisconnected) {
  CanRawContractPeer peer;
  SocketCanPort port(peer, config_for());
  ASSERT_EQ(port.open(), IoStatus::kOk);
  peer.set_down();
  CanFrame f;
  f.id = 1;
  EXPECT_EQ(port.send(f, kTimeoutMs), IoStatus::kDisconnected);
  EXPECT_FALSE(port.is_open());
}

TEST(CanRawContractPeer, UnknownInterfaceIsNotFound) {
  CanRawContractPeer peer("vcan0");
  SocketCanPort port(peer, config_for("can7"));
  EXPECT_EQ(port.open(), IoStatus::kNotFound);
  EXPECT_EQ(port.last_open_errno(), ENODEV);
  CanFrame f;
  TimeUs at = 0;
  EXPECT_EQ(port.receive(&f, &at, 0), IoStatus::kDisconnected);
}

}  // namespace
}  // namespace suitkf

// The recvmsg() control messages SocketCanPort reads: SO_TIMESTAMP and the SO_RXQ_OVFL drop
// counter, in control buffers laid out with the CMSG macros exactly as the kernel writes them
// (the contract peer cannot produce SO_RXQ_OVFL; the guest test sees the real one).
#include "suitkf/linux/can/can_receive_metadata.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <cstring>

namespace suitkf {
namespace {

using linux_can::CanReceiveMetadata;
using linux_can::DropCounter;

struct Control {
  alignas(cmsghdr) char buf[CMSG_SPACE(sizeof(timeval)) + CMSG_SPACE(sizeof(uint32_t))] = {};
  msghdr msg{};
};

// Fills `c` with an SCM_TIMESTAMP and/or an SO_RXQ_OVFL message.
void build(Control* c, const timeval* stamp, const uint32_t* drops) {
  c->msg.msg_control = c->buf;
  c->msg.msg_controllen = sizeof c->buf;
  cmsghdr* h = CMSG_FIRSTHDR(&c->msg);
  size_t used = 0;
  if (stamp != nullptr) {
    h->cmsg_level = SOL_SOCKET;
    h->cmsg_type = SCM_TIMESTAMP;
    h->cmsg_len = CMSG_LEN(sizeof *stamp);
    std::memcpy(CMSG_DATA(h), stamp, sizeof *stamp);
    used += CMSG_SPACE(sizeof *stamp);
    h = CMSG_NXTHDR(&c->msg, h);
  }
  if (drops != nullptr) {
    h->cmsg_level = SOL_SOCKET;
    h->cmsg_type = SO_RXQ_OVFL;
    h->cmsg_len = CMSG_LEN(sizeof *drops);
    std::memcpy(CMSG_DATA(h), drops, sizeof *drops);
    used += CMSG_SPACE(sizeof *drops);
  }
  c->msg.msg_controllen = used;
}

TEST(CanReceiveMetadata, ReadsTheTimestampAndTheDropCounter) {
  Control c;
  const timeval stamp{1700000000, 123456};
  const uint32_t drops = 17;
  build(&c, &stamp, &drops);
  const CanReceiveMetadata m = linux_can::parse_can_receive_metadata(c.msg);
  ASSERT_TRUE(m.has_timestamp);
  EXPECT_EQ(m.timestamp_realtime_us, 1700000000LL * 1000000 + 123456);
  ASSERT_TRUE(m.has_drop_count);
  EXPECT_EQ(m.drop_count, 17u);
}

TEST(CanReceiveMetadata, NoControlMessagesMeansNeither) {
  Control c;
  build(&c, nullptr, nullptr);
  const CanReceiveMetadata m = linux_can::parse_can_receive_metadata(c.msg);
  EXPECT_FALSE(m.has_timestamp);
  EXPECT_FALSE(m.has_drop_count);
}

TEST(DropCounter, ReportsEachIncreaseOnceAndSurvivesTheWrap) {
  DropCounter counter;
  CanReceiveMetadata m;
  EXPECT_EQ(counter.update(m), 0u);  // no counter: nothing was dropped yet
  m.has_drop_count = true;
  m.drop_count = 5;
  EXPECT_EQ(counter.update(m), 5u);
  EXPECT_EQ(counter.update(m), 0u);  // later frames repeat the same total
  m.drop_count = 9;
  EXPECT_EQ(counter.update(m), 4u);
  m.drop_count = 0xFFFFFFFEu;
  EXPECT_EQ(counter.update(m), 0xFFFFFFFEu - 9u);
  m.drop_count = 3;  // wrapped: 5 more
  EXPECT_EQ(counter.update(m), 5u);
  counter.reset();
  m.drop_count = 2;  // a new socket counts from 0
  EXPECT_EQ(counter.update(m), 2u);
}

}  // namespace
}  // namespace suitkf

// The logger's loop across reconnections, against a controller on a real loopback TCP socket that
// drops the host and takes it back: the frames the device made while the host was away are
// counted as missed, and a device that restarts its numbering is not charged with a gap.
#include "suitkf/logger/suit_logger.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>

#include "suitkf/linux/tcp/tcp_listener.hpp"

namespace suitkf::logger {
namespace {

using hal::IoStatus;

void send_pose(linux_tcp::TcpStream& s, uint32_t sequence) {
  protocol::PoseFrame p;
  p.sequence = sequence;
  p.timestamp_us = sequence * 4167ull;
  p.segment_count = 23;
  uint8_t wire[protocol::kMaxWireFrameSize];
  const protocol::EncodeResult e = protocol::encode_payload(p, protocol::ByteSpan(wire));
  ASSERT_EQ(e.status, protocol::Status::kOk);
  ASSERT_EQ(s.write(wire, e.size, 1000).status, IoStatus::kOk);
}

// Serves one connection per entry of `sessions` (each the sequence numbers sent on it), then
// accepts one more, which shows the logger has finished reading the last, and stops it.
SuitResult log_sessions(const std::vector<std::vector<uint32_t>>& sessions) {
  linux_tcp::TcpListener listener;
  EXPECT_EQ(listener.listen("127.0.0.1", 0), IoStatus::kOk);
  std::string error;
  std::unique_ptr<Transport> transport =
      make_transport("tcp:127.0.0.1:" + std::to_string(listener.port()), &error);
  EXPECT_TRUE(transport) << error;
  std::atomic<bool> stop{false};
  std::thread device([&] {
    for (const std::vector<uint32_t>& sequences : sessions) {
      linux_tcp::TcpStream s;
      ASSERT_EQ(listener.accept(&s, 5000), IoStatus::kOk);
      for (uint32_t q : sequences) send_pose(s, q);
    }  // each stream closes here: the host sees a disconnect
    linux_tcp::TcpStream last;
    EXPECT_EQ(listener.accept(&last, 5000), IoStatus::kOk);
    stop = true;
  });
  LoggerConfig config;
  config.send_start = false;  // this controller does not answer commands
  SuitResult r = run_suit_logger(*transport, nullptr, 0, config, stop, {});
  device.join();
  return r;
}

TEST(SuitLogger, CountsTheFramesMadeWhileTheHostWasAway) {
  const SuitResult r = log_sessions({{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {15, 16, 17, 19}});
  EXPECT_EQ(r.total_poses, 14u);
  EXPECT_EQ(r.total_missed, 6u);  // 10..14 between the connections, 18 within the second
  EXPECT_GE(r.connections, 3);
}

TEST(SuitLogger, ARestartedNumberingIsNotAGap) {
  const SuitResult r = log_sessions({{100, 101, 102}, {0, 1, 2}});
  EXPECT_EQ(r.total_poses, 6u);
  EXPECT_EQ(r.total_missed, 0u);
}

}  // namespace
}  // namespace suitkf::logger

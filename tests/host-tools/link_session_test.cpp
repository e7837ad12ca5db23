// The host's link session against a controller on the other end of a real loopback TCP socket:
// every frame logged as received, sequence gaps counted, garbage survived, commands acknowledged.
#include "suitkf/logger/link_session.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <thread>

#include "suitkf/linux/tcp/tcp_listener.hpp"
#include "suitkf/log/log_reader.hpp"
#include "suitkf/log/pose_stream.hpp"

namespace suitkf::logger {
namespace {

using hal::IoStatus;

template <typename Payload>
void send_message(linux_tcp::TcpStream& s, const Payload& p) {
  uint8_t wire[protocol::kMaxWireFrameSize];
  const protocol::EncodeResult e = protocol::encode_payload(p, protocol::ByteSpan(wire));
  ASSERT_EQ(e.status, protocol::Status::kOk);
  ASSERT_EQ(s.write(wire, e.size, 1000).status, IoStatus::kOk);
}

protocol::PoseFrame pose(uint32_t sequence, int stale) {
  protocol::PoseFrame p;
  p.sequence = sequence;
  p.timestamp_us = sequence * 4167ull;
  p.segment_count = 23;
  for (int i = 0; i < stale; ++i) p.segments[i].status = protocol::SegmentStatus::kPredicted;
  return p;
}

TEST(LinkSession, LogsEveryFrameCountsGapsAndMatchesAcks) {
  linux_tcp::TcpListener listener;
  ASSERT_EQ(listener.listen("127.0.0.1", 0), IoStatus::kOk);
  linux_tcp::TcpStream host;
  ASSERT_EQ(host.connect("127.0.0.1", listener.port(), 1000), IoStatus::kOk);
  linux_tcp::TcpStream device;
  ASSERT_EQ(listener.accept(&device, 1000), IoStatus::kOk);

  const std::string path =
      ::testing::TempDir() + "/session_" + std::to_string(::getpid()) + ".skflog";
  std::remove(path.c_str());
  log::LogWriter writer;
  std::string error;
  ASSERT_TRUE(writer.open(path, log::WriterOptions{}, &error)) << error;
  LinkSession session(host, &writer, 0);

  // The controller: a hello, poses 0..9 without 4 and 5, line noise, then 10 with 3 stale.
  protocol::DeviceHello hello;
  hello.segment_count = 23;
  hello.frame_rate_hz = 240;
  send_message(device, hello);
  for (uint32_t s = 0; s < 10; ++s) {
    if (s != 4 && s != 5) send_message(device, pose(s, 0));
  }
  const uint8_t noise[] = {0x13, 0x37, 0x00, 0xFF, 0xEE, 0x00};
  ASSERT_EQ(device.write(noise, sizeof(noise), 100).status, IoStatus::kOk);
  send_message(device, pose(10, 3));
  while (session.stats().poses < 9) ASSERT_EQ(session.poll(1000), IoStatus::kOk);

  EXPECT_TRUE(session.stats().has_hello);
  EXPECT_EQ(session.stats().missed_poses, 2u);
  EXPECT_EQ(session.stats().bad_frames, 2u);
  EXPECT_EQ(session.stats().stale_segments, 3);
  EXPECT_EQ(session.last_pose().sequence, 10u);

  // A command goes out; the controller answers with the matching Ack.
  uint16_t token = 0;
  protocol::Command start;
  start.code = protocol::CommandCode::kStart;
  ASSERT_EQ(session.send(start, &token), IoStatus::kOk);
  std::thread controller([&] {
    uint8_t buf[64];
    size_t n = 0;
    while (n == 0 || buf[n - 1] != 0) {
      const hal::IoResult r = device.read(buf + n, sizeof(buf) - n, 1000);
      if (!r.ok()) return;
      n += r.bytes;
    }
    protocol::Message m;
    if (protocol::decode_cobs_frame(protocol::ConstByteSpan(buf, n - 1), m) !=
        protocol::Status::kOk)
      return;
    protocol::Ack ack;
    ack.token = m.command.token;
    ack.code = m.command.code;
    uint8_t wire[protocol::kMaxWireFrameSize];
    const protocol::EncodeResult e = protocol::encode_payload(ack, protocol::ByteSpan(wire));
    device.write(wire, e.size, 1000);
  });
  protocol::AckResult result = protocol::AckResult::kFailed;
  EXPECT_EQ(session.await_ack(token, 2000, &result), IoStatus::kOk);
  EXPECT_EQ(result, protocol::AckResult::kOk);
  controller.join();

  // The device goes away: the session says so.
  device.close();
  IoStatus s = IoStatus::kOk;
  for (int i = 0; i < 10 && s == IoStatus::kOk; ++i) s = session.poll(200);
  EXPECT_EQ(s, IoStatus::kDisconnected);

  ASSERT_TRUE(writer.close(&error)) << error;
  const log::ReadResult read = log::read_log(path);
  ASSERT_TRUE(read.ok()) << read.error;
  // hello + 9 poses + 2 noise frames + ack, all as received.
  EXPECT_EQ(read.records.size(), 13u);
  const log::PoseStream stream = log::decode_pose_stream(read.records, 0);
  EXPECT_EQ(stream.poses.size(), 9u);
  EXPECT_EQ(stream.missed_frames, 2u);
  EXPECT_EQ(stream.undecodable, 2u);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace suitkf::logger

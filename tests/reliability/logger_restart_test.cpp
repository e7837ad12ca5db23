// The logger killed (SIGKILL) mid-stream and started again, against the Linux board process
// (suitkf-linux-board fed the real recording's Xbus stream over TCP, its host link on TCP): the
// board keeps its rate and its frame numbering for the new host, and the two logs together
// account for every frame it produced, each one received or known missing by sequence number:
// the first log's gaps, the second's, and the outage between them.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "host_run/suit_stream.hpp"
#include "suitkf/linux/tcp/tcp_listener.hpp"
#include "suitkf/log/log_reader.hpp"
#include "suitkf/log/pose_stream.hpp"

namespace suitkf::reliability {
namespace {

constexpr int kFrames = 500;  // 5 s at the board's 100 Hz

std::string temp_dir() {
  std::string t = ::testing::TempDir() + "logger_restart_XXXXXX";
  return mkdtemp(&t[0]) != nullptr ? t : ::testing::TempDir();
}

uint16_t free_port() {
  linux_tcp::TcpListener probe;
  if (probe.listen("127.0.0.1", 0) != hal::IoStatus::kOk) return 0;
  return probe.port();
}

log::PoseStream read_stream(const std::string& path) {
  const log::ReadResult r = log::read_log(path);
  return r.ok() ? log::decode_pose_stream(r.records, 0) : log::PoseStream{};
}

// Waits (polling the file the logger appends to) until it holds `frames` pose frames.
bool wait_for_frames(const std::string& path, size_t frames, int timeout_ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (std::chrono::steady_clock::now() < end) {
    if (read_stream(path).poses.size() >= frames) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

TEST(LoggerRestart, TwoLogsAccountForEveryFrameAcrossAKilledLogger) {
  firmware_test::SuitStream stream;
  firmware_test::SuitStreamOptions options;
  options.first_row = 1000;
  options.frames = kFrames + 100;
  std::string error;
  ASSERT_TRUE(firmware_test::make_suit_stream(SUITKF_DATA_DIR "/suit/qmt_fullbody_16imu_100hz.csv",
                                              options, &stream, &error))
      << error;
  linux_tcp::TcpListener simulator;
  ASSERT_EQ(simulator.listen("127.0.0.1", 0), hal::IoStatus::kOk);
  std::thread feeder([&] {
    linux_tcp::TcpStream s;
    for (int i = 0; i < 100 && simulator.accept(&s, 100) != hal::IoStatus::kOk; ++i) {
    }
    if (!s.is_open()) return;
    s.write(stream.bytes.data(), stream.bytes.size(), 20000);
    uint8_t b[64];  // hold the stream open until the board has gone
    for (int i = 0; i < 200 && s.read(b, sizeof b, 100).status != hal::IoStatus::kDisconnected;) {
      ++i;
    }
  });

  const std::string dir = temp_dir();
  const std::string port = std::to_string(free_port());
  const std::string log1 = dir + "/first.slog", log2 = dir + "/second.slog";
  hil::ChildProcess board;
  ASSERT_TRUE(board.start(
      {SUITKF_LINUX_BOARD, "--sensors-tcp", "127.0.0.1:" + std::to_string(simulator.port()),
       "--host-tcp", port, "--frames", std::to_string(kFrames)},
      dir + "/board.out"));
  const std::vector<std::string> logger = {SUITKF_CLI,   "log", "--device", "tcp:127.0.0.1:" + port,
                                           "--duration", "15",  "--quiet",  "-o"};
  auto first = std::make_unique<hil::ChildProcess>();
  std::vector<std::string> argv = logger;
  argv.push_back(log1);
  ASSERT_TRUE(first->start(argv, dir + "/logger1.out"));
  ASSERT_TRUE(wait_for_frames(log1, 150, 10000)) << first->output() << board.output();
  first.reset();  // SIGKILL, mid-stream: no Stop, no goodbye
  // The outage: 300 ms without a logger, while the board streams into a closed connection.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  hil::ChildProcess second;
  argv = logger;
  argv.push_back(log2);
  ASSERT_TRUE(second.start(argv, dir + "/logger2.out"));
  const int board_status = board.wait(20000);
  second.terminate();  // the board has finished; the logger would wait for it to come back
  const int second_status = second.wait(10000);
  feeder.join();
  EXPECT_EQ(board_status, 0) << board.output();
  EXPECT_EQ(second_status, 0) << second.output() << "\nboard: " << board.output();

  const log::PoseStream a = read_stream(log1), b = read_stream(log2);
  ASSERT_FALSE(a.poses.empty());
  ASSERT_FALSE(b.poses.empty()) << second.output() << board.output();
  const uint32_t a_first = a.poses.front().pose.sequence, a_last = a.poses.back().pose.sequence;
  const uint32_t b_first = b.poses.front().pose.sequence, b_last = b.poses.back().pose.sequence;
  EXPECT_EQ(a_first, 0u);
  EXPECT_EQ(b_last, static_cast<uint32_t>(kFrames - 1));
  // The board went on numbering: the second log continues the first, it is no restart.
  ASSERT_GT(b_first, a_last);
  EXPECT_EQ(b.restarts, 0u);
  EXPECT_EQ(a.duplicate_frames + b.duplicate_frames, 0u);
  const uint64_t outage = b_first - a_last - 1;
  const uint64_t received = a.poses.size() + b.poses.size();
  const uint64_t missing = a.missed_frames + b.missed_frames + outage;
  std::printf(
      "first log: frames %u..%u, %zu received, %llu missed; outage: %llu frames; "
      "second log: frames %u..%u, %zu received, %llu missed; %llu + %llu = %d\n",
      a_first, a_last, a.poses.size(), static_cast<unsigned long long>(a.missed_frames),
      static_cast<unsigned long long>(outage), b_first, b_last, b.poses.size(),
      static_cast<unsigned long long>(b.missed_frames), static_cast<unsigned long long>(received),
      static_cast<unsigned long long>(missing), kFrames);
  EXPECT_EQ(received + missing, static_cast<uint64_t>(kFrames));
  // About 300 ms of frames (plus the new logger's start) went to nobody, and only those.
  EXPECT_GE(outage, 20u);
  EXPECT_LE(outage, 150u);
  EXPECT_EQ(a.missed_frames + b.missed_frames, 0u);
  // The board kept its rate: its diagnostics say 100 Hz, and it skipped no instant (a few at
  // most when the build machine starves it: tests/hil, docs/firmware.md).
  const std::string out = board.output();
  const size_t at = out.find(" overruns)");
  ASSERT_NE(at, std::string::npos) << out;
  const size_t open = out.rfind('(', at);
  const int overruns = std::atoi(out.c_str() + open + 1);
  std::printf("board: %d overruns\n", overruns);
  EXPECT_LE(overruns, 3) << out;
  EXPECT_TRUE(b.has_hello);
  ASSERT_FALSE(b.diagnostics.empty());
  EXPECT_NEAR(b.diagnostics.back().frame_rate_hz_x100 / 100.0, 100.0, 2.0);
}

}  // namespace
}  // namespace suitkf::reliability

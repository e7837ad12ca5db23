// The Linux board process end to end on loopback: suitkf-linux-board reads the real recording's
// Xbus stream (rows 1000.., as the MCU boards' QEMU tests get it) from a simulator socket and
// serves a TCP host link; `suitkf log` records it and `suitkf inspect` reads the log back. The
// log must hold exactly the frames the board was told to run, none missed, with a hello the host
// knows, and the poses must be those of the same device loop run in process over fakes on the
// same bytes (tests/firmware/host_run): the process changes the clock and the links, not the
// numbers.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>
#include <string>
#include <thread>

#include "child_process.hpp"
#include "host_run/host_loop_run.hpp"
#include "host_run/suit_stream.hpp"
#include "log_check.hpp"
#include "suitkf/linux/tcp/tcp_listener.hpp"

namespace suitkf::hil {
namespace {

constexpr int kFrames = 200;

std::string temp_dir() {
  std::string t = ::testing::TempDir() + "linux_board_tcp_XXXXXX";
  return mkdtemp(&t[0]) != nullptr ? t : ::testing::TempDir();
}

// A port nobody listens on now (the board binds it a moment later).
uint16_t free_port() {
  linux_tcp::TcpListener probe;
  if (probe.listen("127.0.0.1", 0) != hal::IoStatus::kOk) return 0;
  return probe.port();
}

TEST(LinuxBoardTcp, LogsTheRecordingWithNoFrameMissedAndTheHostLoopsPoses) {
  firmware_test::SuitStream stream;
  firmware_test::SuitStreamOptions options;
  options.first_row = 1000;
  options.frames = kFrames;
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
    s.write(stream.bytes.data(), stream.bytes.size(), 15000);
    uint8_t b[64];  // hold the stream open until the board has gone
    for (int i = 0; i < 150 && s.read(b, sizeof b, 100).status != hal::IoStatus::kDisconnected;) {
      ++i;
    }
  });

  const std::string dir = temp_dir();
  const std::string host_port = std::to_string(free_port());
  const std::string log = dir + "/board.slog";
  ChildProcess board, logger, inspect;
  ASSERT_TRUE(board.start(
      {SUITKF_LINUX_BOARD, "--sensors-tcp", "127.0.0.1:" + std::to_string(simulator.port()),
       "--host-tcp", host_port, "--frames", std::to_string(kFrames)},
      dir + "/board.out"));
  ASSERT_TRUE(logger.start({SUITKF_CLI, "log", "-o", log, "--device", "tcp:127.0.0.1:" + host_port,
                            "--duration", "6", "--quiet"},
                           dir + "/logger.out"));
  const int board_status = board.wait(20000);
  const int logger_status = logger.wait(20000);
  feeder.join();
  EXPECT_EQ(board_status, 0) << board.output();
  EXPECT_EQ(logger_status, 0) << logger.output();

  const LogVerdict v = check_log(log, kFrames);
  EXPECT_TRUE(v.ok()) << v.summary() << "\nboard: " << board.output()
                      << "\nlogger: " << logger.output();
  EXPECT_EQ(v.topology, "suit23");
  ASSERT_EQ(v.stream.poses.size(), static_cast<size_t>(kFrames)) << v.summary();

  ASSERT_TRUE(inspect.start({SUITKF_CLI, "inspect", log}, dir + "/inspect.out"));
  EXPECT_EQ(inspect.wait(10000), 0);
  EXPECT_NE(inspect.output().find("200 frames, 0 gaps (0 missed)"), std::string::npos)
      << inspect.output();

  const std::vector<protocol::PoseFrame> expected =
      firmware_test::run_host_loop<double>(stream.bytes, kFrames);
  ASSERT_EQ(expected.size(), static_cast<size_t>(kFrames));
  int differing = 0;
  for (int f = 0; f < kFrames; ++f) {
    const protocol::PoseFrame& got = v.stream.poses[f].pose;
    ASSERT_EQ(got.sequence, expected[f].sequence);
    ASSERT_EQ(got.segment_count, expected[f].segment_count);
    for (int s = 0; s < got.segment_count; ++s) {
      EXPECT_EQ(got.segments[s].status, expected[f].segments[s].status) << "frame " << f;
      for (int k = 0; k < 4; ++k) {
        const int d =
            got.segments[s].q_world_segment_q14[k] - expected[f].segments[s].q_world_segment_q14[k];
        differing += d != 0;
        EXPECT_LE(std::abs(d), 1) << "frame " << f << " segment " << s;
      }
    }
  }
  std::printf("board vs host loop: %d of %d Q14 values differ (by 1 LSB at most)\n", differing,
              kFrames * 23 * 4);
}

}  // namespace
}  // namespace suitkf::hil

// suitkf bench logging, short: two real suitkf-linux-board processes at 240 Hz, each fed a CMU
// clip through the simulated sensors over TCP, logged for 3 s by one `suitkf log`. Every frame
// the boards sent while the logger listened must be in the log (no gap, duplicate or restart, no
// corrupt record), the hellos must say 23 segments at 240 Hz, the device's own diagnostics about
// 240 Hz, and each suit's frame count must be rate x duration within the start and stop slack.
#include "suitkf/logbench/logging_bench.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <string>

namespace suitkf::logbench {
namespace {

TEST(LoggingBench, TwoSuitsAt240HzAreLoggedByOneLoggerWithNoFrameMissed) {
  char work[] = "/tmp/suitkf-logbench-test-XXXXXX";
  ASSERT_NE(::mkdtemp(work), nullptr);
  BenchOptions o;
  o.suits = 2;
  o.seconds = 3;
  o.rate_hz = 240;
  o.board_program = SUITKF_LINUX_BOARD;
  o.suitkf_program = SUITKF_CLI;
  o.clips = {SUITKF_DATA_DIR "/mocap/cmu/02_01.bvh", SUITKF_DATA_DIR "/mocap/cmu/07_01.bvh"};
  o.work_dir = work;
  BenchResult r;
  std::string error;
  ASSERT_TRUE(run_logging_bench(o, &r, &error)) << error;
  const std::string table = bench_table(o, r);
  std::printf("%s", table.c_str());
  EXPECT_TRUE(r.every_frame_logged) << table << r.logger_output;
  EXPECT_EQ(r.logger_exit, 0) << r.logger_output;
  EXPECT_EQ(r.corrupt_records, 0u);
  ASSERT_EQ(r.suits.size(), 2u);
  for (const SuitFigures& f : r.suits) {
    EXPECT_EQ(f.missed, 0u) << table;
    EXPECT_EQ(f.duplicates + f.restarts + f.undecodable, 0u) << table;
    EXPECT_EQ(f.received, f.sequence_span) << table;
    EXPECT_EQ(f.first_sequence, 0u) << "the log starts at the device's first frame after Start";
    EXPECT_EQ(f.hello_segments, 23);
    EXPECT_EQ(f.hello_rate_hz, 240);
    EXPECT_EQ(f.topology, "suit23");
    // The device's own measured rate: 240, less the instants a loaded machine makes it skip.
    EXPECT_NEAR(f.diagnostics_rate_hz, 240.0, 12.0) << table;
    EXPECT_GT(f.diagnostics, 0u);
    // The logger's 3 s include connecting and configuring (at most its 200 ms reconnect period
    // and one Ack round trip), and it stops within a poll (50 ms) after them; the frames the
    // board ran past the logger's Stop are the tail.
    EXPECT_GE(f.received, static_cast<uint64_t>(240 * (3.0 - 0.6))) << table;
    EXPECT_LE(f.received, static_cast<uint64_t>(240 * (3.0 + 0.1))) << table;
    EXPECT_LE(f.unlogged_tail, 24u) << "a Stop in flight costs at most 0.1 s: " << table;
    EXPECT_EQ(f.board_exit, 0);
    EXPECT_GT(f.board_cpu_s, 0.0);
  }
  EXPECT_GT(r.logger_cpu_s, 0.0);
  ::rmdir(work);
}

}  // namespace
}  // namespace suitkf::logbench

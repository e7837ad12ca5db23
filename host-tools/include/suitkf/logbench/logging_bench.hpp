// suitkf bench logging: several suits logged at once by one host. N real suitkf-linux-board
// processes (--rate R, --host-tcp on free ports), each fed its own simulated sensor bus
// (SuitFeedSource through a SensorFeed, paced at R), all logged by ONE `suitkf log` process with
// one --device tcp:... per suit, for the duration. Afterwards the log is read back (read_log,
// decode_pose_stream) and every suit's frames are accounted for: what the device sent (its own
// count at exit and the sequence numbers), what the log holds, the gaps, bad records; and the CPU
// each process used (wait4: user + system), as percent of one core.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::logbench {

struct BenchOptions {
  int suits = 8;
  double seconds = 60;
  double rate_hz = 240;
  std::string board_program;       // suitkf-linux-board
  std::string suitkf_program;      // the suitkf CLI (for `suitkf log`)
  std::vector<std::string> clips;  // CMU clips, suit i plays clips[i % size]
  std::string work_dir;            // the log and the processes' output go here
  bool keep_files = false;         // else the work directory's files are removed
  int priority = 0;                // > 0: the boards' loops run SCHED_FIFO at it
};

struct SuitFigures {
  std::string device;  // tcp:127.0.0.1:PORT
  std::string clip;
  // From the board's own exit line ("stopped after N frames (M overruns)").
  uint64_t device_frames = 0, overruns = 0;
  // From the log.
  uint64_t received = 0;
  uint32_t first_sequence = 0, last_sequence = 0;
  uint64_t sequence_span = 0;  // last - first + 1: what the device sent while the host listened
  uint64_t missed = 0;         // sequence gaps
  uint64_t duplicates = 0, restarts = 0, undecodable = 0;
  uint64_t unlogged_tail = 0;  // sent after the logger's last frame (its Stop was in flight)
  bool has_hello = false;
  int hello_segments = 0, hello_rate_hz = 0;
  std::string topology;            // the known suit of the hello's hash
  double diagnostics_rate_hz = 0;  // the device's own measured rate, its last report
  uint64_t diagnostics = 0;
  uint32_t dropped_samples = 0, stale_samples = 0, link_frames_dropped = 0;
  double board_cpu_s = 0, board_wall_s = 0;
  int board_exit = -1;
  uint64_t feed_frames = 0, feed_late_frames = 0;
  double feed_max_late_ms = 0;
};

struct BenchResult {
  std::vector<SuitFigures> suits;
  std::string log_path;
  double logger_wall_s = 0, logger_cpu_s = 0, logger_user_s = 0, logger_system_s = 0;
  int logger_exit = -1;
  std::string logger_output;
  double boards_cpu_s = 0;                   // all boards together
  double feeds_cpu_s = 0, feeds_wall_s = 0;  // this process's sensor feeds (the simulator)
  size_t log_records = 0, corrupt_records = 0, torn_tail_bytes = 0;
  uint64_t log_bytes = 0;
  double load_average_1min_before = 0, load_average_1min_after = 0;
  int cpus = 0;
  // Totals and the verdict.
  uint64_t received = 0, missed = 0;
  bool every_frame_logged = false;  // no gap, no duplicate, no restart, no bad record, hello ok
  std::vector<std::string> problems;
};

// false with *error when the run could not be set up (a clip, a program); a run that loses
// frames returns true with result->problems filled.
bool run_logging_bench(const BenchOptions& options, BenchResult* result, std::string* error);

std::string bench_table(const BenchOptions& options, const BenchResult& result);
std::string bench_json(const BenchOptions& options, const BenchResult& result);

}  // namespace suitkf::logbench

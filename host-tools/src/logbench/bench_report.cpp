// suitkf bench logging's table and JSON.
#include <cstdio>
#include <sstream>

#include "suitkf/json/json_string.hpp"
#include "suitkf/logbench/logging_bench.hpp"

namespace suitkf::logbench {
namespace {

double pct(double cpu_s, double wall_s) { return wall_s > 0 ? 100.0 * cpu_s / wall_s : 0.0; }

std::string basename(const std::string& path) { return path.substr(path.find_last_of('/') + 1); }

std::string quoted(const std::string& s) { return json::json_string(s); }

}  // namespace

std::string bench_table(const BenchOptions& o, const BenchResult& r) {
  std::ostringstream s;
  char line[512];
  std::snprintf(
      line, sizeof line,
      "suitkf bench logging: %d suits x 23 segments at %.0f Hz for %.0f s, one "
      "`suitkf log` (%d CPUs, load %.1f before, %.1f after; boards %s)\n",
      o.suits, o.rate_hz, o.seconds, r.cpus, r.load_average_1min_before, r.load_average_1min_after,
      o.priority > 0 ? ("SCHED_FIFO " + std::to_string(o.priority)).c_str() : "at normal priority");
  s << line;
  s << "suit  clip        hello       device sent  logged  missed  bad  tail  overruns  "
       "diag Hz  stale  board CPU\n";
  // device sent: the board's own count of frames after Start; tail: sent after the logger's
  // last frame (its Stop in flight); stale: segment-frames the board predicted because a sample
  // missed its collection window.
  for (size_t i = 0; i < r.suits.size(); ++i) {
    const SuitFigures& f = r.suits[i];
    std::snprintf(line, sizeof line,
                  "%4zu  %-10s  %2d seg %3d Hz  %11llu  %6llu  %6llu  %3llu  %4llu  %8llu  %7.2f  "
                  "%5u  %5.1f %%\n",
                  i, basename(f.clip).c_str(), f.hello_segments, f.hello_rate_hz,
                  static_cast<unsigned long long>(f.device_frames),
                  static_cast<unsigned long long>(f.received),
                  static_cast<unsigned long long>(f.missed),
                  static_cast<unsigned long long>(f.duplicates + f.restarts + f.undecodable),
                  static_cast<unsigned long long>(f.unlogged_tail),
                  static_cast<unsigned long long>(f.overruns), f.diagnostics_rate_hz,
                  f.stale_samples, pct(f.board_cpu_s, f.board_wall_s));
    s << line;
  }
  double board_wall = 0;
  for (const SuitFigures& f : r.suits)
    board_wall = f.board_wall_s > board_wall ? f.board_wall_s : board_wall;
  std::snprintf(
      line, sizeof line,
      "total: %llu frames logged, %llu missed (expected about %.0f per suit: rate x "
      "duration)\n"
      "log: %zu records, %zu corrupt, %zu torn bytes, %.1f MB\n"
      "host CPU, percent of one core: logger %.1f %% (user %.2f s + system %.2f s in "
      "%.1f s), boards %.1f %% together, sensor simulator %.1f %%\n",
      static_cast<unsigned long long>(r.received), static_cast<unsigned long long>(r.missed),
      o.rate_hz * o.seconds, r.log_records, r.corrupt_records, r.torn_tail_bytes, r.log_bytes / 1e6,
      pct(r.logger_cpu_s, r.logger_wall_s), r.logger_user_s, r.logger_system_s, r.logger_wall_s,
      pct(r.boards_cpu_s, board_wall), pct(r.feeds_cpu_s, r.feeds_wall_s));
  s << line;
  s << (r.every_frame_logged ? "every frame the suits sent while the logger listened is logged\n"
                             : "FAILED:\n");
  for (const std::string& p : r.problems) s << "  " << p << "\n";
  return s.str();
}

std::string bench_json(const BenchOptions& o, const BenchResult& r) {
  std::ostringstream s;
  double board_wall = 0;
  for (const SuitFigures& f : r.suits)
    board_wall = f.board_wall_s > board_wall ? f.board_wall_s : board_wall;
  s << "{\"suits\":" << o.suits << ",\"segments\":23,\"rate_hz\":" << o.rate_hz
    << ",\"seconds\":" << o.seconds << ",\"board_priority\":" << o.priority
    << ",\"cpus\":" << r.cpus << ",\"load_average_before\":" << r.load_average_1min_before
    << ",\"load_average_after\":" << r.load_average_1min_after
    << ",\"every_frame_logged\":" << (r.every_frame_logged ? "true" : "false")
    << ",\"frames_logged\":" << r.received << ",\"frames_missed\":" << r.missed
    << ",\"log\":{\"records\":" << r.log_records << ",\"corrupt\":" << r.corrupt_records
    << ",\"torn_tail_bytes\":" << r.torn_tail_bytes << ",\"bytes\":" << r.log_bytes << "}"
    << ",\"cpu\":{\"logger_percent\":" << pct(r.logger_cpu_s, r.logger_wall_s)
    << ",\"logger_user_s\":" << r.logger_user_s << ",\"logger_system_s\":" << r.logger_system_s
    << ",\"logger_wall_s\":" << r.logger_wall_s
    << ",\"boards_percent\":" << pct(r.boards_cpu_s, board_wall)
    << ",\"boards_cpu_s\":" << r.boards_cpu_s
    << ",\"simulator_percent\":" << pct(r.feeds_cpu_s, r.feeds_wall_s) << "}";
  s << ",\"per_suit\":[";
  for (size_t i = 0; i < r.suits.size(); ++i) {
    const SuitFigures& f = r.suits[i];
    s << (i ? "," : "") << "{\"device\":" << quoted(f.device) << ",\"clip\":" << quoted(f.clip)
      << ",\"hello_segments\":" << f.hello_segments << ",\"hello_rate_hz\":" << f.hello_rate_hz
      << ",\"topology\":" << quoted(f.topology) << ",\"device_frames\":" << f.device_frames
      << ",\"received\":" << f.received << ",\"first_sequence\":" << f.first_sequence
      << ",\"last_sequence\":" << f.last_sequence << ",\"missed\":" << f.missed
      << ",\"duplicates\":" << f.duplicates << ",\"restarts\":" << f.restarts
      << ",\"undecodable\":" << f.undecodable << ",\"unlogged_tail\":" << f.unlogged_tail
      << ",\"overruns\":" << f.overruns << ",\"diagnostics\":" << f.diagnostics
      << ",\"diagnostics_rate_hz\":" << f.diagnostics_rate_hz
      << ",\"dropped_samples\":" << f.dropped_samples << ",\"stale_samples\":" << f.stale_samples
      << ",\"link_frames_dropped\":" << f.link_frames_dropped
      << ",\"board_cpu_percent\":" << pct(f.board_cpu_s, f.board_wall_s)
      << ",\"board_exit\":" << f.board_exit << ",\"feed_frames\":" << f.feed_frames
      << ",\"feed_late_frames\":" << f.feed_late_frames
      << ",\"feed_max_late_ms\":" << f.feed_max_late_ms << "}";
  }
  s << "],\"problems\":[";
  for (size_t i = 0; i < r.problems.size(); ++i) s << (i ? "," : "") << quoted(r.problems[i]);
  s << "]}\n";
  return s.str();
}

}  // namespace suitkf::logbench

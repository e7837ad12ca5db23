#include "suitkf/logbench/logging_bench.hpp"

#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <thread>

#include "suitkf/log/known_topologies.hpp"
#include "suitkf/log/log_reader.hpp"
#include "suitkf/log/pose_stream.hpp"
#include "suitkf/logbench/suit_feed_source.hpp"
#include "suitkf/simrun/linux_board.hpp"
#include "suitkf/simrun/sensor_feed.hpp"
#include "suitkf/simrun/subprocess.hpp"

namespace suitkf::logbench {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double self_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

double load_average() {
  double one = 0;
  std::ifstream f("/proc/loadavg");
  f >> one;
  return one;
}

// One suit's processes: its sensor feed (in this process) and its board.
struct Suit {
  std::unique_ptr<simrun::SensorFeed> feed;
  simrun::Subprocess board;
  uint16_t host_port = 0;
  Clock::time_point board_started;
  double board_wall_s = 0;
  std::string output_path;
};

bool start_suit(const BenchOptions& o, const SuitFeedSource& source, Suit* s, std::string* error) {
  s->feed = std::make_unique<simrun::SensorFeed>();
  if (!s->feed->listen(error)) return false;
  simrun::FeedOptions feed_options;
  feed_options.rate_hz = o.rate_hz;
  s->feed->start(
      [&source](uint64_t k, std::vector<uint8_t>* out) {
        std::string ignored;  // an Xbus frame of unit quaternions always encodes
        return source.frame(k, out, &ignored);
      },
      feed_options);
  s->host_port = simrun::free_loopback_port();
  s->board_started = Clock::now();
  return s->board.start(simrun::linux_board_argv(o.board_program, s->feed->port(), s->host_port,
                                                 o.rate_hz, 0, o.priority),
                        s->output_path, error);
}

// Every board up: its sensor stream taken and its host port bound (it binds it right after).
// A board that exits at start (its port taken in the meantime) is started again on another.
bool start_suits(const BenchOptions& o, const std::vector<SuitFeedSource>& sources,
                 std::vector<Suit>* suits, std::string* error) {
  for (size_t i = 0; i < suits->size(); ++i) {
    Suit& s = (*suits)[i];
    s.output_path = o.work_dir + "/board-" + std::to_string(i) + ".txt";
    bool up = false;
    for (int attempt = 0; attempt < 3 && !up; ++attempt) {
      if (!start_suit(o, sources[i], &s, error)) return false;
      const Clock::time_point t0 = Clock::now();
      while (since(t0) < 10 && s.feed->frames_sent() == 0 && !s.board.wait(0)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      up = s.feed->frames_sent() > 0 && !s.board.wait(0);
      if (!up) {
        s.board.signal(SIGKILL);
        s.board.wait(2000);
        s.feed->stop();
      }
    }
    if (!up) {
      *error = "board " + std::to_string(i) + " did not come up: " + s.board.output();
      return false;
    }
  }
  return true;
}

void parse_board_exit(const std::string& output, SuitFigures* f) {
  const size_t at = output.find("stopped after ");
  unsigned long long frames = 0, overruns = 0;
  if (at != std::string::npos &&
      std::sscanf(output.c_str() + at, "stopped after %llu frames (%llu overruns)", &frames,
                  &overruns) == 2) {
    f->device_frames = frames;
    f->overruns = overruns;
  }
}

void account(const log::PoseStream& p, SuitFigures* f) {
  f->received = p.poses.size();
  f->missed = p.missed_frames;
  f->duplicates = p.duplicate_frames;
  f->restarts = p.restarts;
  f->undecodable = p.undecodable;
  if (!p.poses.empty()) {
    f->first_sequence = p.poses.front().pose.sequence;
    f->last_sequence = p.poses.back().pose.sequence;
    f->sequence_span = uint64_t(f->last_sequence) - f->first_sequence + 1;
    if (f->device_frames > f->last_sequence) {
      f->unlogged_tail = f->device_frames - f->last_sequence - 1;
    }
  }
  f->has_hello = p.has_hello;
  if (p.has_hello) {
    f->hello_segments = p.hello.segment_count;
    f->hello_rate_hz = p.hello.frame_rate_hz;
    const log::KnownTopology* t = log::find_topology(p.hello.topology_hash);
    f->topology = t != nullptr ? t->name : "";
  }
  f->diagnostics = p.diagnostics.size();
  if (!p.diagnostics.empty()) {
    const protocol::Diagnostics& d = p.diagnostics.back();
    f->diagnostics_rate_hz = d.frame_rate_hz_x100 / 100.0;
    f->dropped_samples = d.dropped_samples;
    f->stale_samples = d.stale_samples;
    f->link_frames_dropped = d.link_frames_dropped;
  }
}

void judge(const BenchOptions& o, BenchResult* r) {
  for (size_t i = 0; i < r->suits.size(); ++i) {
    const SuitFigures& f = r->suits[i];
    const std::string who = "suit " + std::to_string(i) + ": ";
    r->received += f.received;
    r->missed += f.missed;
    if (f.received == 0) r->problems.push_back(who + "no frame logged");
    if (f.missed > 0) r->problems.push_back(who + std::to_string(f.missed) + " frames missed");
    if (f.duplicates + f.restarts + f.undecodable > 0)
      r->problems.push_back(who + "duplicates, restarts or undecodable frames");
    if (f.received != f.sequence_span)
      r->problems.push_back(who + "the frames logged do not cover their sequence numbers");
    if (!f.has_hello || f.hello_segments != 23 || f.hello_rate_hz != int(o.rate_hz + 0.5) ||
        f.topology != "suit23") {
      r->problems.push_back(who + "no hello of the 23-segment suit at the requested rate");
    }
    if (f.board_exit != 0) r->problems.push_back(who + "the board did not exit cleanly");
  }
  if (r->corrupt_records > 0 || r->torn_tail_bytes > 0)
    r->problems.push_back("corrupt or torn records in the log");
  if (r->logger_exit != 0)
    r->problems.push_back("suitkf log exited with " + std::to_string(r->logger_exit));
  r->every_frame_logged = r->problems.empty();
}

}  // namespace

bool run_logging_bench(const BenchOptions& o, BenchResult* r, std::string* error) {
  if (o.suits < 1 || o.suits > 64 || !(o.seconds > 0) || o.clips.empty()) {
    *error = "need 1..64 suits, a duration and at least one clip";
    return false;
  }
  for (const std::string& p : {o.board_program, o.suitkf_program}) {
    if (p.empty() || ::access(p.c_str(), X_OK) != 0) {
      *error = "no program '" + p + "' (build suitkf and suitkf-linux-board)";
      return false;
    }
  }
  *r = BenchResult{};
  r->cpus = static_cast<int>(std::thread::hardware_concurrency());
  std::vector<SuitFeedSource> sources(o.suits);
  for (int i = 0; i < o.suits; ++i) {
    if (!sources[i].load(o.clips[i % o.clips.size()], o.rate_hz, uint64_t(i) + 1, error)) {
      return false;
    }
  }
  r->log_path = o.work_dir + "/suits.skflog";
  std::remove(r->log_path.c_str());
  r->load_average_1min_before = load_average();

  const double feeds_cpu0 = self_cpu_s();
  const Clock::time_point feeds_t0 = Clock::now();
  std::vector<Suit> suits(o.suits);
  if (!start_suits(o, sources, &suits, error)) return false;

  std::vector<std::string> argv = {o.suitkf_program, "log",        "-o",
                                   r->log_path,      "--duration", std::to_string(o.seconds),
                                   "--quiet"};
  for (const Suit& s : suits) {
    argv.push_back("--device");
    argv.push_back("tcp:127.0.0.1:" + std::to_string(s.host_port));
  }
  simrun::Subprocess logger;
  const std::string logger_out = o.work_dir + "/logger.txt";
  const Clock::time_point logger_t0 = Clock::now();
  if (!logger.start(argv, logger_out, error)) return false;
  if (!logger.wait(static_cast<int>(o.seconds * 1000) + 30000)) {
    logger.signal(SIGKILL);
    logger.wait(5000);
  }
  r->logger_wall_s = since(logger_t0);
  r->logger_exit = logger.exit_info().status;
  r->logger_user_s = logger.exit_info().user_s;
  r->logger_system_s = logger.exit_info().system_s;
  r->logger_cpu_s = logger.exit_info().cpu_s();
  r->logger_output = logger.output();

  for (Suit& s : suits) s.board.signal(SIGTERM);
  r->suits.resize(o.suits);
  for (int i = 0; i < o.suits; ++i) {
    Suit& s = suits[i];
    if (!s.board.wait(5000)) {
      s.board.signal(SIGKILL);
      s.board.wait(2000);
    }
    SuitFigures& f = r->suits[i];
    f.board_wall_s = since(s.board_started);
    f.board_exit = s.board.exit_info().status;
    f.board_cpu_s = s.board.exit_info().cpu_s();
    r->boards_cpu_s += f.board_cpu_s;
    f.device = "tcp:127.0.0.1:" + std::to_string(s.host_port);
    f.clip = o.clips[i % o.clips.size()];
    parse_board_exit(s.board.output(), &f);
  }
  for (int i = 0; i < o.suits; ++i) {
    suits[i].feed->stop();
    const simrun::FeedStats& st = suits[i].feed->stats();
    r->suits[i].feed_frames = st.frames;
    r->suits[i].feed_late_frames = st.late_frames;
    r->suits[i].feed_max_late_ms = st.max_late_ms;
  }
  r->feeds_cpu_s = self_cpu_s() - feeds_cpu0;
  r->feeds_wall_s = since(feeds_t0);
  r->load_average_1min_after = load_average();

  const log::ReadResult read = log::read_log(r->log_path);
  if (!read.ok()) {
    *error = r->log_path + ": " + read.error + "\n" + r->logger_output;
    return false;
  }
  r->log_records = read.report.records;
  r->corrupt_records = read.report.corrupt_records;
  r->torn_tail_bytes = read.report.torn_tail_bytes;
  std::ifstream size(r->log_path, std::ios::binary | std::ios::ate);
  r->log_bytes = static_cast<uint64_t>(size.tellg());
  for (int i = 0; i < o.suits; ++i) {
    account(log::decode_pose_stream(read.records, static_cast<uint8_t>(i)), &r->suits[i]);
  }
  judge(o, r);
  if (!o.keep_files) {
    for (const Suit& s : suits) ::unlink(s.output_path.c_str());
    ::unlink(logger_out.c_str());
    ::unlink(r->log_path.c_str());
  }
  return true;
}

}  // namespace suitkf::logbench

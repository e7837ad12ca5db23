// suitkf log: stream one or more controllers into a crash-safe log.
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "suitkf/log/log_writer.hpp"
#include "suitkf/logger/suit_logger.hpp"
#include "suitkf/logger/transport.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kLogUsage =
    "usage: suitkf log -o LOG [--device SPEC]... [options]\n"
    "  --device SPEC     tcp:HOST:PORT, usb[:VID:PID[:SERIAL]], hid[:...], acm[:...] or\n"
    "                    serial:PATH[@BAUD]; repeat it to\n"
    "                    log several suits into one file (default: the controllers found on\n"
    "                    USB, else tcp:127.0.0.1:7470, a simulated controller)\n"
    "  --duration S      stop after S seconds (default: at Ctrl-C)\n"
    "  --uncertainty U   set every segment's measurement uncertainty on the device\n"
    "  --weight W        set every segment's joint-constraint weight on the device\n"
    "  --no-start        do not send start/stop: only listen\n"
    "  --sync-ms N       fdatasync the log at least every N ms (default 1000; 0: every frame)\n"
    "  --quiet           no live status line (it is off anyway when stderr is not a terminal)\n"
    "A killed logger leaves a readable log: every complete record is recovered\n"
    "(suitkf inspect LOG), and sequence numbers show which frames the host missed.\n";

std::atomic<bool> g_stop{false};

void on_signal(int) { g_stop = true; }

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "suitkf log: %s\n", message.c_str());
  return code;
}

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

bool parse_float_option(Args& args, const char* name, std::optional<float>* out,
                        std::string* error) {
  std::optional<std::string> text;
  if (!args.take_value(name, &text, error)) return false;
  if (!text) return true;
  double v = 0;
  if (!Args::to_double(name, *text, &v, error)) return false;
  if (v < 0) {
    *error = std::string("option ") + name + " must be >= 0";
    return false;
  }
  *out = static_cast<float>(v);
  return true;
}

}  // namespace

int run_log(int argc, char** argv) {
  Args args(argc, argv);
  if (args.take_flag("--help")) {
    std::fputs(kLogUsage, stdout);
    return 0;
  }
  std::string error;
  std::optional<std::string> out, duration_text, sync_text;
  std::vector<std::string> devices;
  for (std::optional<std::string> d; args.take_value("--device", &d, &error) && d; d.reset()) {
    devices.push_back(*d);
  }
  logger::LoggerConfig config;
  config.send_start = !args.take_flag("--no-start");
  const bool quiet = args.take_flag("--quiet") || !isatty(STDERR_FILENO);
  if (!error.empty() || !args.take_value("-o", &out, &error) ||
      !args.take_value("--duration", &duration_text, &error) ||
      !args.take_value("--sync-ms", &sync_text, &error) ||
      !parse_float_option(args, "--uncertainty", &config.uncertainty, &error) ||
      !parse_float_option(args, "--weight", &config.constraint_weight, &error)) {
    return fail(error, 2);
  }
  std::vector<std::string> positional;
  if (!args.positionals(&positional, &error)) return fail(error, 2);
  if (!positional.empty()) return fail("unexpected argument '" + positional[0] + "'", 2);
  if (!out) return fail("need -o LOG", 2);
  double duration = 0, sync_ms = 1000;
  if (duration_text &&
      (!Args::to_double("--duration", *duration_text, &duration, &error) || duration <= 0)) {
    return fail(error.empty() ? "--duration must be > 0" : error, 2);
  }
  if (sync_text && (!Args::to_double("--sync-ms", *sync_text, &sync_ms, &error) || sync_ms < 0)) {
    return fail(error.empty() ? "--sync-ms must be >= 0" : error, 2);
  }
  if (devices.empty()) devices = logger::discover_controllers();
  if (devices.empty())
    devices.push_back("tcp:127.0.0.1:" + std::to_string(logger::kDefaultTcpPort));
  if (devices.size() > 256) return fail("at most 256 devices", 2);

  std::vector<std::unique_ptr<logger::Transport>> transports;
  for (const std::string& spec : devices) {
    transports.push_back(logger::make_transport(spec, &error));
    if (!transports.back()) return fail(error, 2);
  }
  log::LogWriter writer;
  log::WriterOptions options;
  options.sync_interval_ms = static_cast<uint32_t>(sync_ms);
  if (!writer.open(*out, options, &error)) return fail(error, 1);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  std::mutex status_mutex;
  std::vector<std::string> status(transports.size(), "waiting for the device");
  const logger::StatusCallback on_status = [&](uint8_t source, const logger::LinkSession& s) {
    if (quiet) return;
    const std::lock_guard<std::mutex> lock(status_mutex);
    status[source] = s.status_line();
    std::string line = transports.size() == 1 ? status[0] : "suit 0: " + status[0];
    if (transports.size() > 1) line += " (+" + std::to_string(transports.size() - 1) + " suits)";
    std::fprintf(stderr, "\r%-100s", line.c_str());
  };
  std::vector<logger::SuitResult> results(transports.size());
  std::vector<std::thread> threads;
  for (size_t i = 0; i < transports.size(); ++i) {
    threads.emplace_back([&, i] {
      results[i] = logger::run_suit_logger(*transports[i], &writer, static_cast<uint8_t>(i), config,
                                           g_stop, on_status);
    });
  }
  while (!g_stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (duration > 0 && elapsed >= duration) g_stop = true;
  }
  for (std::thread& t : threads) t.join();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = cpu_seconds() - cpu_start;
  if (!quiet) std::fprintf(stderr, "\n");
  if (!writer.close(&error)) return fail(error, 1);

  int code = 0;
  uint64_t poses = 0, missed = 0;
  for (size_t i = 0; i < results.size(); ++i) {
    const logger::SuitResult& r = results[i];
    poses += r.total_poses;
    missed += r.total_missed;
    std::printf("suit %zu %s: %llu frames, %llu missed, %llu bad, %d connection(s)\n", i,
                r.device.c_str(), static_cast<unsigned long long>(r.total_poses),
                static_cast<unsigned long long>(r.total_missed),
                static_cast<unsigned long long>(r.total_bad), r.connections);
    if (r.connections == 0) {
      std::fprintf(stderr,
                   "suitkf log: suit %zu: %s never answered (%s): is the controller on and "
                   "plugged in? (permissions: data/udev/99-suitkf.rules)\n",
                   i, r.device.c_str(), hal::to_string(r.last_open_status));
      code = 1;
    }
    if (!r.warning.empty())
      std::fprintf(stderr, "suitkf log: suit %zu: %s\n", i, r.warning.c_str());
    if (!r.error.empty()) {
      std::fprintf(stderr, "suitkf log: suit %zu: %s\n", i, r.error.c_str());
      code = 1;
    }
  }
  std::printf(
      "%s: %llu frames from %zu suit(s) in %.1f s, %llu missed; host CPU %.1f%% of one core\n",
      out->c_str(), static_cast<unsigned long long>(poses), results.size(), wall,
      static_cast<unsigned long long>(missed), wall > 0 ? 100.0 * cpu / wall : 0.0);
  return code;
}

}  // namespace suitkf::cli

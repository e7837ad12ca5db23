// suitkf-linux-board: the suit controller's firmware as a Linux process. The device loop of
// firmware/ runs unchanged, in double, on the suit of boards/common, with the CLOCK_MONOTONIC
// clock, the sensors and the host link the options choose (board_options.hpp). A new host
// session (another link speaks, a TCP client connects, or any host after a Stop) gets its hello;
// after a Stop the loop is configured afresh, while it runs its frame numbering goes on. SIGTERM or
// SIGINT stops it cleanly: the queued frames go out, the gadget is removed.
#include <pthread.h>
#include <sched.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

#include "suitkf/boards/board_loop_config.hpp"
#include "suitkf/boards/linux/board_host.hpp"
#include "suitkf/boards/linux/board_options.hpp"
#include "suitkf/boards/linux/board_sensors.hpp"
#include "suitkf/boards/linux/file_config_store.hpp"
#include "suitkf/boards/linux/linux_suit.hpp"
#include "suitkf/boards/linux/monotonic_clock.hpp"
#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/firmware/device_loop.hpp"

namespace {

using namespace suitkf;

constexpr uint16_t kLinuxBoardId = 100;  // boards/README.md: the MCU boards use 385, 386, 405
volatile std::sig_atomic_t g_stop = 0;

void on_signal(int) { g_stop = 1; }

int run(const linux_board::BoardOptions& options) {
  static linux_board::MonotonicClock clock;
  static const firmware::SuitConfig suit = linux_board::linux_suit();
  linux_board::BoardSensors sensors;
  linux_board::BoardHost host;
  std::string error;
  if (!sensors.open(options, suit, &clock, &error) || !host.open(options, &error)) {
    std::fprintf(stderr, "suitkf-linux-board: %s\n", error.c_str());
    return 1;
  }
  firmware::LoopPorts ports;
  ports.clock = &clock;
  ports.sensors = sensors.source();
  ports.link = &host.link();
  ports.losses = sensors.losses();
  static linux_board::FileConfigStore store(options.calibration_file);
  if (!options.calibration_file.empty()) ports.store = &store;
  firmware::LoopConfig config = boards::board_loop_config("linux", kLinuxBoardId);
  config.rate_hz = options.rate_hz;
  static firmware::DeviceLoop<double, boards::kSuitSegments> loop;  // large: not on the stack
  if (loop.configure(suit, config, ports) != Status::kOk) {
    std::fprintf(stderr, "suitkf-linux-board: the device loop rejected its configuration\n");
    return 1;
  }
  if (!options.calibration_file.empty()) {
    // A refused calibration leaves the suit uncalibrated: say why, and run.
    std::fprintf(stderr, "suitkf-linux-board: %s: %s\n", options.calibration_file.c_str(),
                 firmware::to_string(loop.stored_calibration()));
  }
  if (options.priority > 0) {
    // A suit controller's loop thread: real-time, so that other work on the board cannot make it
    // overrun a frame (the I/O threads stay at normal priority).
    sched_param sp{};
    sp.sched_priority = options.priority;
    const int r = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (r != 0) std::fprintf(stderr, "suitkf-linux-board: SCHED_FIFO: %s\n", std::strerror(r));
  }
  std::fprintf(stderr, "suitkf-linux-board: running at %.0f Hz\n", options.rate_hz);
  uint32_t sessions = 0;
  while (!g_stop) {
    if (host.link().poll()) {
      // The new host's hello. While the loop runs (the last host vanished without a Stop) the
      // filter and the frame numbering go on, so the new host counts the frames it missed; after
      // a Stop, a fresh filter.
      if (loop.state().running) {
        loop.resume_for_new_host();
      } else {
        loop.configure(suit, config, ports);
      }
      ++sessions;
      std::fprintf(stderr, "suitkf-linux-board: host session %u on %s\n", sessions,
                   host.link().active() != nullptr ? host.link().active()->name() : "?");
    }
    const bool streaming = loop.state().streaming;
    loop.run_frame();
    if (streaming && !loop.state().streaming) host.link().release();
    if (options.frames > 0 && loop.state().streaming && loop.sequence() >= options.frames) break;
    sensors.maintain(clock.now_us());
  }
  host.close(1000);
  const std::string links = host.summary();
  std::fprintf(stderr, "suitkf-linux-board: stopped after %u frames (%u overruns); %s%s%s\n",
               loop.sequence(), loop.overruns(), sensors.summary().c_str(),
               links.empty() ? "" : "; ", links.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  linux_board::BoardOptions options;
  std::string error;
  if (!linux_board::parse_board_options(argc - 1, argv + 1, &options, &error)) {
    std::fprintf(stderr, "suitkf-linux-board: %s\n%s", error.c_str(), linux_board::kBoardUsage);
    return 2;
  }
  if (options.help) {
    std::fputs(linux_board::kBoardUsage, stdout);
    return 0;
  }
  std::signal(SIGPIPE, SIG_IGN);
  struct sigaction sa {};
  sa.sa_handler = on_signal;  // no SA_RESTART: the frame's sleep ends at once
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  return run(options);
}

// The Linux board as a simulator board: suitkf-linux-board started on this host, its sensor bus
// a SensorFeed (--sensors-tcp) serving the simulated sensors' bytes at the loop rate, its host
// link a TCP port (--host-tcp) that this runner connects to, sends the host's bytes on, and reads
// the device's bytes from until the board has run its frames (--frames) and exits. The caller logs
// those bytes through its LinkSession, as for every other board.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/simrun/board_runner.hpp"

namespace suitkf::simrun {

// A loopback port that was free a moment ago (the board binds it: a race that start-up retries).
uint16_t free_loopback_port();

// suitkf-linux-board's command line for a simulator run; frames 0: until stopped; priority 0:
// the normal scheduler.
std::vector<std::string> linux_board_argv(const std::string& program, uint16_t sensors_port,
                                          uint16_t host_port, double rate_hz, uint32_t frames,
                                          int priority = 0);

BoardRun run_on_linux(const BoardInfo& board, const BoardRunOptions& options,
                      const std::vector<uint8_t>& sensor_bytes,
                      const std::vector<uint8_t>& host_bytes);

}  // namespace suitkf::simrun

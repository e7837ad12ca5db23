// Logs one suit until told to stop: connect (waiting for the device if it is not there yet),
// configure it, stream, and on a disconnect log the event, wait for the device to come back and
// configure it again. Several run side by side, one thread each, into one shared log.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>

#include "suitkf/log/log_writer.hpp"
#include "suitkf/logger/link_session.hpp"
#include "suitkf/logger/transport.hpp"

namespace suitkf::logger {

struct LoggerConfig {
  bool send_start = true;
  std::optional<float> uncertainty;  // sent to every segment after each (re)connection
  std::optional<float> constraint_weight;
  uint32_t ack_timeout_ms = 1000;
};

struct SuitResult {
  std::string device;
  SessionStats stats;  // of the last connection, plus the totals below
  uint64_t total_poses = 0;
  uint64_t total_missed = 0;
  uint64_t total_bad = 0;
  int connections = 0;
  hal::IoStatus last_open_status = hal::IoStatus::kOk;  // why the last (re)connect failed
  std::string warning;                                  // e.g. a command that was not acknowledged
  std::string error;  // why logging stopped early (log write failed); empty if it did not
};

using StatusCallback = std::function<void(uint8_t source, const LinkSession& session)>;

// Runs until `stop` becomes true. `log` may be null. `on_status` (may be empty) is called about
// four times a second from this thread.
SuitResult run_suit_logger(Transport& transport, log::LogWriter* log, uint8_t source,
                           const LoggerConfig& config, const std::atomic<bool>& stop,
                           const StatusCallback& on_status);

}  // namespace suitkf::logger

#include "suitkf/logger/suit_logger.hpp"

#include <chrono>
#include <thread>

namespace suitkf::logger {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kStatusPeriod = std::chrono::milliseconds(250);
constexpr auto kReconnectPeriod = std::chrono::milliseconds(200);

void log_event(log::LogWriter* log, uint8_t source, const std::string& text) {
  std::string ignored;  // an event that fails to log fails again on the next frame, loudly
  if (log != nullptr) log->append_event(source, log::unix_time_us(), text, &ignored);
}

// Sends one command and waits for its Ack; a missing or negative Ack becomes a warning.
void command(LinkSession& session, protocol::Command c, const LoggerConfig& config,
             SuitResult* result) {
  uint16_t token = 0;
  protocol::AckResult ack = protocol::AckResult::kFailed;
  const hal::IoStatus sent = session.send(c, &token);
  const hal::IoStatus got =
      sent == hal::IoStatus::kOk ? session.await_ack(token, config.ack_timeout_ms, &ack) : sent;
  if (got != hal::IoStatus::kOk || ack != protocol::AckResult::kOk) {
    result->warning =
        "command " + std::to_string(static_cast<int>(c.code)) +
        (got != hal::IoStatus::kOk ? std::string(" not acknowledged: ") + hal::to_string(got)
                                   : " refused by the device");
  }
}

void configure(LinkSession& session, const LoggerConfig& config, SuitResult* result) {
  protocol::Command c;
  c.segment = protocol::kAllSegments;
  if (config.uncertainty) {
    c.code = protocol::CommandCode::kSetUncertainty;
    c.value = *config.uncertainty;
    command(session, c, config, result);
  }
  if (config.constraint_weight) {
    c.code = protocol::CommandCode::kSetConstraintWeight;
    c.value = *config.constraint_weight;
    command(session, c, config, result);
  }
  if (config.send_start) {
    c.code = protocol::CommandCode::kStart;
    command(session, c, config, result);
  }
}

bool connect(Transport& t, bool first, const std::atomic<bool>& stop, hal::IoStatus* status) {
  while (!stop) {
    *status = first ? t.open() : t.reconnect();
    if (*status == hal::IoStatus::kOk) return true;
    std::this_thread::sleep_for(kReconnectPeriod);
  }
  return false;
}

}  // namespace

SuitResult run_suit_logger(Transport& transport, log::LogWriter* log, uint8_t source,
                           const LoggerConfig& config, const std::atomic<bool>& stop,
                           const StatusCallback& on_status) {
  SuitResult result;
  result.device = transport.describe();
  bool first = true;
  // The last pose of the previous connection: frames the device made while the host was away
  // (unplugged, or the logger restarted) are a gap between two connections' sequences.
  bool have_previous = false;
  uint32_t previous_sequence = 0;
  while (!stop && result.error.empty()) {
    if (!connect(transport, first, stop, &result.last_open_status)) break;
    first = false;
    ++result.connections;
    log_event(log, source, "connected " + result.device);
    LinkSession session(transport.port(), log, source);
    configure(session, config, &result);
    Clock::time_point next_status = Clock::now();
    hal::IoStatus s = hal::IoStatus::kOk;
    while (!stop && s == hal::IoStatus::kOk) {
      s = session.poll(50);
      if (on_status && Clock::now() >= next_status) {
        next_status += kStatusPeriod;
        on_status(source, session);
      }
    }
    result.stats = session.stats();
    result.total_poses += session.stats().poses;
    result.total_missed += session.stats().missed_poses;
    if (session.stats().poses > 0) {
      const uint32_t step = session.stats().first_sequence - previous_sequence;
      if (have_previous && step > 1 && step < 0x80000000u) result.total_missed += step - 1;
      have_previous = true;
      previous_sequence = session.last_pose().sequence;
    }
    result.total_bad += session.stats().bad_frames;
    if (!session.log_error().empty()) {
      result.error = session.log_error();
    } else if (s != hal::IoStatus::kOk) {
      log_event(log, source, std::string("disconnected: ") + hal::to_string(s));
    } else if (config.send_start) {
      protocol::Command c;
      c.code = protocol::CommandCode::kStop;
      uint16_t token = 0;
      session.send(c, &token);  // best effort: the device may already be gone
    }
  }
  return result;
}

}  // namespace suitkf::logger

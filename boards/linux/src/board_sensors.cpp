#include "suitkf/boards/linux/board_sensors.hpp"

#include <time.h>

#include <cstdio>

namespace suitkf::linux_board {
namespace {

void clock_sleep_ms(long ms) {
  timespec t{ms / 1000, (ms % 1000) * 1000000L};
  nanosleep(&t, nullptr);
}

}  // namespace

bool BoardSensors::open(const BoardOptions& options, const firmware::SuitConfig& suit,
                        const hal::Clock* clock, std::string* error) {
  if (options.sensors == SensorKind::kCan) {
    linux_can::SocketCanConfig config;
    config.interface = options.can_interface;
    config.clock = clock;
    // Only what the nodes send: error 0x081.., orientation 0x181.., heartbeat 0x701.. (and the
    // controller error frames); the mask keeps the top bits that tell the ranges apart.
    config.filters = {{sensors::suit_can::kErrorBase, 0x780, false},
                      {sensors::suit_can::kOrientationBase, 0x780, false},
                      {sensors::suit_can::kHeartbeatBase, 0x780, false}};
    can_port_ = std::make_unique<linux_can::SocketCanPort>(can_factory_, config);
    const hal::IoStatus s = can_port_->open();
    if (s != hal::IoStatus::kOk) {
      *error = "CAN interface " + options.can_interface + ": " + hal::to_string(s);
      return false;
    }
    can_source_ = std::make_unique<CanSyncSource>(can_port_.get(), clock, suit);
    return true;
  }
  hal::IoStatus s = hal::IoStatus::kNotFound;
  // The simulator may start just after the board: try for 5 s.
  for (int i = 0; i < 50 && s != hal::IoStatus::kOk; ++i) {
    s = xbus_stream_.connect(options.sensors_host, options.sensors_port, 100);
    if (s != hal::IoStatus::kOk) clock_sleep_ms(100);
  }
  if (s != hal::IoStatus::kOk) {
    *error = "sensor stream " + options.sensors_host + ":" + std::to_string(options.sensors_port) +
             ": " + hal::to_string(s);
    return false;
  }
  xbus_source_ =
      std::make_unique<firmware::XbusBusSource>(&xbus_stream_, clock, suit, options.rate_hz);
  return true;
}

hal::SensorSource* BoardSensors::source() {
  if (can_source_) return can_source_.get();
  return xbus_source_.get();
}

const firmware::SampleLossCounter* BoardSensors::losses() const {
  if (can_source_) return can_source_.get();
  return xbus_source_.get();
}

void BoardSensors::maintain(hal::TimeUs now_us) {
  if (now_us < next_retry_us_) return;
  if (can_source_ && can_source_->disconnected()) {
    next_retry_us_ = now_us + 1000000;
    if (can_port_->reconnect() == hal::IoStatus::kOk) can_source_->clear_disconnected();
  } else if (xbus_source_ && !xbus_stream_.is_open()) {
    next_retry_us_ = now_us + 1000000;
    xbus_stream_.reconnect(0);
  }
}

std::string BoardSensors::summary() const {
  char buf[320];
  if (can_source_) {
    const CanSourceCounters& c = can_source_->counters();
    std::snprintf(buf, sizeof buf,
                  "CAN: %u SYNC sent (%u failed), %u orientation frames, %u late, %u duplicate, "
                  "%u unknown node, %u bad, %u heartbeats, %u node errors, %u bus errors, "
                  "%u overflows, %u disconnects",
                  c.syncs_sent, c.sync_send_failures, c.orientations, c.late, c.duplicates,
                  c.unknown_nodes, c.bad_frames, c.heartbeats, c.node_errors, c.bus_errors,
                  c.overflows, c.disconnects);
  } else if (xbus_source_) {
    std::snprintf(buf, sizeof buf, "Xbus: %u bytes, %u samples lost",
                  xbus_source_->bytes_received(), xbus_source_->lost_samples());
  } else {
    return "no sensors";
  }
  return buf;
}

}  // namespace suitkf::linux_board

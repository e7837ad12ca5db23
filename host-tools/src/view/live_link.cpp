#include "suitkf/view/live_link.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "suitkf/log/known_topologies.hpp"
#include "suitkf/log/log_writer.hpp"
#include "suitkf/logger/link_session.hpp"
#include "suitkf/view/log_track.hpp"

namespace suitkf::view {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kStatusPeriod = std::chrono::milliseconds(250);
constexpr auto kReconnectPeriod = std::chrono::milliseconds(200);
constexpr uint32_t kPollMs = 5;  // short, so that each pose is seen about when it arrives

bool connect(logger::Transport& t, bool first, const std::atomic<bool>& stop) {
  while (!stop) {
    if ((first ? t.open() : t.reconnect()) == hal::IoStatus::kOk) return true;
    std::this_thread::sleep_for(kReconnectPeriod);
  }
  return false;
}

void send_command(logger::LinkSession& session, protocol::CommandCode code) {
  protocol::Command c;
  c.code = code;
  uint16_t token = 0;
  session.send(c, &token);  // the Ack is not waited for: poses keep flowing meanwhile
}

void copy_stats(const logger::SessionStats& s, LiveStatus* out) {
  out->rate_hz = s.rate_hz;
  out->latency_excess_ms = s.latency_excess_ms;
  out->poses = s.poses;
  out->missed = s.missed_poses;
  out->bad_frames = s.bad_frames;
  out->stale_segments = s.stale_segments;
}

Track live_track(const logger::Transport& transport, const log::KnownTopology& suit) {
  Track t;
  t.label = "live";
  t.source = transport.describe();
  t.summary = std::string("live from ") + transport.describe() + ", suit " + suit.name;
  t.skeleton = skeleton_of(suit);
  return t;
}

}  // namespace

std::string run_live_link(logger::Transport& transport, const LiveLinkOptions& options,
                          LiveFeed& feed, const std::atomic<bool>& stop) {
  LiveStatus status;
  status.device = transport.describe();
  feed.set_status(status);
  const log::KnownTopology* suit = nullptr;
  Skeleton skeleton;
  if (!options.suit_name.empty()) {
    suit = log::find_topology(options.suit_name.c_str());
    if (suit == nullptr) return "unknown suit '" + options.suit_name + "' (known: suit23, cmu31)";
    feed.set_track_info(live_track(transport, *suit));
    skeleton = skeleton_of(*suit);
  }
  bool first = true;
  while (!stop) {
    if (!connect(transport, first, stop)) break;
    first = false;
    logger::LinkSession session(transport.port(), nullptr, 0);
    status.connected = true;
    status.state = suit != nullptr ? "connected" : "connected, waiting for the device hello";
    feed.set_status(status);
    if (options.send_start) send_command(session, protocol::CommandCode::kStart);
    uint64_t seen = 0;
    bool have_first = false;
    uint64_t first_timestamp_us = 0;
    Clock::time_point next_status = Clock::now();
    hal::IoStatus s = hal::IoStatus::kOk;
    while (!stop && s == hal::IoStatus::kOk) {
      s = session.poll(kPollMs);
      const logger::SessionStats& stats = session.stats();
      if (suit == nullptr && stats.has_hello) {
        suit = log::find_topology(stats.hello.topology_hash);
        if (suit != nullptr) {
          feed.set_track_info(live_track(transport, *suit));
          skeleton = skeleton_of(*suit);
          status.state = "connected";
        } else {
          char text[128];
          std::snprintf(text, sizeof(text),
                        "the device's suit (topology hash %08x) is unknown: name it with --suit",
                        stats.hello.topology_hash);
          status.state = text;
        }
      }
      if (suit != nullptr && stats.poses > seen) {
        seen = stats.poses;
        const protocol::PoseFrame& pose = session.last_pose();
        if (!have_first || pose.timestamp_us < first_timestamp_us) {  // first, or a reboot
          first_timestamp_us = pose.timestamp_us;
          have_first = true;
        }
        feed.push(frame_from_pose(pose, log::unix_time_us(), skeleton, first_timestamp_us));
      }
      if (Clock::now() >= next_status) {
        next_status = Clock::now() + kStatusPeriod;
        copy_stats(stats, &status);
        feed.set_status(status);
      }
    }
    if (stop && s == hal::IoStatus::kOk && options.send_start) {
      send_command(session, protocol::CommandCode::kStop);
    }
    status.connected = false;
    status.state = s == hal::IoStatus::kOk ? "stopped"
                                           : std::string("disconnected: ") + hal::to_string(s) +
                                                 "; waiting for the device";
    feed.set_status(status);
  }
  return "";
}

}  // namespace suitkf::view

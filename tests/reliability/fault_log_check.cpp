// fault_log_check LOG RATE_HZ: what reliability_guest.sh requires of the log `suitkf log` wrote
// through the CAN faults and the USB unplug. Every sequence number from the first frame to the
// last is in the log or listed as missing (no restart, no duplicate), the logger reconnected by
// itself (a second "connected" event after a "disconnected" one, and the hello again), the frames
// missing are the ones the board says it could not send while unplugged (its diagnostics' link
// drops, at least one) and at most two in flight at the unplug, and the board's measured rate
// stayed within 10 % of RATE_HZ in every diagnostics report. Prints the figures; exit 0 pass, 1
// fail, 2 bad usage.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "suitkf/log/known_topologies.hpp"
#include "suitkf/log/log_reader.hpp"
#include "suitkf/log/pose_stream.hpp"

int main(int argc, char** argv) {
  using namespace suitkf;
  if (argc != 3) {
    std::fputs("usage: fault_log_check LOG RATE_HZ\n", stderr);
    return 2;
  }
  const double rate = std::atof(argv[2]);
  const log::ReadResult r = log::read_log(argv[1]);
  if (!r.ok()) {
    std::printf("fault_log_check: %s: %s\n", argv[1], r.error.c_str());
    return 1;
  }
  int connects = 0, disconnects = 0;
  for (const log::Record& rec : r.records) {
    if (rec.type != log::RecordType::kHostEvent) continue;
    const std::string text(rec.payload.begin(), rec.payload.end());
    std::printf("event: %s\n", text.c_str());
    connects += text.rfind("connected", 0) == 0;
    disconnects += text.rfind("disconnected", 0) == 0;
  }
  const log::PoseStream s = log::decode_pose_stream(r.records, 0);
  int failures = 0;
  auto check = [&](bool ok, const std::string& what) {
    if (!ok) {
      std::printf("FAIL: %s\n", what.c_str());
      ++failures;
    }
  };
  check(!s.poses.empty(), "no pose frames");
  if (s.poses.empty()) return 1;
  const uint32_t first = s.poses.front().pose.sequence, last = s.poses.back().pose.sequence;
  std::printf("frames %u..%u: %zu received, %llu missed in %zu gaps:", first, last, s.poses.size(),
              static_cast<unsigned long long>(s.missed_frames), s.gaps.size());
  for (const log::SequenceGap& g : s.gaps) std::printf(" %u+%u", g.first, g.count);
  std::printf("; %llu undecodable, %zu corrupt records\n",
              static_cast<unsigned long long>(s.undecodable), r.report.corrupt_records);
  check(s.poses.size() + s.missed_frames == uint64_t{last} - first + 1,
        "received + missed is not the span of sequence numbers");
  check(s.restarts == 0 && s.duplicate_frames == 0, "a restart or a duplicate: " + describe(s));
  check(r.report.corrupt_records == 0, "corrupt records");
  check(s.has_hello && log::find_topology(s.hello.topology_hash) != nullptr, "no known hello");
  check(connects >= 2 && disconnects >= 1, "the logger did not reconnect by itself");
  check(s.missed_frames >= 1, "the unplug lost no frame (was the device unplugged?)");
  double lo = 1e9, hi = 0;
  uint32_t link_drops = 0;
  for (const protocol::Diagnostics& d : s.diagnostics) {
    link_drops = std::max(link_drops, d.link_frames_dropped);
    const double hz = d.frame_rate_hz_x100 / 100.0;
    std::printf("diagnostics: %.2f Hz, dropped samples %u, stale %u, link drops %u\n", hz,
                d.dropped_samples, d.stale_samples, d.link_frames_dropped);
    lo = std::min(lo, hz);
    hi = std::max(hi, hz);
  }
  check(s.diagnostics.size() >= 3, "fewer than 3 diagnostics reports");
  // The frames missing are the ones the board could not send while it was unplugged (its own
  // count), plus at most the frames already written to the endpoint when the UDC was unbound:
  // write() took them, the unplug lost them, and the board cannot know (seen: 56 missed, 55
  // dropped, 1 run in 2 fresh-clone CI runs). They are in the log's gap all the same.
  constexpr uint64_t kInFlightAtUnplug = 2;
  check(s.missed_frames >= link_drops && s.missed_frames <= link_drops + kInFlightAtUnplug,
        "missed " + std::to_string(s.missed_frames) + " but the board dropped " +
            std::to_string(link_drops) + " (at most " + std::to_string(kInFlightAtUnplug) +
            " more can be in flight at the unplug)");
  check(lo >= 0.9 * rate && hi <= 1.1 * rate, "the board's rate left " + std::to_string(rate) +
                                                  " Hz +-10 %: " + std::to_string(lo) + ".." +
                                                  std::to_string(hi));
  std::printf("fault_log_check: %s\n", failures == 0 ? "PASS" : "FAIL");
  return failures == 0 ? 0 : 1;
}

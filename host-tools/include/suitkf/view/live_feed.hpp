// The live side of the view: the latest poses of a controller, shared between the link thread
// that receives them and the HTTP threads that hand them to the page. The page polls
// /api/live?after=N and gets every frame it has not seen that is still held (the last
// kLiveCapacity), with the link's figures.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>

#include "suitkf/view/track.hpp"

namespace suitkf::view {

inline constexpr size_t kLiveCapacity = 512;  // frames held: 2 s at 240 Hz

struct LiveStatus {
  std::string device;  // the transport, e.g. "tcp:127.0.0.1:7470"
  std::string state = "waiting for the device";
  bool connected = false;
  double rate_hz = 0;
  double latency_excess_ms = 0;  // SessionStats::latency_excess_ms: device -> host, above best
  uint64_t poses = 0;
  uint64_t missed = 0;
  uint64_t bad_frames = 0;
  int stale_segments = 0;
};

class LiveFeed {
 public:
  void set_track_info(const Track& info);  // label, source, skeleton (frames ignored)
  void set_status(const LiveStatus& status);
  void push(TrackFrame frame);

  // The skeleton body of /api/skeleton for the live track; false until the skeleton is known
  // (the device hello has not arrived).
  bool skeleton_json(std::string* out) const;
  // {"next": N, "frames": [frames with index >= after, at most max_frames, the newest],
  //  "status": {...}}. `next` is what to ask for next time.
  std::string frames_json(uint64_t after, size_t max_frames) const;

 private:
  mutable std::mutex mutex_;
  bool has_skeleton_ = false;
  Track info_;
  LiveStatus status_;
  std::deque<TrackFrame> frames_;
  uint64_t next_index_ = 0;  // index the next pushed frame gets
};

}  // namespace suitkf::view

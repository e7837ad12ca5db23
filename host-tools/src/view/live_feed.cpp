#include "suitkf/view/live_feed.hpp"

#include <cstdio>

#include "suitkf/view/view_json.hpp"

namespace suitkf::view {
namespace {

std::string status_json(const LiveStatus& s) {
  char numbers[256];
  std::snprintf(numbers, sizeof(numbers),
                ",\"rate_hz\":%.2f,\"latency_excess_ms\":%.3f,\"poses\":%llu,\"missed\":%llu,"
                "\"bad_frames\":%llu,\"stale_segments\":%d}",
                s.rate_hz, s.latency_excess_ms, static_cast<unsigned long long>(s.poses),
                static_cast<unsigned long long>(s.missed),
                static_cast<unsigned long long>(s.bad_frames), s.stale_segments);
  return "{\"device\":" + json_string(s.device) + ",\"state\":" + json_string(s.state) +
         ",\"connected\":" + (s.connected ? "true" : "false") + numbers;
}

}  // namespace

void LiveFeed::set_track_info(const Track& info) {
  const std::lock_guard<std::mutex> lock(mutex_);
  info_.label = info.label;
  info_.source = info.source;
  info_.summary = info.summary;
  info_.skeleton = info.skeleton;
  has_skeleton_ = !info.skeleton.joints.empty();
}

void LiveFeed::set_status(const LiveStatus& status) {
  const std::lock_guard<std::mutex> lock(mutex_);
  status_ = status;
}

void LiveFeed::push(TrackFrame frame) {
  const std::lock_guard<std::mutex> lock(mutex_);
  frames_.push_back(std::move(frame));
  ++next_index_;
  while (frames_.size() > kLiveCapacity) frames_.pop_front();
}

bool LiveFeed::skeleton_json(std::string* out) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!has_skeleton_) return false;
  *out = view::skeleton_json(info_);
  return true;
}

std::string LiveFeed::frames_json(uint64_t after, size_t max_frames) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const uint64_t oldest = next_index_ - frames_.size();
  uint64_t first = after < oldest ? oldest : after;
  if (next_index_ - first > max_frames && first < next_index_) first = next_index_ - max_frames;
  std::string out = "{\"next\":" + std::to_string(next_index_) + ",\"frames\":[";
  for (uint64_t i = first; i < next_index_; ++i) {
    if (i > first) out += ',';
    append_frame_json(frames_[static_cast<size_t>(i - oldest)], static_cast<size_t>(i), &out);
  }
  return out + "],\"status\":" + status_json(status_) + "}";
}

}  // namespace suitkf::view

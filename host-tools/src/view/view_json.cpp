#include "suitkf/view/view_json.hpp"

#include <algorithm>
#include <cstdio>

namespace suitkf::view {
namespace {

void append_number(double v, const char* format, std::string* out) {
  char buf[40];
  // Non-finite numbers are not JSON; a pose never holds one (quaternions are normalised), but a
  // malformed clip must not produce an unreadable body.
  if (!(v == v) || v > 1e300 || v < -1e300) v = 0;
  const int n = std::snprintf(buf, sizeof(buf), format, v);
  if (n > 0) out->append(buf, static_cast<size_t>(std::min(n, static_cast<int>(sizeof(buf)) - 1)));
}

}  // namespace

std::string skeleton_json(const Track& track) {
  std::string out = "{\"label\":" + json_string(track.label) +
                    ",\"source\":" + json_string(track.source) +
                    ",\"summary\":" + json_string(track.summary) +
                    ",\"skeleton\":" + json_string(track.skeleton.name) +
                    ",\"frames\":" + std::to_string(track.frames.size()) + ",\"duration_s\":";
  append_number(track.frames.empty() ? 0.0 : track.frames.back().time_s, "%.6f", &out);
  out += ",\"joints\":[";
  const bool ranges = track.skeleton.ranges.size() == track.skeleton.joints.size();
  for (size_t i = 0; i < track.skeleton.joints.size(); ++i) {
    const SkeletonJoint& j = track.skeleton.joints[i];
    if (i > 0) out += ',';
    out += "{\"name\":" + json_string(j.name) + ",\"parent\":" + std::to_string(j.parent) +
           ",\"offset_m\":[";
    for (int k = 0; k < 3; ++k) {
      if (k > 0) out += ',';
      append_number(j.offset_m[k], "%.6f", &out);
    }
    out += "],\"ranges\":";
    out += ranges ? "true}" : "false}";
  }
  return out + "]}";
}

void append_frame_json(const TrackFrame& f, size_t index, std::string* out) {
  *out += "{\"i\":" + std::to_string(index) + ",\"seq\":" + std::to_string(f.sequence) + ",\"t\":";
  append_number(f.time_s, "%.6f", out);
  *out += ",\"host_us\":" + std::to_string(f.host_time_us) + ",\"root\":[";
  for (int k = 0; k < 3; ++k) {
    if (k > 0) *out += ',';
    append_number(f.root_m[k], "%.4f", out);
  }
  *out += "],\"q\":[";
  for (size_t k = 0; k < f.q_world.size(); ++k) {
    if (k > 0) *out += ',';
    append_number(f.q_world[k], "%.6f", out);
  }
  *out += "],\"st\":[";
  for (size_t k = 0; k < f.status.size(); ++k) {
    if (k > 0) *out += ',';
    *out += std::to_string(f.status[k]);
  }
  *out += "],\"v\":[";
  for (size_t k = 0; k < f.violations.size(); ++k) {
    if (k > 0) *out += ',';
    *out += "[" + std::to_string(f.violations[k].joint) + ",";
    append_number(f.violations[k].excess_deg, "%.1f", out);
    *out += "]";
  }
  *out += "]}";
}

std::string frames_json(const Track& track, size_t from, size_t count) {
  const size_t total = track.frames.size();
  const size_t begin = std::min(from, total);
  const size_t end = begin + std::min(count, total - begin);
  std::string out = "{\"from\":" + std::to_string(begin) + ",\"total\":" + std::to_string(total) +
                    ",\"frames\":[";
  for (size_t i = begin; i < end; ++i) {
    if (i > begin) out += ',';
    append_frame_json(track.frames[i], i, &out);
  }
  return out + "]}";
}

}  // namespace suitkf::view

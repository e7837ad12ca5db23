#include "suitkf/view/log_track.hpp"

#include <cmath>

#include "suitkf/log/log_reader.hpp"
#include "suitkf/log/pose_stream.hpp"
#include "suitkf/view/joint_ranges.hpp"

namespace suitkf::view {

Skeleton skeleton_of(const log::KnownTopology& suit) {
  Skeleton s;
  s.name = suit.name;
  for (int i = 0; i < suit.count; ++i) {
    const Segment& seg = suit.segments[i];
    SkeletonJoint j;
    j.name = seg.name;
    j.parent = seg.parent;
    for (int k = 0; k < 3; ++k) j.offset_m[k] = seg.offset_m[k];
    s.joints.push_back(j);
  }
  s.ranges = known_joint_ranges(s.name, suit.count);
  return s;
}

TrackFrame frame_from_pose(const protocol::PoseFrame& pose, uint64_t host_time_us,
                           const Skeleton& skeleton, uint64_t first_timestamp_us) {
  TrackFrame f;
  f.sequence = pose.sequence;
  f.time_s = pose.timestamp_us >= first_timestamp_us
                 ? static_cast<double>(pose.timestamp_us - first_timestamp_us) * 1e-6
                 : 0.0;
  f.host_time_us = host_time_us;
  for (int k = 0; k < 3; ++k) f.root_m[k] = pose.root_position_mm[k] * 1e-3;
  const int n = static_cast<int>(skeleton.joints.size());
  f.q_world.assign(static_cast<size_t>(n) * 4, 0.0);
  f.status.assign(static_cast<size_t>(n), static_cast<uint8_t>(protocol::SegmentStatus::kNoSensor));
  for (int i = 0; i < n; ++i) {
    double q[4] = {1, 0, 0, 0};
    if (i < pose.segment_count) {
      const protocol::SegmentPose& s = pose.segments[i];
      double norm2 = 0;
      for (int k = 0; k < 4; ++k) {
        q[k] = protocol::from_q14(s.q_world_segment_q14[k]);
        norm2 += q[k] * q[k];
      }
      if (norm2 > 0.25) {
        for (double& c : q) c /= std::sqrt(norm2);
      } else {
        q[0] = 1, q[1] = q[2] = q[3] = 0;
      }
      f.status[i] = static_cast<uint8_t>(s.status);
    }
    for (int k = 0; k < 4; ++k) f.q_world[static_cast<size_t>(i) * 4 + k] = q[k];
  }
  f.violations = joint_violations(skeleton, f.q_world);
  return f;
}

bool track_from_log(const std::string& path, const LogTrackOptions& options, Track* out,
                    std::string* error) {
  const log::ReadResult read = log::read_log(path);
  if (!read.ok()) {
    *error = read.error;
    return false;
  }
  const log::PoseStream stream = log::decode_pose_stream(read.records, options.source);
  if (stream.poses.empty()) {
    *error = path + ": no pose frames from suit " + std::to_string(options.source);
    return false;
  }
  const log::KnownTopology* suit = nullptr;
  if (!options.suit_name.empty()) {
    suit = log::find_topology(options.suit_name.c_str());
    if (suit == nullptr) {
      *error = "unknown suit '" + options.suit_name + "' (known: suit23, cmu31)";
      return false;
    }
  } else if (stream.has_hello) {
    suit = log::find_topology(stream.hello.topology_hash);
    if (suit == nullptr) {
      *error = path +
               ": the device's suit (topology hash) is unknown to this host; name it with "
               "--suit";
      return false;
    }
  } else {
    *error = path + ": the log has no device hello: name the skeleton with --suit";
    return false;
  }
  out->source = path;
  out->summary = log::describe(stream);
  out->skeleton = skeleton_of(*suit);
  out->frames.clear();
  out->frames.reserve(stream.poses.size());
  // A restart (the device rebooted, its clock from zero again) continues the time axis from the
  // last frame before it, one nominal frame later.
  uint64_t base = stream.poses.front().pose.timestamp_us;
  uint64_t previous = base;
  double offset_s = 0;
  for (const log::TimedPose& t : stream.poses) {
    if (t.pose.timestamp_us < previous) {
      const double step =
          stream.has_hello && stream.hello.frame_rate_hz > 0 ? 1.0 / stream.hello.frame_rate_hz : 0;
      offset_s = out->frames.back().time_s + step;
      base = t.pose.timestamp_us;
    }
    previous = t.pose.timestamp_us;
    TrackFrame f = frame_from_pose(t.pose, t.host_time_us, out->skeleton, base);
    f.time_s += offset_s;
    out->frames.push_back(std::move(f));
  }
  return true;
}

}  // namespace suitkf::view

#include "suitkf/log/log_export.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "suitkf/bvh/bvh_pose.hpp"

namespace suitkf::log {
namespace {

constexpr double kCentimetresPerMetre = 100.0;

Eigen::Quaterniond world_rotation(const protocol::SegmentPose& s) {
  Eigen::Quaterniond q(
      protocol::from_q14(s.q_world_segment_q14[0]), protocol::from_q14(s.q_world_segment_q14[1]),
      protocol::from_q14(s.q_world_segment_q14[2]), protocol::from_q14(s.q_world_segment_q14[3]));
  return q.norm() > 0.5 ? q.normalized() : Eigen::Quaterniond::Identity();
}

}  // namespace

bvh::Clip suit_skeleton(const KnownTopology& suit) {
  using bvh::Channel;
  bvh::Clip clip;
  int channels = 0;
  for (int i = 0; i < suit.count; ++i) {
    const Segment& s = suit.segments[i];
    bvh::Joint j;
    j.name = s.name;
    j.parent = s.parent;
    j.offset = Eigen::Vector3d(s.offset_m[0], s.offset_m[1], s.offset_m[2]) * kCentimetresPerMetre;
    if (i == 0) {
      j.channels = {Channel::kXposition, Channel::kYposition, Channel::kZposition};
    }
    j.channels.insert(j.channels.end(),
                      {Channel::kZrotation, Channel::kXrotation, Channel::kYrotation});
    j.first_channel = channels;
    channels += static_cast<int>(j.channels.size());
    clip.joints.push_back(j);
  }
  // Leaves get an end site continuing their bone, so that tools draw the last bone.
  for (int i = 0; i < suit.count; ++i) {
    const bool leaf = std::none_of(suit.segments, suit.segments + suit.count,
                                   [i](const Segment& s) { return s.parent == i; });
    if (!leaf) continue;
    Eigen::Vector3d tip = clip.joints[i].offset * 0.5;
    if (tip.norm() < 1.0) tip = Eigen::Vector3d(0, 5, 0);
    clip.joints[i].end_sites.push_back(tip);
  }
  return clip;
}

namespace {

double frame_time(const PoseStream& stream, double requested) {
  if (requested > 0) return requested;
  if (stream.has_hello && stream.hello.frame_rate_hz > 0) return 1.0 / stream.hello.frame_rate_hz;
  // Median step of device time per sequence step: robust to gaps and jitter.
  std::vector<double> steps;
  for (size_t k = 1; k < stream.poses.size(); ++k) {
    const auto& a = stream.poses[k - 1].pose;
    const auto& b = stream.poses[k].pose;
    const uint32_t ds = b.sequence - a.sequence;
    if (ds > 0 && ds < 1000 && b.timestamp_us > a.timestamp_us) {
      steps.push_back((b.timestamp_us - a.timestamp_us) * 1e-6 / ds);
    }
  }
  if (steps.empty()) return 1.0 / 60.0;
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

void write_frame(bvh::Clip& clip, int frame, const protocol::PoseFrame& pose,
                 const KnownTopology& suit) {
  std::vector<Eigen::Quaterniond> world(suit.count, Eigen::Quaterniond::Identity());
  for (int i = 0; i < suit.count && i < pose.segment_count; ++i) {
    world[i] = world_rotation(pose.segments[i]);
  }
  for (int i = 0; i < suit.count; ++i) {
    const int p = suit.segments[i].parent;
    const Eigen::Quaterniond local = p < 0 ? world[i] : world[p].conjugate() * world[i];
    bvh::set_local_rotation(clip, frame, i, local);
  }
  const Eigen::Vector3d root(pose.root_position_mm[0], pose.root_position_mm[1],
                             pose.root_position_mm[2]);
  bvh::set_root_position(clip, frame, root * (kCentimetresPerMetre / 1000.0));
}

}  // namespace

BvhExport poses_to_bvh(const PoseStream& stream, const KnownTopology& suit, double frame_time_s) {
  BvhExport out;
  out.clip = suit_skeleton(suit);
  out.clip.frame_time_s = frame_time(stream, frame_time_s);
  // One BVH frame per device sequence number from the first to the last received; a restart
  // (sequence backwards) simply continues counting from where the previous run stopped.
  std::vector<const protocol::PoseFrame*> frames;
  for (size_t k = 0; k < stream.poses.size(); ++k) {
    const protocol::PoseFrame& p = stream.poses[k].pose;
    if (k > 0) {
      const uint32_t step = p.sequence - stream.poses[k - 1].pose.sequence;
      if (step > 1 && step < 0x80000000u) {
        for (uint32_t g = 1; g < step; ++g) frames.push_back(frames.back());
        out.filled_frames += static_cast<int>(step - 1);
      }
    }
    frames.push_back(&p);
  }
  out.clip.frame_count = static_cast<int>(frames.size());
  out.clip.values.assign(static_cast<size_t>(out.clip.frame_count) * out.clip.channel_count(), 0.0);
  for (int f = 0; f < out.clip.frame_count; ++f) {
    if (f > 0) {  // start from the previous frame's angles so that Euler angles stay unwrapped
      std::copy(out.clip.frame(f - 1), out.clip.frame(f - 1) + out.clip.channel_count(),
                out.clip.frame(f));
    }
    write_frame(out.clip, f, *frames[f], suit);
  }
  return out;
}

std::string poses_to_csv(const PoseStream& stream, const KnownTopology& suit) {
  std::string out = "sequence,device_time_us,host_time_us,root_x_m,root_y_m,root_z_m";
  for (int i = 0; i < suit.count; ++i) {
    const std::string n = suit.segments[i].name;
    out += "," + n + "_qw," + n + "_qx," + n + "_qy," + n + "_qz," + n + "_status";
  }
  out += "\n";
  char buf[96];
  for (const TimedPose& t : stream.poses) {
    const protocol::PoseFrame& p = t.pose;
    std::snprintf(buf, sizeof(buf), "%u,%llu,%llu,%.3f,%.3f,%.3f", p.sequence,
                  static_cast<unsigned long long>(p.timestamp_us),
                  static_cast<unsigned long long>(t.host_time_us), p.root_position_mm[0] / 1000.0,
                  p.root_position_mm[1] / 1000.0, p.root_position_mm[2] / 1000.0);
    out += buf;
    for (int i = 0; i < suit.count; ++i) {
      if (i >= p.segment_count) {
        out += ",,,,,";
        continue;
      }
      const Eigen::Quaterniond q = world_rotation(p.segments[i]);
      std::snprintf(buf, sizeof(buf), ",%.5f,%.5f,%.5f,%.5f,%u", q.w(), q.x(), q.y(), q.z(),
                    static_cast<unsigned>(p.segments[i].status));
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace suitkf::log

#include "suitkf/simrun/device_motion.hpp"

#include "suitkf/edit/clip_filter.hpp"
#include "suitkf/log/log_export.hpp"

namespace suitkf::simrun {

DeviceMotion device_motion(const log::PoseStream& stream, int frames,
                           const log::KnownTopology& suit) {
  DeviceMotion out;
  std::vector<const protocol::PoseFrame*> by_sequence(frames, nullptr);
  for (const log::TimedPose& p : stream.poses) {
    if (p.pose.sequence < static_cast<uint32_t>(frames)) by_sequence[p.pose.sequence] = &p.pose;
  }
  std::vector<Eigen::Quaterniond> last(suit.count, Eigen::Quaterniond::Identity());
  for (int k = 0; k < frames; ++k) {
    if (const protocol::PoseFrame* p = by_sequence[k]) {
      ++out.received;
      for (int s = 0; s < suit.count && s < p->segment_count; ++s) {
        const int16_t* q = p->segments[s].q_world_segment_q14;
        last[s] = Eigen::Quaterniond(protocol::from_q14(q[0]), protocol::from_q14(q[1]),
                                     protocol::from_q14(q[2]), protocol::from_q14(q[3]))
                      .normalized();
      }
    } else {
      ++out.held;
    }
    out.world.push_back(last);
  }
  return out;
}

OrientationSeq raw_motion(const SuitReadings& readings, const log::KnownTopology& suit,
                          const std::vector<bool>& silent) {
  OrientationSeq out;
  std::vector<Eigen::Quaterniond> last(suit.count, Eigen::Quaterniond::Identity());
  for (const std::vector<sim::SensorReading>& frame : readings.frames) {
    for (int s = 0; s < suit.count; ++s) {
      const Segment& seg = suit.segments[s];
      if (!seg.has_sensor || (s < static_cast<int>(silent.size()) && silent[s])) {
        last[s] = seg.parent < 0 ? Eigen::Quaterniond::Identity() : last[seg.parent];
      } else if (frame[s].present) {
        const float* m = seg.q_sensor_segment;
        last[s] =
            (frame[s].q_world_sensor * Eigen::Quaterniond(m[0], m[1], m[2], m[3])).normalized();
      }
    }
    out.push_back(last);
  }
  return out;
}

bvh::Clip motion_to_clip(const OrientationSeq& board, const ClipInput& input) {
  OrientationSeq per_clip_frame;
  for (int f = 0; f < input.clip.frame_count; ++f) {
    const double t = f < input.first_frame ? 0.0 : (f - input.first_frame) / input.clip_rate_hz;
    per_clip_frame.push_back(sample_at(board, input.board_rate_hz, t));
  }
  return sim::suit_to_clip(input.clip, input.map, per_clip_frame, {},
                           edit::ClipUnits{}.metres_per_unit);
}

bvh::Clip motion_to_suit_clip(const OrientationSeq& board, const log::KnownTopology& suit,
                              double rate_hz) {
  log::PoseStream stream;
  for (size_t k = 0; k < board.size(); ++k) {
    log::TimedPose t;
    t.pose.sequence = static_cast<uint32_t>(k);
    t.pose.timestamp_us = static_cast<uint64_t>(k * 1e6 / rate_hz);
    t.pose.segment_count = static_cast<uint8_t>(suit.count);
    for (int s = 0; s < suit.count; ++s) {
      const Eigen::Quaterniond& q = board[k][s];
      int16_t* d = t.pose.segments[s].q_world_segment_q14;
      d[0] = protocol::to_q14(static_cast<float>(q.w()));
      d[1] = protocol::to_q14(static_cast<float>(q.x()));
      d[2] = protocol::to_q14(static_cast<float>(q.y()));
      d[3] = protocol::to_q14(static_cast<float>(q.z()));
    }
    stream.poses.push_back(t);
  }
  return log::poses_to_bvh(stream, suit, 1.0 / rate_hz).clip;
}

}  // namespace suitkf::simrun

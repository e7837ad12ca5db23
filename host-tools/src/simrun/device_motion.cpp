#include "suitkf/simrun/device_motion.hpp"

#include "suitkf/edit/clip_filter.hpp"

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

OrientationSeq raw_motion(const SuitReadings& readings, const log::KnownTopology& suit) {
  OrientationSeq out;
  std::vector<Eigen::Quaterniond> last(suit.count, Eigen::Quaterniond::Identity());
  for (const std::vector<sim::SensorReading>& frame : readings.frames) {
    for (int s = 0; s < suit.count; ++s) {
      const Segment& seg = suit.segments[s];
      if (!seg.has_sensor) {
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

}  // namespace suitkf::simrun

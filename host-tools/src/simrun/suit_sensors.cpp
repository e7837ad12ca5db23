#include "suitkf/simrun/suit_sensors.hpp"

namespace suitkf::simrun {
namespace {

uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// The bone's direction in the segment's frame (towards its first child), the axis of a twist.
Eigen::Vector3d bone_axis(const log::KnownTopology& suit, int segment) {
  for (int c = 0; c < suit.count; ++c) {
    const Segment& s = suit.segments[c];
    const Eigen::Vector3d offset(s.offset_m[0], s.offset_m[1], s.offset_m[2]);
    if (s.parent == segment && offset.norm() > 1e-9) return offset.normalized();
  }
  return Eigen::Vector3d::UnitY();
}

}  // namespace

SuitReadings simulate_suit_sensors(const OrientationSeq& truth, double rate_hz,
                                   const SuitSensorModel& model, uint64_t seed) {
  const log::KnownTopology& suit = *model.suit;
  SuitReadings out;
  out.frames.assign(truth.size(), std::vector<sim::SensorReading>(suit.count));
  out.q_sensor_segment.assign(suit.count, Eigen::Quaterniond::Identity());
  for (int s = 0; s < suit.count; ++s) {
    if (!suit.segments[s].has_sensor) continue;
    sim::SensorSite site;
    site.segment = s;
    site.twist_axis_segment = bone_axis(suit, s);
    const sim::SensorStream stream = sim::simulate_sensors(
        truth, {site}, 1.0 / rate_hz, model.segment[s], splitmix64(seed ^ splitmix64(s + 1)));
    out.q_sensor_segment[s] = stream.q_sensor_segment[0];
    for (size_t f = 0; f < truth.size(); ++f) {
      const sim::SensorReading& r = stream.readings[f][0];
      out.frames[f][s] = r;
      out.dropped += (r.faults & sim::kFaultDropout) != 0;
      out.spikes += (r.faults & sim::kFaultSpike) != 0;
      out.twists += (r.faults & sim::kFaultTwist) != 0;
    }
  }
  return out;
}

}  // namespace suitkf::simrun

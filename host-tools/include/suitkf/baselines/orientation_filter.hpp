// One interface for every orientation filter the accuracy evaluation compares (issue 7): a whole
// sequence of noisy per-segment global orientations in, the filtered sequence out. A causal filter
// computes frame f from frames 0..f only (it could run live); an offline one sees the whole
// sequence. Host code: allocates, never throws; a malformed track is a Status.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/estimator/quaternion.hpp"
#include "suitkf/estimator/status.hpp"

namespace suitkf::baselines {

// frames x segments of q_world_segment, frame-major.
struct OrientationTrack {
  int segment_count = 0;
  double rate_hz = 0;
  std::vector<Quat<double>> q_world;
  std::vector<uint8_t> present;               // 1 where a sample arrived; empty: all did
  std::vector<Vec3<double>> root_position_m;  // per frame, or empty
  // The gyros, where the sensors have them: per sample as q_world, each segment's angular
  // velocity relative to the world in its own frame (rad/s), or empty. Only our filter uses it.
  std::vector<Vec3<double>> rate_rad_s;

  int frame_count() const {
    return segment_count > 0 ? static_cast<int>(q_world.size() / size_t(segment_count)) : 0;
  }
  size_t index(int frame, int segment) const { return size_t(frame) * segment_count + segment; }
  const Quat<double>& at(int frame, int segment) const { return q_world[index(frame, segment)]; }
  Quat<double>& at(int frame, int segment) { return q_world[index(frame, segment)]; }
  bool has(int frame, int segment) const {
    return present.empty() || present[index(frame, segment)] != 0;
  }
};

// kBadArgument unless the sizes agree, the rate is positive and every quaternion is finite.
Status check_track(const OrientationTrack& track);

// An output track shaped like `in`: every sample present, root positions copied.
OrientationTrack output_like(const OrientationTrack& in);

class OrientationFilter {
 public:
  virtual ~OrientationFilter() = default;
  virtual std::string name() const = 0;
  virtual bool causal() const = 0;
  virtual Status run(const OrientationTrack& in, OrientationTrack* out) const = 0;
};

// The input as it is: the ablation without any filter. A missing sample repeats the segment's
// last one (identity before the first).
class RawInput : public OrientationFilter {
 public:
  std::string name() const override { return "raw input"; }
  bool causal() const override { return true; }
  Status run(const OrientationTrack& in, OrientationTrack* out) const override;
};

}  // namespace suitkf::baselines

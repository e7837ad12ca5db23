// Turns the samples a SensorSource handed over for one sampling instant into the filter's input:
// a sample counts for the instant when its timestamp lies within half a period of it (sensors on
// one bus are sampled together, so their times agree to far less than that); an older one is a
// late sample of an earlier instant and is dropped, never fused twice. A sensed segment left
// without a sample is predicted by the filter and counted stale.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/estimator/skeleton_filter.hpp"
#include "suitkf/hal/sensor_sample.hpp"

namespace suitkf::firmware {

struct AlignmentCounts {
  uint32_t fused = 0;    // samples put into the frame
  uint32_t dropped = 0;  // unusable: late, duplicate, faulty, or for an unknown segment
  uint32_t stale = 0;    // sensed segments left without a sample this frame
};

// The newest raw sample of each segment (q_world_sensor), kept for the mounting calibration.
struct LatestSamples {
  float q_world_sensor[kMaxSegments][4] = {};
  uint32_t frame[kMaxSegments] = {};  // the loop frame it arrived in
  bool valid[kMaxSegments] = {};
};

template <class S, int N>
AlignmentCounts align_samples(const hal::SensorSample* samples, size_t count,
                              hal::TimeUs instant_us, hal::TimeUs period_us,
                              const BodyModel<N>& model, uint32_t frame, FrameInput<S, N>* input,
                              LatestSamples* latest) {
  AlignmentCounts c;
  bool filled[N] = {};
  for (int i = 0; i < model.count; ++i) input->sensors[i].flags = 0;
  const hal::TimeUs half = period_us / 2;
  for (size_t k = 0; k < count; ++k) {
    const hal::SensorSample& s = samples[k];
    const int seg = s.segment;
    const bool in_window =
        s.timestamp_us + half >= instant_us && s.timestamp_us < instant_us + half;
    if (seg >= model.count || !model.segments[seg].has_sensor ||
        s.status != hal::SampleStatus::kFresh || !in_window || filled[seg]) {
      ++c.dropped;
      continue;
    }
    filled[seg] = true;
    ++c.fused;
    SensorSample<S>& out = input->sensors[seg];
    out.q_world_sensor = Quat<S>(S(s.q_wxyz[0]), S(s.q_wxyz[1]), S(s.q_wxyz[2]), S(s.q_wxyz[3]));
    out.flags = kHasOrientation;
    if (s.has_rate) {
      out.rate_sensor_rad_s = Vec3<S>(S(s.rate_rad_s[0]), S(s.rate_rad_s[1]), S(s.rate_rad_s[2]));
      out.flags |= kHasRate;
    }
    for (int j = 0; j < 4; ++j) latest->q_world_sensor[seg][j] = s.q_wxyz[j];
    latest->frame[seg] = frame;
    latest->valid[seg] = true;
  }
  for (int i = 0; i < model.count; ++i) {
    if (model.segments[i].has_sensor && !filled[i]) ++c.stale;
  }
  return c;
}

}  // namespace suitkf::firmware

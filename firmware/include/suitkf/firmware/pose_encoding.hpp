// The filter's state of one frame as a suit-link pose frame: every segment's q_world_segment in
// Q14 (rounding moves it by at most 0.007 deg, suit_link.hpp) and whether it was fused this frame
// or predicted.
#pragma once

#include <cstdint>

#include "suitkf/estimator/skeleton_filter.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::firmware {

constexpr protocol::SegmentStatus segment_status(SampleStatus s) {
  switch (s) {
    case SampleStatus::kUpdated:
      return protocol::SegmentStatus::kFresh;
    case SampleStatus::kStale:
      return protocol::SegmentStatus::kPredicted;
    case SampleStatus::kRejectedNonFinite:
    case SampleStatus::kRejectedNotUnit:
    case SampleStatus::kRejectedOutlier:
      return protocol::SegmentStatus::kRejected;
    case SampleStatus::kNoSensor:
      return protocol::SegmentStatus::kNoSensor;
  }
  return protocol::SegmentStatus::kPredicted;
}

template <class S, int N>
void encode_pose(const SkeletonFilter<S, N>& filter, uint32_t sequence, hal::TimeUs instant_us,
                 protocol::PoseFrame* out) {
  out->sequence = sequence;
  out->timestamp_us = instant_us;
  out->flags = 0;  // no root position: this suit has no position sensor
  const int n = filter.count() < static_cast<int>(protocol::kMaxSegments)
                    ? filter.count()
                    : static_cast<int>(protocol::kMaxSegments);
  out->segment_count = static_cast<uint8_t>(n);
  for (int i = 0; i < n; ++i) {
    const Quat<S>& q = filter.q_world_segment(i);
    for (int k = 0; k < 4; ++k) {
      out->segments[i].q_world_segment_q14[k] = protocol::to_q14(static_cast<float>(q[k]));
    }
    out->segments[i].status = segment_status(filter.report(i).status);
  }
}

}  // namespace suitkf::firmware

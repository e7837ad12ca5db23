// Orientation sequences from one frame rate to another: each output frame is the slerp between
// the two input frames around its time (times clamped to the input's span).
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace suitkf::simrun {

// frames x items (segments, joints)
using OrientationSeq = std::vector<std::vector<Eigen::Quaterniond>>;

// The sequence at time t (seconds after its frame 0) for an input at `rate_hz`.
std::vector<Eigen::Quaterniond> sample_at(const OrientationSeq& in, double rate_hz, double t_s);

// `count` output frames at `to_hz` starting at the input's frame 0 (which is at time 0).
OrientationSeq resample(const OrientationSeq& in, double from_hz, double to_hz, int count);

// How many frames at `to_hz` fit in the span of `frames` input frames at `from_hz`.
int resampled_count(int frames, double from_hz, double to_hz);

}  // namespace suitkf::simrun

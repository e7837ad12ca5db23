// The figures of a run on a suit recording, which has no ground truth: raw sensors against the
// controller's output, in the suit's own segments, at the board's rate.
//   - jitter (RMS angular acceleration) of each recorded segment's rotation relative to its
//     nearest recorded ancestor (the root: world), the rotation its sensors measure;
//   - DOF violation at the suit's hinges and range violations, on every joint of the suit
//     (its constraints, topologies/suit23_joints.hpp), parent-relative.
// Error figures need a clip with its ground truth.
#pragma once

#include <string>
#include <vector>

#include "suitkf/log/known_topologies.hpp"
#include "suitkf/simrun/resample.hpp"

namespace suitkf::simrun {

struct RecordedSegmentJitter {
  std::string segment, relative_to;  // relative_to "" for world
  double raw_deg_s2 = 0, filtered_deg_s2 = 0;
};

struct RecordingFigures {
  int frames = 0;
  double rate_hz = 0;
  std::vector<RecordedSegmentJitter> segments;
  double raw_jitter_deg_s2 = 0, filtered_jitter_deg_s2 = 0;
  double raw_dof_violation_deg = 0, filtered_dof_violation_deg = 0;
  double raw_range_violation_pct = 0, filtered_range_violation_pct = 0;
};

// raw, filtered: board frames x suit segments, q_world_segment. False with *error when they do
// not match or are too short.
bool compute_recording_figures(const OrientationSeq& raw, const OrientationSeq& filtered,
                               const log::KnownTopology& suit, const std::vector<bool>& recorded,
                               double rate_hz, RecordingFigures* out, std::string* error);

}  // namespace suitkf::simrun

// The static part of a wearer's calibration from a recording: over rows in which the wearer
// stood still in a known pose (N: arms down, T: arms out), every sensor's mounting
//   q_sensor_segment = conj(mean q_world_sensor) (x) q_world_segment_reference,
// as the firmware computes it over the suit link (firmware/mounting_calibration.hpp): the mean is
// the chordal one (Markley et al. 2007, eq. 12), in the model's world (Y up) after the
// recording's own world has been turned onto it (io::model_from_recording_world). Host-side
// double; a take is refused per sensor, with the reason, when that sensor moved during the
// pose or delivered one constant sample throughout it (silent).
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "suitkf/io/suit_recording.hpp"

namespace suitkf::calibration {

struct PoseSettings {
  // The most a still wearer's sensor strays from its mean over the hold, RMS: standing sway
  // (about 1 deg of trunk tilt) plus a 2-deg sensor's noise, with room to spare.
  double max_spread_deg = 5.0;
  int min_rows = 10;  // fewer rows average too little noise away
};

struct SegmentMounting {
  int segment = -1, sensor = -1;
  Eigen::Quaterniond q_sensor_segment = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q_model_sensor_mean = Eigen::Quaterniond::Identity();  // over the hold
  double spread_deg = 0;  // RMS angle of the sensor's samples from their mean
  bool ok = false;
  std::string reason;  // when !ok
};

struct PoseCalibration {
  std::vector<SegmentMounting> mountings;  // one per sensed segment, in segment order
  std::string error;                       // a take refused as a whole (too few rows)
  bool ok() const;
};

// rows [first_row, end_row) of the recording; sensor_of_segment from io::resolve_sensor_map;
// reference[segment] the pose's q_world_segment (w x y z); q_model_recording the turn of the
// recording's world onto the model's.
PoseCalibration calibrate_pose(const io::SuitRecording& recording,
                               const std::vector<int>& sensor_of_segment,
                               const float (*reference)[4],
                               const Eigen::Quaterniond& q_model_recording, int first_row,
                               int end_row, const PoseSettings& settings = {});

// Where a recording that marks no pose has one to offer: the runs of rows in which every
// sensor of the map stayed within settings.max_spread_deg of its mean over each window of
// `window_rows` rows (stepped by a quarter window), merged; the largest spread of each run.
struct StillRun {
  int first_row = 0, end_row = 0;
  double largest_spread_deg = 0;
};
std::vector<StillRun> find_still_runs(const io::SuitRecording& recording,
                                      const std::vector<int>& sensor_of_segment, int window_rows,
                                      const PoseSettings& settings = {});

// The chordal mean of unit quaternions (signs aligned with the first), and the RMS angle (deg)
// of the samples from it.
Eigen::Quaterniond chordal_mean(const std::vector<Eigen::Quaterniond>& q, double* spread_deg);

}  // namespace suitkf::calibration

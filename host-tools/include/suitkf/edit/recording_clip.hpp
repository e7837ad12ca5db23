// A recording of any suit (io/suit_recording.hpp, docs/recording_format.md) as a BVH clip on a
// known suit's skeleton, so that suitkf edit filters it as it filters a capture: each sensed
// segment's orientation is its sensor's turned into the model's world (Y up) with the wearer's
// calibration applied,
//   q_world_segment = q_model_recording (x) q_world_sensor (x) q_sensor_segment,
// and a segment without a sensor turns with its parent (the identity joint the filter predicts).
// Without a calibration every sensor is taken as aligned with its segment, as an uncalibrated
// suit has it. The root stays at the origin: a recording of orientations has no position.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/estimator/body_model.hpp"
#include "suitkf/firmware/calibration_record.hpp"
#include "suitkf/io/suit_recording.hpp"
#include "suitkf/log/known_topologies.hpp"

namespace suitkf::edit {

struct RecordingOnSuit {
  const io::SuitRecording* recording = nullptr;
  std::vector<int> sensor_of_segment;  // per suit segment, the recording's sensor or -1
  const log::KnownTopology* suit = nullptr;
  Eigen::Quaterniond q_model_recording = Eigen::Quaterniond::Identity();
  const firmware::CalibrationRecord* calibration = nullptr;  // null: uncalibrated
};

// Frame time: the median step of the recording's time column. false with the reason when the
// recording has fewer than two rows or its times never increase.
bool recording_to_clip(const RecordingOnSuit& in, bvh::Clip* out, std::string* error);

// The suit table's joints with every axis the calibration holds (a nonzero axis of a hinge or a
// two-axis joint) put in place of the table's.
std::vector<JointSpec> calibrated_joints(const JointSpec* table, int count,
                                         const firmware::CalibrationRecord* calibration);

}  // namespace suitkf::edit

// A wearer's whole calibration from a recording of any suit (issue 15): the mountings from a
// still pose (pose_calibration.hpp), then every hinge's axis from a functional motion
// (recording_calibration.hpp) turned into the segments' frames, gathered in the record the
// device keeps across a reset (firmware/calibration_record.hpp: the same bytes a suit stores,
// refused for another topology by its hash). Host-side double; the record is float.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "suitkf/calibration/pose_calibration.hpp"
#include "suitkf/calibration/recording_calibration.hpp"
#include "suitkf/firmware/calibration_record.hpp"
#include "suitkf/firmware/suit_config.hpp"

namespace suitkf::calibration {

struct SuitCalibrationRequest {
  int pose_first = 0, pose_end = 0;              // rows of the still pose
  bool t_pose = false;                           // else the N-pose
  int functional_first = 0, functional_end = 0;  // rows of the functional motion; end 0: to the end
  PoseSettings pose;
  AxisFitSettings axes;
};

struct CalibratedHinge {
  RecordedHinge fit;  // in the two sensors' frames
  // The axis in the parent's and the child's segment frame (the mountings applied, heading
  // included), signed so that the joint's flexion is positive about it as the table's range
  // has it; equal for a right pose and a right fit, so their angle checks both. The table's
  // axis where the hinge is not used.
  Eigen::Vector3d axis_in_parent_segment = Eigen::Vector3d::UnitX();
  Eigen::Vector3d axis_in_child_segment = Eigen::Vector3d::UnitX();
  double frames_disagree_deg = 0;
  double from_table_deg = 0;  // angle between the fitted axis and the suit table's
  bool used = false;          // written into the record (fitted, both mountings good)
};

struct SuitCalibration {
  PoseCalibration pose;
  // The wearer's facing in the pose, about the vertical from the model's forward (+Z): a still
  // pose fixes each segment's inclination but not its heading (gravity is all it senses), so
  // it is read off the fitted hinges, whose axes point to the wearer's left (their circular
  // mean over the hinges); 0 when no hinge was fitted, and then the wearer is taken as facing
  // the model's forward.
  double heading_deg = 0;
  int heading_hinges = 0;
  std::vector<CalibratedHinge> hinges;
  firmware::CalibrationRecord record;  // valid when pose.ok()
};

// The boards' suit (boards/common: suit23, its joints, its calibration poses, its hash), built
// from its parts: boards::kSuit itself is an inline variable whose comdat holds other
// translation units' internal tables, which the linker may drop.
firmware::SuitConfig boards_suit();

// The suit (segments, joints, pose references, topology hash) is `suit`; the recording's sensor
// on each of its segments `sensor_of_segment`; q_model_recording turns the recording's world
// onto the model's (io::model_from_recording_world).
SuitCalibration calibrate_suit(const io::SuitRecording& recording,
                               const std::vector<int>& sensor_of_segment,
                               const firmware::SuitConfig& suit,
                               const Eigen::Quaterniond& q_model_recording,
                               const SuitCalibrationRequest& request);

// Terminal tables: every mounting (or why it was refused) and every hinge.
std::string describe_calibration(const SuitCalibration& c, const firmware::SuitConfig& suit);

// The record as a file (its device bytes); false with the reason.
bool write_calibration_file(const std::string& path, const firmware::CalibrationRecord& record,
                            std::string* error);
// Reads and checks a record for the suit of `topology_hash`; false with the reason (another
// topology, a corrupt or truncated file, a bad value).
bool read_calibration_file(const std::string& path, uint32_t topology_hash,
                           firmware::CalibrationRecord* record, std::string* error);

}  // namespace suitkf::calibration

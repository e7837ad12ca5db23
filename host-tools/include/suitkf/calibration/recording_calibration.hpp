// The functional calibration of a suit recording's hinges (sensor_hinge_fit.hpp): for every hinge
// of the 23-segment suit (topologies/suit23_joints.hpp) whose segment and parent both carry a
// recorded sensor (a knee, an elbow), its axis in both sensors' frames, and the hinge constraint
// error before and after: the RMS angle between the axis as the child sensor carries it and as
// the parent does, with the table's axis in both raw sensor frames (sensors taken as aligned with
// their segments, what an uncalibrated suit assumes) and with the fitted axes.
#pragma once

#include <string>
#include <vector>

#include "suitkf/calibration/sensor_hinge_fit.hpp"
#include "suitkf/io/suit_recording.hpp"

namespace suitkf::calibration {

struct RecordedHinge {
  std::string segment, parent;  // suit23 names
  int segment_index = -1, parent_index = -1;
  SensorHingeFit fit;
  double uncalibrated_violation_rms_deg = 0;
};

// Rows [first_row, first_row + rows) of the recording (rows <= 0: to the end); the sensors on
// the suit23 segments by data/suit's names (io::suit23_segment_for).
std::vector<RecordedHinge> calibrate_recording_hinges(const io::SuitRecording& recording,
                                                      int first_row, int rows,
                                                      const AxisFitSettings& settings = {});
// The same with the recording's sensor on each suit23 segment given (-1: none), as a sensor map
// resolves it (io/sensor_map.hpp); RecordedHinge::segment_index names the child segment.
std::vector<RecordedHinge> calibrate_recording_hinges(const io::SuitRecording& recording,
                                                      const std::vector<int>& sensor_of_segment,
                                                      int first_row, int rows,
                                                      const AxisFitSettings& settings = {});

// A terminal table of the hinges, one line each, and the RMS over the fitted ones.
std::string describe_recorded_hinges(const std::vector<RecordedHinge>& hinges);

}  // namespace suitkf::calibration

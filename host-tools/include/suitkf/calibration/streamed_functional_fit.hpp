// The functional part of a wearer's calibration from what a device streams: after the device has
// solved the mountings from a still pose (kCalibrateMounting, as if the wearer faced the model's
// forward), the wearer bends every knee and elbow and turns every two-axis joint while the device
// streams with its constraints off; each joint's parent-relative rotations in that stream give
// its axes (axis_fit.hpp), the hinges' axes give the wearer's facing (wearer_facing.hpp), and
// every joint is fitted again in the segment frames of mountings turned to that facing, as the
// device's are once it has kSetFacing. `suitkf calibrate --device` runs it on a suit's stream,
// `suitkf sim --calibrate` on the simulated device's. Host code, double.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "suitkf/calibration/axis_fit.hpp"
#include "suitkf/estimator/body_model.hpp"

namespace suitkf::calibration {

// A joint is fitted over the frames in which it moved: a guided take is mostly still for each
// joint (one joint bends while the others wait), and still frames would dilute the motion's
// excitation (axis_fit.hpp) below its bound though they add nothing to the axis. A frame moved
// when the joint is more than rest_deg from its pose, and its neighbours within margin_frames
// count too, so that each bend is taken whole, from rest to rest.
struct StreamedFitSettings {
  AxisFitSettings axes;
  // Beyond the noise of a still joint in the filtered stream (2 deg sensors: about 1.4 deg
  // between two segments), far below a bend.
  double rest_deg = 3.0;
  int margin_frames = 20;  // 0.2 s at the boards' 100 Hz
};

// Frames x segments: q_world_segment as the device streams it.
using StreamedOrientations = std::vector<std::vector<Eigen::Quaterniond>>;

struct StreamedJointFit {
  int segment = -1;  // the joint's child segment
  AxisFit fit;       // in the segment frames of the mountings turned to the facing
};

struct StreamedFunctionalFit {
  double facing_rad = 0;  // the wearer's facing in the pose, about +Y from the model's +Z
  int facing_hinges = 0;  // how many fitted hinges it came from (0: taken as 0)
  std::vector<StreamedJointFit> joints;
};

// The joints a functional motion calibrates: every hinge and two-axis joint whose segment and
// parent both carry a sensor.
std::vector<int> functional_joint_segments(const Segment* segments, const JointSpec* joints,
                                           int count);

// Fits the joints of `joint_segments` (functional_joint_segments) to frames [first, end) of
// `world`; `pose_reference` is every segment's q_world_segment in the pose the mountings were
// solved for (the suit's N- or T-pose table).
StreamedFunctionalFit fit_streamed_functional_motion(const StreamedOrientations& world, int first,
                                                     int end, const Segment* segments,
                                                     const JointSpec* joints,
                                                     const float (*pose_reference)[4],
                                                     const std::vector<int>& joint_segments,
                                                     const StreamedFitSettings& settings = {});

}  // namespace suitkf::calibration

// The functional part of the wearer's calibration in the simulator (suitkf sim --calibrate): after
// the pose hold, the clip's own body bends every hinge and turns every two-axis joint of the suit
// that has a sensor on both sides about its true axes (the clip's, fitted to its clean motion:
// the body the simulator knows, never told to the device), and the host fits the axes from what
// the device streams (calibration/axis_fit.hpp), as a host would from a real suit.
#pragma once

#include <vector>

#include "suitkf/calibration/axis_fit.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/simrun/clip_input.hpp"

namespace suitkf::simrun {

// How long each joint's functional motion lasts (s): three bends (or circles) of 2 s.
constexpr double kFunctionalMotionS = 6.0;

struct FunctionalJoint {
  int segment = -1;             // suit segment of the joint (its child)
  JointSpec truth;              // the clip's axes, in the suit's parent segment frame
  calibration::AxisFit fitted;  // from the device's stream
  double axis_error_deg = -1;   // between the fitted and the true hinge axis or plane normal
};

struct FunctionalSession {
  OrientationSeq truth_board;  // the pose hold, then the functional motion
  int motion_begin = 0;        // first board frame of the functional motion
  std::vector<FunctionalJoint> joints;
  double facing_true_rad = 0;    // where the wearer faced in the pose (the simulator's)
  double facing_fitted_rad = 0;  // found from the fitted hinges (sent to the device)
  int facing_hinges = 0;         // how many hinges it came from
};

// The wearer's session for `input` (a clip loaded without hinge alignment): `hold_s` in the rest
// pose facing input.wearer_facing_rad, then kFunctionalMotionS of every joint at once, each at
// its own rate. Joints whose true axes the clip itself does not determine are left still (and
// the device keeps its table).
FunctionalSession functional_session(const ClipInput& input, const log::KnownTopology& suit,
                                     double hold_s);

// Fits every joint of the session from the device's stream (board frames x suit segments,
// q_world_segment, its mountings solved from the pose `pose_reference` as if the wearer faced
// forward) over the functional motion: first the hinges, whose axes give the wearer's facing
// (calibration/wearer_facing.hpp), then every joint again in the segment frames of mountings
// turned to that facing, as the device's are once it has kSetFacing; and each one's error
// against the truth.
void fit_functional_axes(const OrientationSeq& device_world, const log::KnownTopology& suit,
                         const float (*pose_reference)[4], FunctionalSession* session);

}  // namespace suitkf::simrun

// The simulation's input from a mocap clip (the CMU skeleton of data/mocap/cmu): the clip, its
// mapping onto the suit, and the suit segments' true world orientations resampled (slerp) from
// the clip's rate to the board's loop rate.
//
// Frame 0 of the CMU conversions is an artificial T-pose one frame away from the capture (the
// evaluation drops it too): the simulation starts at `first_frame` (1 by default); the output
// clip's frames before it hold its first simulated pose, and the figures leave them out.
#pragma once

#include <string>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/sim/suit_retarget.hpp"
#include "suitkf/simrun/resample.hpp"

namespace suitkf::simrun {

struct ClipInput {
  bvh::Clip clip;
  sim::SuitRetarget map;
  int first_frame = 1;
  double clip_rate_hz = 0;
  double board_rate_hz = 0;
  OrientationSeq truth_board;  // board frames x suit segments, q_world_segment
  // A suit recording instead of a clip (recording_input.hpp): `clip` and `map` are empty,
  // truth_board holds the recorded orientations (no ground truth), and `recorded` says which
  // suit segments have data (the others' sensors are silent).
  bool recording = false;
  std::vector<bool> recorded;
  // The wearer's facing in the calibration pose (rad about +Y from the model's forward): the
  // clip's own heading at its first frame, where the wearer stands; never told to the device.
  double wearer_facing_rad = 0;
};

// False with *error ("FILE:LINE: ..." for a malformed file) when the clip cannot be used.
// align_hinges: sim::retarget_to_suit23's (false: the suit's frames are the clip's joints', no
// knowledge of the clip's hinge axes).
// loop_s > 0: the clip's frames from first_frame on played forward and back (loop_clip) until the
// motion lasts loop_s seconds.
bool load_clip_input(const std::string& path, double board_rate_hz, int first_frame, ClipInput* out,
                     std::string* error, bool align_hinges = true, double loop_s = 0);

// A clip's name in the benches' tables: its file name without directory and extension.
std::string clip_name(const std::string& path);

// A long capture from a short clip: frames [first_frame, end) played forward, then backward, and
// so on (each reversal repeats no frame and is continuous in pose), until the frames from
// first_frame on last `seconds`; a clip already as long is left alone.
void loop_clip(bvh::Clip* clip, int first_frame, double seconds);

// The calibration the wearer does before the motion (suitkf sim --calibrate): `hold_s` standing
// in the clip skeleton's rest pose (the CMU T-pose: every joint at rest) facing where the clip
// starts (its first frame's pelvis heading, kept in wearer_facing_rad), then `turn_s` moving
// smoothly (per joint of the suit's chain, slerp with a smoothstep) into the clip's first pose.
// Prepends those frames to truth_board and returns how many.
int prepend_calibration_pose(ClipInput* input, double hold_s, double turn_s);

}  // namespace suitkf::simrun

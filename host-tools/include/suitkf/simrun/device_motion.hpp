// The motions a run produces, per board frame and then per clip frame: the controller's output
// (its logged pose frames; a frame the host missed, or that never came, holds the last pose, as
// `suitkf export` does) and the raw sensors (each sensor's reading taken as its segment's
// orientation with the mounting the firmware assumes, the last one held across a dropout; a
// segment without a sensor follows its parent).
#pragma once

#include "suitkf/log/known_topologies.hpp"
#include "suitkf/log/pose_stream.hpp"
#include "suitkf/simrun/clip_input.hpp"
#include "suitkf/simrun/resample.hpp"
#include "suitkf/simrun/suit_sensors.hpp"

namespace suitkf::simrun {

struct DeviceMotion {
  OrientationSeq world;  // board frames x suit segments
  int received = 0;      // frames 0..frames-1 that are in the log
  int held = 0;          // frames that hold the previous pose (missed or never sent)
};

DeviceMotion device_motion(const log::PoseStream& stream, int frames,
                           const log::KnownTopology& suit);

// `silent` (per segment, may be empty): sensors that never send (no recorded data), whose
// segments follow their parent as those without a sensor do.
OrientationSeq raw_motion(const SuitReadings& readings, const log::KnownTopology& suit,
                          const std::vector<bool>& silent = {});

// A board-rate motion at every frame of the clip (frames before first_frame hold its first pose),
// written into the clip's skeleton (sim::suit_to_clip; root positions are the clip's: the suit has
// no position sensor).
bvh::Clip motion_to_clip(const OrientationSeq& board, const ClipInput& input);

// A board-rate motion in the suit's own skeleton (log::poses_to_bvh, as `suitkf export` writes
// it: centimetres, one frame per board frame).
bvh::Clip motion_to_suit_clip(const OrientationSeq& board, const log::KnownTopology& suit,
                              double rate_hz);

}  // namespace suitkf::simrun

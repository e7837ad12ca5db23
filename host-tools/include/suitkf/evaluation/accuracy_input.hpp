// The evaluation's input: a CMU clip as ground truth (its T-pose frame 0 dropped: the converter
// puts it there, the capture does not) and what the simulated suit's sensors report for it
// (sim/sensor_model.hpp), as an OrientationTrack every filter takes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "suitkf/baselines/orientation_filter.hpp"
#include "suitkf/bvh/bvh.hpp"
#include "suitkf/edit/clip_filter.hpp"
#include "suitkf/metrics/foot_contact.hpp"
#include "suitkf/metrics/motion_metrics.hpp"
#include "suitkf/sim/sensor_model.hpp"

namespace suitkf::evaluation {

struct NoiseLevel {
  std::string name;
  sim::SensorModelParams params;
};

// White noise of 1 and 3 degrees per axis, each with occasional 25-degree spikes (one every
// 10 s per sensor), 14-bit quantisation; sensors mounted in the segments' axes.
std::vector<NoiseLevel> default_noise_levels();

struct ClipCase {
  std::string name;
  bvh::Clip truth;
  metrics::QuatSeq truth_local;  // frames x joints
  std::vector<int> parents;
  std::vector<metrics::FootContacts> contacts;  // detected on the truth (for foot skate)
  std::unique_ptr<BodyModel<kMaxSegments>> model;
};

// Loads data_dir/mocap/cmu/NAME.bvh; false with *error on a parse or model failure.
bool load_clip_case(const std::string& data_dir, const std::string& name, ClipCase* out,
                    std::string* error);

// The clip's global orientations as an ideal suit would deliver them, root positions in metres.
baselines::OrientationTrack truth_track(const bvh::Clip& clip);
// What the simulated sensors report for that motion (one sensor per joint, seeded).
baselines::OrientationTrack noisy_track(const bvh::Clip& clip, const sim::SensorModelParams& p,
                                        uint64_t seed);

// Parent-relative rotations of a track: q_parent_joint = conj(q_world_parent) q_world_joint.
metrics::QuatSeq local_rotations(const baselines::OrientationTrack& t,
                                 const std::vector<int>& parents);
// The clip with the track's rotations (and root positions, if any) written in its layout.
bvh::Clip clip_from_track(const bvh::Clip& like, const baselines::OrientationTrack& t,
                          const std::vector<int>& parents);

}  // namespace suitkf::evaluation

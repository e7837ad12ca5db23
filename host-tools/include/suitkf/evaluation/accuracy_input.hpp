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

// Where the noise enters: on each sensor's global orientation (an IMU suit), or on each joint's
// parent-relative rotation (optical capture solved onto a skeleton: an error at the hip moves
// everything below it).
enum class NoiseModel { kSensorGlobal, kJointLocal };

// The joint model's noise: white per axis, and now and then a spike of a fixed size about a
// random axis.
struct JointNoiseParams {
  double noise_deg = 1.0;
  double spike_probability = 0.01;  // per joint and frame
  double spike_deg = 20.0;
};

struct NoiseLevel {
  std::string name;
  NoiseModel model = NoiseModel::kSensorGlobal;
  double noise_deg = 1.0;         // what a user would state, for ours' noise-derived setting
  sim::SensorModelParams params;  // kSensorGlobal
  JointNoiseParams joint;         // kJointLocal
};

// Both models at 1 and 3 degrees per axis. The sensors': occasional 25-degree spikes (one every
// 10 s per sensor), 14-bit quantisation, sensors mounted in the segments' axes, with gyros. The
// joints': 1 % of joint-frames with a 20-degree spike, no gyro (issue 16's optical noise).
std::vector<NoiseLevel> default_noise_levels();

struct ClipCase {
  std::string name;
  int subject = 0;  // CMU's subject number, the name's first part ("02_01": 2)
  // The whole file as the filters get it, the converter's T-pose frame 0 included: a clip start
  // is a discontinuity every filter must get over. Measured from frame 1 on (the truth).
  bvh::Clip input;
  bvh::Clip truth;
  metrics::QuatSeq truth_local;  // frames x joints
  std::vector<int> parents;
  std::vector<metrics::FootContacts> contacts;  // detected on the truth (for foot skate)
  std::vector<uint8_t> truth_glitch;            // frames x joints: capture_glitch_mask
  std::unique_ptr<BodyModel<kMaxSegments>> model;
};

// The joint-frames where the capture itself glitches (1), frames x joints: a joint's recorded
// rotation jumps by more than kMaxRotationPerStepRad in one frame, which no body does (120 rad/s
// at 120 Hz), and comes back within that of where it was within kMaxGlitchFrames; the frames
// in between are the glitch (CMU 06_01's left thumb turns 173 degrees for three frames). They
// are left out of every filter's error alike: the reference is wrong there.
constexpr int kMaxGlitchFrames = 30;
std::vector<uint8_t> capture_glitch_mask(const metrics::QuatSeq& truth_local, int joints);

// The subject of a CMU clip name "SS_TT" (SS), or -1 when the name has no such prefix.
int cmu_subject(const std::string& clip_name);

// Loads data_dir/mocap/cmu/NAME.bvh; false with *error on a parse or model failure.
bool load_clip_case(const std::string& data_dir, const std::string& name, ClipCase* out,
                    std::string* error);

// The clip's global orientations as an ideal suit would deliver them, root positions in metres.
baselines::OrientationTrack truth_track(const bvh::Clip& clip);
// What the simulated sensors report for that motion (one sensor per joint, seeded).
baselines::OrientationTrack noisy_track(const bvh::Clip& clip, const sim::SensorModelParams& p,
                                        uint64_t seed);

// The clip's motion with the joint model's noise on each joint's parent-relative rotation (the
// root's too), composed down the hierarchy into segment orientations; no gyro (seeded).
baselines::OrientationTrack joint_noise_track(const bvh::Clip& clip, const JointNoiseParams& p,
                                              uint64_t seed);
// The input a noise level gives for the clip.
baselines::OrientationTrack noisy_input(const bvh::Clip& clip, const NoiseLevel& noise,
                                        uint64_t seed);
// The track without its first `frames` frames.
baselines::OrientationTrack drop_leading_frames(const baselines::OrientationTrack& t, int frames);

// Parent-relative rotations of a track: q_parent_joint = conj(q_world_parent) q_world_joint.
metrics::QuatSeq local_rotations(const baselines::OrientationTrack& t,
                                 const std::vector<int>& parents);
// The clip with the track's rotations (and root positions, if any) written in its layout.
bvh::Clip clip_from_track(const bvh::Clip& like, const baselines::OrientationTrack& t,
                          const std::vector<int>& parents);

}  // namespace suitkf::evaluation

// The filter after a discontinuity in real motion (issue 16): a capture glitch that turns one
// joint 180 deg for a few frames and back, a lasting 90-deg step on one joint, and the clip's
// start. A CMU walk (data/mocap/cmu/02_01) with 2 deg of sensor noise, the settings of
// `suitkf edit --sensor-noise 2` (the outlier gate on), constraints off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/edit/clip_filter.hpp"
#include "suitkf/edit/clip_noise.hpp"

namespace suitkf::edit {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kNoiseDeg = 2.0;

bvh::Clip walk() {
  const bvh::ParseResult r = bvh::read_file(std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh");
  EXPECT_TRUE(r.ok()) << r.error.message;
  return r.clip;
}

int joint_named(const bvh::Clip& clip, const std::string& name) {
  for (size_t j = 0; j < clip.joints.size(); ++j)
    if (clip.joints[j].name == name) return int(j);
  ADD_FAILURE() << name;
  return 0;
}

bvh::Clip filtered(const bvh::Clip& input) {
  ClipFilterOptions o;
  o.settings = sensor_noise_settings(float(kNoiseDeg));
  o.settings.rate_hz = float(1.0 / input.frame_time_s);
  o.settings.position_uncertainty_m2 = o.settings.measurement_uncertainty * 0.01f;
  bvh::Clip out = input;
  EXPECT_EQ(filter_clip(&out, o), Status::kOk);
  return out;
}

double local_error_deg(const bvh::Clip& a, const bvh::Clip& b, int frame, int joint) {
  return bvh::local_rotation(a, frame, joint)
             .angularDistance(bvh::local_rotation(b, frame, joint)) /
         kDeg;
}

double global_error_deg(const bvh::Clip& a, const bvh::Clip& b, int frame, int joint) {
  return bvh::global_rotations(a, frame)[joint].angularDistance(
             bvh::global_rotations(b, frame)[joint]) /
         kDeg;
}

// The joint's RMS local-rotation error of `a` against `b` over frames [first, last].
double rms_local_deg(const bvh::Clip& a, const bvh::Clip& b, int joint, int first, int last) {
  double s = 0;
  for (int f = first; f <= last; ++f) s += std::pow(local_error_deg(a, b, f, joint), 2);
  return std::sqrt(s / (last - first + 1));
}

// RMS over the joints of the global error at one frame.
double rms_global_deg(const bvh::Clip& a, const bvh::Clip& b, int frame) {
  double s = 0;
  for (size_t j = 0; j < a.joints.size(); ++j)
    s += std::pow(global_error_deg(a, b, frame, int(j)), 2);
  return std::sqrt(s / double(a.joints.size()));
}

void print_track(const char* what, const bvh::Clip& truth, const bvh::Clip& in,
                 const bvh::Clip& out, int joint, int first, int last) {
  std::printf("%s:", what);
  for (int f = first; f <= last; ++f)
    std::printf(" %d:%.1f/%.1f", f, local_error_deg(in, truth, f, joint),
                local_error_deg(out, truth, f, joint));
  std::printf("\n");
}

TEST(Discontinuity, AHalfTurnGlitchOfAFewFramesLeavesNoLastingError) {
  const bvh::Clip truth = walk();
  for (const char* name : {"LThumb", "LeftForeArm"}) {
    bvh::Clip input = truth;
    add_sensor_noise(&input, kNoiseDeg, 4);
    const int j = joint_named(truth, name);
    const Eigen::Quaterniond half_turn(Eigen::AngleAxisd(180 * kDeg, Eigen::Vector3d(0, 0.6, 0.8)));
    for (int f = 100; f < 103; ++f)
      bvh::set_local_rotation(input, f, j, bvh::local_rotation(input, f, j) * half_turn);
    const bvh::Clip out = filtered(input);
    print_track(name, truth, input, out, j, 98, 115);
    double worst_after = 0;
    for (int f = 103; f < truth.frame_count; ++f) {
      if (local_error_deg(input, truth, f, j) > 5.0) continue;
      worst_after = std::max(worst_after, local_error_deg(out, truth, f, j));
    }
    EXPECT_LT(worst_after, 45.0) << name;
    // Within twice the noise from the first frame after the glitch.
    const double noise = rms_local_deg(input, truth, j, 110, truth.frame_count - 1);
    for (int f = 103; f < 110; ++f)
      EXPECT_LT(local_error_deg(out, truth, f, j), 2.0 * noise) << name << " frame " << f;
  }
}

TEST(Discontinuity, ALastingStepIsFollowedWithinFiveFrames) {
  const bvh::Clip clean = walk();
  bvh::Clip truth = clean;
  const int j = joint_named(truth, "RightArm");
  const Eigen::Quaterniond step(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d(1, 0, 0)));
  for (int f = 150; f < truth.frame_count; ++f)
    bvh::set_local_rotation(truth, f, j, bvh::local_rotation(truth, f, j) * step);
  bvh::Clip input = truth;
  add_sensor_noise(&input, kNoiseDeg, 5);
  const bvh::Clip out = filtered(input);
  print_track("step", truth, input, out, j, 148, 165);
  // The gate holds the old pose for 4 frames, then starts afresh: the fifth frame is back.
  const double noise = rms_local_deg(input, truth, j, 170, truth.frame_count - 1);
  for (int f = 154; f < 170; ++f)
    EXPECT_LT(local_error_deg(out, truth, f, j), 2.0 * noise) << "frame " << f;
}

TEST(Discontinuity, TheClipStartIsTakenInItsFirstFrame) {
  const bvh::Clip truth = walk();
  bvh::Clip input = truth;
  add_sensor_noise(&input, kNoiseDeg, 6);
  const bvh::Clip out = filtered(input);
  std::printf("start (RMS over joints, global):");
  for (int f = 0; f <= 12; ++f) std::printf(" %d:%.1f", f, rms_global_deg(out, truth, f));
  std::printf("\n");
  // Frame 0 is CMU's T-pose, frame 1 the capture: the arms and most of the body jump 45 degrees
  // and more at once, a whole-body jump (skeleton_filter.hpp), and every segment starts afresh
  // from its sample of frame 1 (before issue 16's fix the gate held frames 1-4, and the pose
  // was within twice the noise from frame 6).
  double noise = 0;
  for (int f = 20; f < truth.frame_count; ++f) noise += rms_global_deg(input, truth, f);
  noise /= truth.frame_count - 20;
  for (int f = 1; f < 20; ++f) EXPECT_LT(rms_global_deg(out, truth, f), 2.0 * noise) << f;
  for (int f = 1; f < 20; ++f)
    for (size_t j = 0; j < truth.joints.size(); ++j)
      EXPECT_LT(global_error_deg(out, truth, f, int(j)), 45.0) << f << " " << truth.joints[j].name;
}

}  // namespace
}  // namespace suitkf::edit

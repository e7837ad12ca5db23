// A segment with a gyro whose orientation samples jump where its gyro saw no motion (a capture
// glitch driving a simulated suit, a sensor's own fusion snapping back): the samples pass the
// wide outlier gate, and the gyro's small covariance would take seconds to follow them. A run of
// such samples, each far beyond a white innovation, starts the segment afresh (gate_check), as a
// failing run does; white noise on a motion the gyro measures never does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "suitkf/estimator/device_defaults.hpp"
#include "suitkf/estimator/fixed_point.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"

namespace suitkf {
namespace {

constexpr double kRateHz = 100, kNoiseDeg = 2, kPi = 3.14159265358979, kDeg = kPi / 180;
constexpr int kJumpFrame = 300;
constexpr double kJumpDeg = 20;

struct OneSegment {
  BodyModel<2> model;
  OneSegment() {
    const Segment s[] = {{"shank", kNoParent, {0, 0, 0}, true, {1, 0, 0, 0}, {}}};
    EXPECT_EQ(model.assign(s, 1), Status::kOk);
  }
};

FilterSettings settings() {
  FilterSettings s = worn_suit_filter_settings(float(kNoiseDeg), float(kRateHz));
  s.constraint_stage = ConstraintStage::kInFilter;  // no constraint table here
  return s;
}

// The segment turning at a constant 1.5 rad/s about X, its gyro measuring that (with 0.02 rad/s
// of noise); from kJumpFrame on (when `jump`) its orientation samples are turned a further
// kJumpDeg about Z, which the gyro never saw.
template <class S>
FrameInput<S, 2> frame(int k, bool jump, std::mt19937* rng) {
  std::normal_distribution<double> noise(0, kNoiseDeg * kDeg), gyro_noise(0, 0.02);
  const Vec3<double> rate(1.5, 0, 0);
  Quat<double> truth = rotation_increment<double>(Vec3<double>(rate * (k / kRateHz)));
  if (jump && k >= kJumpFrame)
    truth = multiply(rotation_increment<double>(Vec3<double>(0, 0, kJumpDeg * kDeg)), truth);
  const Vec3<double> e(noise(*rng), noise(*rng), noise(*rng));
  FrameInput<S, 2> in;
  in.sensors[0].q_world_sensor = multiply(truth, rotation_increment<double>(e)).cast<S>();
  const Vec3<double> g(rate.x() + gyro_noise(*rng), gyro_noise(*rng), gyro_noise(*rng));
  in.sensors[0].rate_sensor_rad_s = g.cast<S>();
  in.sensors[0].flags = kHasOrientation | kHasRate;
  return in;
}

// The estimate's error against the jumped orientation, `frames_after` frames after the jump.
// The jump passes the gate (no sample of it is rejected): the run beyond white restarts it.
template <class S>
double error_after_jump_deg(int frames_after, uint32_t* reacquisitions) {
  OneSegment body;
  SkeletonFilter<S, 2> f;
  EXPECT_EQ(f.configure(&body.model, settings()), Status::kOk);
  std::mt19937 rng(5);
  double error = 0;
  for (int k = 0; k <= kJumpFrame + frames_after; ++k) {
    f.step(frame<S>(k, true, &rng));
    const Quat<double> truth =
        multiply(rotation_increment<double>(Vec3<double>(0, 0, kJumpDeg * kDeg)),
                 rotation_increment<double>(Vec3<double>(1.5 * (k / kRateHz), 0, 0)));
    const Quat<double> estimate = f.q_world_segment(0).template cast<double>();
    error = angle_between_rad(estimate, truth) / kDeg;
  }
  *reacquisitions = f.reacquisitions();
  EXPECT_EQ(f.report(0).outliers, 0u) << "inside the gate";
  return error;
}

TEST(GyroReacquisition, AJumpTheGyroDidNotSeeIsFollowedWithinFiveFrames) {
  uint32_t reacquisitions = 0;
  // Inside the gate: four samples after the jump the estimate is still most of the way off.
  EXPECT_GT(error_after_jump_deg<double>(3, &reacquisitions), 0.5 * kJumpDeg);
  EXPECT_EQ(reacquisitions, 0u);
  // The fifth sample in a row beyond white (outlier_reacquire_frames + 1) starts the segment
  // afresh on it: within twice the sensor's noise in five frames (issue 16's recovery bound), in
  // double and in the M3's fixed point.
  EXPECT_LT(error_after_jump_deg<double>(4, &reacquisitions), 2 * kNoiseDeg);
  EXPECT_EQ(reacquisitions, 1u);
  EXPECT_LT(error_after_jump_deg<Fixed32>(4, &reacquisitions), 2 * kNoiseDeg);
  EXPECT_EQ(reacquisitions, 1u);
  EXPECT_LT(error_after_jump_deg<double>(20, &reacquisitions), 2 * kNoiseDeg);  // and stays
  EXPECT_EQ(reacquisitions, 1u);
}

TEST(GyroReacquisition, WhiteNoiseOnAMotionTheGyroMeasuresNeverRestarts) {
  OneSegment body;
  SkeletonFilter<double, 2> f;
  ASSERT_EQ(f.configure(&body.model, settings()), Status::kOk);
  std::mt19937 rng(11);
  double sum = 0;
  int n = 0;
  for (int k = 0; k < 30000; ++k) {  // five minutes at 100 Hz
    f.step(frame<double>(k, false, &rng));
    if (k < 100) continue;
    const Quat<double> truth = rotation_increment<double>(Vec3<double>(1.5 * (k / kRateHz), 0, 0));
    const double e = angle_between_rad(f.q_world_segment(0), truth) / kDeg;
    sum += e * e;
    ++n;
  }
  EXPECT_EQ(f.reacquisitions(), 0u);
  EXPECT_LT(std::sqrt(sum / n), kNoiseDeg);  // and it filters
}

}  // namespace
}  // namespace suitkf

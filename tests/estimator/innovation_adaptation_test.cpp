// FilterSettings::innovation_adapt_time_s: the rate's process noise follows the innovations of a
// segment without a gyro. A limb's swing with turns (what the constant-velocity model lags) is
// followed more closely than with the plain process noise, a still joint is smoothed as before,
// a segment with a gyro is untouched, and every scalar the estimator runs in agrees.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "suitkf/estimator/device_defaults.hpp"
#include "suitkf/estimator/fixed_point.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"

namespace suitkf {
namespace {

constexpr double kRateHz = 100, kNoiseDeg = 2, kPi = 3.14159265358979;

struct TwoSegments {
  BodyModel<4> model;
  TwoSegments() {
    const Segment s[] = {{"thigh", kNoParent, {0, 0, 0}, true, {1, 0, 0, 0}, {}},
                         {"shank", 0, {0, -0.4f, 0}, true, {1, 0, 0, 0}, {}}};
    EXPECT_EQ(model.assign(s, 2), Status::kOk);
  }
};

// A knee-like swing: a stride's 1 Hz flexion with its 3 Hz harmonic (the turns at heel strike and
// toe off), up to about 6 rad/s, under a slowly turning thigh; or the same pose held still.
Quat<double> thigh(double t) {
  return rotation_increment<double>(Vec3<double>(0.3 * std::sin(2 * kPi * t), 0.1, 0));
}
Quat<double> knee(double t, bool still) {
  const double flexion =
      still ? 0.5 : 0.6 + 0.6 * std::sin(2 * kPi * t) + 0.3 * std::sin(6 * kPi * t + 1);
  return rotation_increment<double>(Vec3<double>(flexion, 0, 0));
}

// Each sensor's orientation with white noise of kNoiseDeg per axis (the same draw for every run).
template <class S>
FrameInput<S, 4> frame(int k, bool still, bool with_gyro, std::mt19937* rng) {
  std::normal_distribution<double> noise(0, kNoiseDeg * kPi / 180);
  const double t = k / kRateHz;
  const Quat<double> world[2] = {thigh(t), multiply(thigh(t), knee(t, still))};
  FrameInput<S, 4> in;
  for (int i = 0; i < 2; ++i) {
    const double ex = noise(*rng), ey = noise(*rng), ez = noise(*rng);
    const Vec3<double> e(ex, ey, ez);
    in.sensors[i].q_world_sensor = multiply(world[i], rotation_increment<double>(e)).cast<S>();
    in.sensors[i].rate_sensor_rad_s = Vec3<S>::Zero();
    in.sensors[i].flags = kHasOrientation | (with_gyro ? kHasRate : 0);
  }
  return in;
}

FilterSettings settings(bool adapt) {
  FilterSettings s = worn_suit_filter_settings(float(kNoiseDeg), float(kRateHz));
  s.constraint_stage = ConstraintStage::kInFilter;  // no constraint table here
  if (!adapt) s.innovation_adapt_time_s = 0;
  return s;
}

// RMS error (deg) of the knee's estimate after the first second.
template <class S>
double knee_error_deg(bool adapt, bool still) {
  TwoSegments body;
  SkeletonFilter<S, 4> f;
  EXPECT_EQ(f.configure(&body.model, settings(adapt)), Status::kOk);
  std::mt19937 rng(7);
  double sum = 0;
  int n = 0;
  for (int k = 0; k < 600; ++k) {
    f.step(frame<S>(k, still, false, &rng));
    if (k < 100) continue;
    const Quat<double> estimate = f.q_parent_segment(1).template cast<double>();
    const double e = angle_between_rad(estimate, knee(k / kRateHz, still));
    sum += e * e;
    ++n;
  }
  return std::sqrt(sum / n) * 180 / kPi;
}

TEST(InnovationAdaptation, TheDeviceDefaultsTurnItOnWithHumanMotionsTime) {
  EXPECT_EQ(settings(true).innovation_adapt_time_s, kHumanMotionAdaptTimeS);
  EXPECT_EQ(sensor_noise_settings(2.0f).innovation_adapt_time_s, 0.0f) << "offline: off";
}

TEST(InnovationAdaptation, ASwingWithTurnsIsFollowedMoreClosely) {
  const double plain = knee_error_deg<double>(false, false);
  const double adapted = knee_error_deg<double>(true, false);
  std::printf("knee swing, 2 deg noise, orientation only: plain %.3f deg, adapted %.3f deg\n",
              plain, adapted);
  EXPECT_LT(adapted, 0.85 * plain);
  EXPECT_NEAR(knee_error_deg<float>(true, false), adapted, 0.02);
  const double fixed = knee_error_deg<Fixed32>(true, false);
  std::printf("fixed point, adapted: %.3f deg\n", fixed);
  EXPECT_NEAR(fixed, adapted, 0.1 * adapted);
}

TEST(InnovationAdaptation, AStillJointIsSmoothedAsBefore) {
  const double plain = knee_error_deg<double>(false, true);
  const double adapted = knee_error_deg<double>(true, true);
  std::printf("still knee, 2 deg noise: plain %.3f deg, adapted %.3f deg\n", plain, adapted);
  EXPECT_LT(adapted, 1.1 * plain);
  // The raw joint's error: two sensors' kNoiseDeg per axis, sqrt(2 * 3) kNoiseDeg as an angle.
  EXPECT_LT(adapted, 0.5 * std::sqrt(6.0) * kNoiseDeg);
}

// The still knee with one 20-degree spike on the shank's sensor at frame 300 (inside the outlier
// gate at these settings): the RMS error of the 30 frames after it, where a filter that the
// spike opened would follow the noise.
template <class S>
double error_after_a_spike_deg(bool adapt) {
  TwoSegments body;
  SkeletonFilter<S, 4> f;
  EXPECT_EQ(f.configure(&body.model, settings(adapt)), Status::kOk);
  std::mt19937 rng(5);
  double sum = 0;
  for (int k = 0; k <= 330; ++k) {
    FrameInput<S, 4> in = frame<S>(k, true, false, &rng);
    if (k == 300) {
      const Quat<double> spike = rotation_increment<double>(Vec3<double>(0, 20 * kPi / 180, 0));
      const Quat<double> sample = in.sensors[1].q_world_sensor.template cast<double>();
      in.sensors[1].q_world_sensor = multiply(sample, spike).template cast<S>();
    }
    f.step(in);
    EXPECT_EQ(f.report(1).status, SampleStatus::kUpdated) << "frame " << k;
    if (k <= 300) continue;
    const Quat<double> estimate = f.q_parent_segment(1).template cast<double>();
    const double e = angle_between_rad(estimate, knee(k / kRateHz, true)) * 180 / kPi;
    sum += e * e;
  }
  return std::sqrt(sum / 30);
}

TEST(InnovationAdaptation, ASpikeInsideTheGateOpensTheFilterNoMoreThanAWhiteSampleWould) {
  const double plain = error_after_a_spike_deg<double>(false);
  const double adapted = error_after_a_spike_deg<double>(true);
  std::printf(
      "20-deg spike on a still knee, the 30 frames after it: plain %.3f, adapted %.3f deg\n", plain,
      adapted);
  // Measured 2.242 against 2.245 deg; without the innovations' clip (set to 1000 sigmas) 2.272.
  EXPECT_LT(adapted, 1.05 * plain);
  EXPECT_NEAR(error_after_a_spike_deg<Fixed32>(true), adapted, 0.1 * adapted);
}

TEST(InnovationAdaptation, ASegmentWithAGyroKeepsThePlainProcessNoise) {
  TwoSegments body;
  SkeletonFilter<double, 4> plain, adapted;
  ASSERT_EQ(plain.configure(&body.model, settings(false)), Status::kOk);
  ASSERT_EQ(adapted.configure(&body.model, settings(true)), Status::kOk);
  std::mt19937 rng_a(3), rng_b(3);
  for (int k = 0; k < 300; ++k) {
    plain.step(frame<double>(k, false, true, &rng_a));
    adapted.step(frame<double>(k, false, true, &rng_b));
  }
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(plain.rotation_filter(i).state(), adapted.rotation_filter(i).state());
    EXPECT_EQ(plain.rotation_filter(i).covariance(), adapted.rotation_filter(i).covariance());
  }
}

TEST(InnovationAdaptation, TheFactorIsTheSpeedFactorTimesTheInnovationsUnderTheCap) {
  TwoSegments body;
  SkeletonFilter<double, 4> f;
  ASSERT_EQ(f.configure(&body.model, settings(true)), Status::kOk);
  const Vec3<double> slow(0.5, 0, 0);  // speed factor 1 + (0.5 / 0.5)^2 = 2
  EXPECT_DOUBLE_EQ(f.process_noise_factor(slow, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(f.process_noise_factor(slow, 0.5), 2.0) << "never below the speed factor";
  EXPECT_DOUBLE_EQ(f.process_noise_factor(slow, 3.0), 6.0);
  EXPECT_DOUBLE_EQ(f.process_noise_factor(slow, 80.0), 101.0) << "the cap";
}

TEST(InnovationAdaptation, ANegativeTimeIsRejected) {
  TwoSegments body;
  SkeletonFilter<double, 4> f;
  FilterSettings s = settings(true);
  s.innovation_adapt_time_s = -0.1f;
  EXPECT_EQ(f.configure(&body.model, s), Status::kBadArgument);
}

}  // namespace
}  // namespace suitkf

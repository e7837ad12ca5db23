// The accuracy evaluation's measuring pieces (issue 7): the Pareto front and the equal-jitter
// read-off, the lag by cross-covariance, the error and jitter sums on a real clip, and the noisy
// input from the sensor model (real data: data/mocap/cmu, CMU Graphics Lab Motion Capture
// Database).
#include <gtest/gtest.h>

#include <cmath>

#include "suitkf/baselines/quat_ops.hpp"
#include "suitkf/evaluation/accuracy_input.hpp"
#include "suitkf/evaluation/accuracy_metrics.hpp"
#include "suitkf/evaluation/pareto.hpp"
#include "suitkf/metrics/clip_rotations.hpp"
#include "suitkf/metrics/motion_metrics.hpp"

namespace suitkf::evaluation {
namespace {

GridPoint point(const char* name, double jitter, double error, double lag) {
  GridPoint p;
  p.params = name;
  p.fig.jitter_deg_s2 = jitter;
  p.fig.error_deg[kAll] = error;
  p.fig.lag_frames = lag;
  return p;
}

TEST(Pareto, FrontKeepsOnlyUndominatedSettingsInJitterOrder) {
  const std::vector<GridPoint> front = pareto_front(
      {point("c", 300, 1.0, 0), point("a", 100, 3.0, 0), point("dominated", 200, 3.5, 0),
       point("b", 200, 2.0, 0), point("nan", NAN, 0.1, 0), point("worse", 400, 1.5, 0)});
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(front[0].params, "a");
  EXPECT_EQ(front[1].params, "b");
  EXPECT_EQ(front[2].params, "c");
}

TEST(Pareto, EqualJitterReadOffInterpolatesBetweenTheBracketingSettings) {
  const std::vector<GridPoint> front = {point("a", 100, 3.0, 2), point("b", 200, 2.0, 6)};
  AccuracyFigures f;
  std::string between;
  ASSERT_TRUE(at_jitter(front, 125, &f, &between));
  EXPECT_DOUBLE_EQ(f.error_deg[kAll], 2.75);
  EXPECT_DOUBLE_EQ(f.lag_frames, 3.0);
  EXPECT_DOUBLE_EQ(f.jitter_deg_s2, 125);
  EXPECT_EQ(between, "a .. b");
  // More jitter than any setting needs: the least error, reached with less jitter.
  ASSERT_TRUE(at_jitter(front, 500, &f, &between));
  EXPECT_DOUBLE_EQ(f.error_deg[kAll], 2.0);
  // Less jitter than any setting reaches: not available.
  EXPECT_FALSE(at_jitter(front, 50, &f, &between));
  EXPECT_EQ(nearest_in_jitter(front, 180)->params, "b");
}

TEST(Lag, PeakOfTheCrossCovarianceToASubFrame) {
  std::vector<double> xcov(kMaxLag - kMinLag + 1);
  for (size_t i = 0; i < xcov.size(); ++i) {
    const double lag = double(i) + kMinLag - 3.4;
    xcov[i] = 10.0 - lag * lag;  // a parabola peaking at 3.4 frames
  }
  EXPECT_NEAR(peak_lag(xcov), 3.4, 1e-12);
}

class RealClip : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(load_clip_case(SUITKF_DATA_DIR, "02_01", &c_, &error)) << error;
    for (const bvh::Joint& j : c_.truth.joints) names_.push_back(j.name);
    joints_ = model_joints(*c_.model);
  }
  ClipCase c_;
  std::vector<std::string> names_;
  std::vector<JointSpec> joints_;
};

TEST_F(RealClip, JointGroupsFollowTheCmuNames) {
  EXPECT_EQ(joint_group("Hips"), kSpineHead);
  EXPECT_EQ(joint_group("LHipJoint"), kLegs);
  EXPECT_EQ(joint_group("RightToeBase"), kLegs);
  EXPECT_EQ(joint_group("LeftShoulder"), kArms);
  EXPECT_EQ(joint_group("RThumb"), kArms);
  EXPECT_EQ(joint_group("Neck1"), kSpineHead);
  int counts[kGroupCount] = {};
  for (const std::string& n : names_) ++counts[joint_group(n)];
  EXPECT_EQ(counts[kLegs], 10);
  EXPECT_EQ(counts[kArms], 14);
  EXPECT_EQ(counts[kSpineHead], 7);
}

TEST_F(RealClip, TheTruthHasNoErrorNoLagAndItsOwnJitter) {
  const AccuracyFigures f = summarize(
      measure(c_.truth_local, &c_.truth_local, names_, joints_, 120, &c_.truth, &c_.contacts));
  EXPECT_LT(f.error_deg[kAll], 1e-5);
  EXPECT_NEAR(f.lag_frames, 0.0, 0.05);
  EXPECT_NEAR(f.jitter_deg_s2,
              metrics::rms_angular_acceleration_deg_s2(c_.truth_local, int(names_.size()), 120),
              1e-6);
  EXPECT_LT(f.dof_deg, 0.01);   // the clean CMU hinges are exact
  EXPECT_GT(f.skate_m_s, 0.0);  // the capture's own skate (docs/results.md: 0.136 m/s)
}

TEST_F(RealClip, AMotionDelayedByFourFramesShowsALagOfFour) {
  const int n = int(names_.size()), frames = c_.truth.frame_count;
  metrics::QuatSeq delayed(c_.truth_local.size());
  for (int f = 0; f < frames; ++f)
    for (int j = 0; j < n; ++j)
      delayed[size_t(f) * n + j] = c_.truth_local[size_t(std::max(0, f - 4)) * n + j];
  const AccuracyFigures f =
      summarize(measure(delayed, &c_.truth_local, names_, joints_, 120, nullptr, nullptr));
  EXPECT_NEAR(f.lag_frames, 4.0, 0.1);
  EXPECT_GT(f.error_deg[kAll], 0.5);
}

TEST_F(RealClip, NoisyInputFromTheSensorModelHasTheNoiseItWasGiven) {
  sim::SensorModelParams p;
  p.noise_deg = 0.0;
  p.quantization_bits = 0;
  const baselines::OrientationTrack truth = truth_track(c_.truth);
  baselines::OrientationTrack t = noisy_track(c_.truth, p, 5);
  double worst = 0;
  for (size_t i = 0; i < t.q_world.size(); ++i)
    worst = std::max(worst, angle_between_rad(t.q_world[i], truth.q_world[i]));
  EXPECT_LT(worst, 1e-9);
  // 2 deg per axis of a world-frame rotation vector: an angle of RMS sqrt(3) x 2 deg.
  p.noise_deg = 2.0;
  t = noisy_track(c_.truth, p, 5);
  double sum = 0;
  for (size_t i = 0; i < t.q_world.size(); ++i)
    sum += std::pow(angle_between_rad(t.q_world[i], truth.q_world[i]), 2);
  const double rms_deg = std::sqrt(sum / double(t.q_world.size())) * 180 / M_PI;
  EXPECT_NEAR(rms_deg, std::sqrt(3.0) * 2.0, 0.05);
  // Written back into the clip, the track is the clip's motion again.
  const bvh::Clip back = clip_from_track(c_.truth, truth, c_.parents);
  const metrics::QuatSeq local = metrics::clip_local_rotations(back);
  EXPECT_LT(metrics::rms_angle_deg(local, c_.truth_local, int(names_.size())), 1e-6);
}

// The gyro of the sensor model reaches the track as each segment's world-relative rate in its
// own frame: without noise it is the rotation between consecutive true frames over dt.
TEST_F(RealClip, TheTrackCarriesTheSensorsGyroInTheSegmentFrame) {
  sim::SensorModelParams p;
  p.noise_deg = 0.0;
  p.quantization_bits = 0;
  p.gyro = true;
  p.gyro_noise_rad_s = 0.0;
  const baselines::OrientationTrack truth = truth_track(c_.truth);
  const baselines::OrientationTrack t = noisy_track(c_.truth, p, 5);
  ASSERT_EQ(t.rate_rad_s.size(), t.q_world.size());
  EXPECT_EQ(baselines::check_track(t), Status::kOk);
  const double dt = c_.truth.frame_time_s;
  double worst = 0;
  for (int f = 1; f < t.frame_count(); ++f)
    for (int j = 0; j < t.segment_count; ++j) {
      const Quat<double> d = multiply(conjugate(truth.at(f - 1, j)), truth.at(f, j));
      const Vec3<double> w = baselines::log_map(d) / dt;
      worst = std::max(worst, (w - t.rate_rad_s[t.index(f, j)]).norm());
    }
  EXPECT_LT(worst, 1e-6);
  // Without the gyro the track has no rates.
  p.gyro = false;
  EXPECT_TRUE(noisy_track(c_.truth, p, 5).rate_rad_s.empty());
}

}  // namespace
}  // namespace suitkf::evaluation

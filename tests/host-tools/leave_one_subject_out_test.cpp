// Issue 16's protocol pieces: the leave-one-subject-out choice never sees the clips of the
// subject it reports on; the clip-start recovery and the joint-noise input are what they say.
// Real data: data/mocap/cmu (CMU Graphics Lab Motion Capture Database).
#include "suitkf/evaluation/leave_one_subject_out.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "suitkf/evaluation/accuracy_input.hpp"
#include "suitkf/evaluation/accuracy_metrics.hpp"
#include "suitkf/metrics/clip_rotations.hpp"

namespace suitkf::evaluation {
namespace {

// Sums whose overall error is `error_rad` over `frames` joint-frames.
AccuracySums sums_with_error(double error_rad, double frames) {
  AccuracySums s;
  s.sq_error[kAll] = error_rad * error_rad * frames;
  s.n_error[kAll] = frames;
  return s;
}

ClipSums clip(const char* name, int subject, std::vector<double> errors, double frames = 100) {
  ClipSums c;
  c.clip = name;
  c.subject = subject;
  for (double e : errors) c.settings.push_back(sums_with_error(e, frames));
  return c;
}

// Lower pooled error scores higher.
double least_error(const std::vector<const ClipSums*>& training, int s) {
  return -summarize(pool_clips(training)[size_t(s)]).error_deg[kAll];
}

TEST(LeaveOneSubjectOut, TheChoiceIsTheBestOnTheOtherSubjectsClips) {
  // Setting 2 is best for subjects 1 and 3, setting 0 by far for subject 2.
  std::vector<ClipSums> clips = {
      clip("01_01", 1, {0.3, 0.2, 0.1}), clip("02_01", 2, {0.01, 0.5, 0.9}),
      clip("02_02", 2, {0.01, 0.5, 0.9}), clip("03_01", 3, {0.3, 0.2, 0.1})};
  EXPECT_EQ(subjects_of(clips), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(choose_leaving_out(clips, 2, {0, 1, 2}, least_error), 2);
  // Without subject 1, subject 2's two clips outweigh subject 3's one.
  EXPECT_EQ(choose_leaving_out(clips, 1, {0, 1, 2}, least_error), 0);
  // Only the candidates given are chosen from.
  EXPECT_EQ(choose_leaving_out(clips, 2, {0, 1}, least_error), 1);
}

TEST(LeaveOneSubjectOut, TheScoreNeverSeesTheHeldOutSubject) {
  std::vector<ClipSums> clips = {clip("01_01", 1, {0.3, 0.2}, 100),
                                 clip("02_01", 2, {0.1, 0.9}, 40),
                                 clip("03_01", 3, {0.3, 0.2}, 100)};
  const SettingScore checked = [](const std::vector<const ClipSums*>& training, int s) {
    // Subjects 1 and 3 only, never subject 2's clip.
    EXPECT_EQ(training.size(), 2u);
    for (const ClipSums* c : training) EXPECT_NE(c->subject, 2);
    EXPECT_DOUBLE_EQ(pool_clips(training)[size_t(s)].n_error[kAll], 200.0);
    return least_error(training, s);
  };
  const int before = choose_leaving_out(clips, 2, {0, 1}, checked);
  for (AccuracySums& s : clips[1].settings) s = sums_with_error(1e-6, 40);  // anything at all
  clips[1].settings[1] = sums_with_error(1e-9, 40);
  EXPECT_EQ(choose_leaving_out(clips, 2, {0, 1}, checked), before);
  EXPECT_EQ(before, 1);
}

TEST(LeaveOneSubjectOut, NoChoiceWithoutAnotherSubjectOrAFiniteScore) {
  const std::vector<ClipSums> one = {clip("02_01", 2, {0.1, 0.2}), clip("02_02", 2, {0.1, 0.2})};
  EXPECT_EQ(choose_leaving_out(one, 2, {0, 1}, least_error), -1);
  const std::vector<ClipSums> two = {clip("02_01", 2, {0.1, 0.2}), clip("03_01", 3, {0.1, 0.2})};
  const SettingScore only_one = [](const std::vector<const ClipSums*>& training, int s) {
    return s == 0 ? std::nan("") : least_error(training, s);
  };
  EXPECT_EQ(choose_leaving_out(two, 2, {0, 1}, only_one), 1);
  EXPECT_EQ(cmu_subject("02_01"), 2);
  EXPECT_EQ(cmu_subject("143_12"), 143);
  EXPECT_EQ(cmu_subject("walk"), -1);
  EXPECT_EQ(cmu_subject("_01"), -1);
}

TEST(Recovery, TheFirstFrameOfAWindowWithinTheBound) {
  std::vector<double> e(30, 1.0);
  EXPECT_EQ(recovery_frame(e, 2.0), 0);
  for (int f = 0; f < 4; ++f) e[size_t(f)] = 50.0;
  EXPECT_EQ(recovery_frame(e, 2.0), 4);
  e[10] = 3.0;  // a frame over the bound inside the window starts it again
  EXPECT_EQ(recovery_frame(e, 2.0), 11);
  EXPECT_EQ(recovery_frame(std::vector<double>(30, 5.0), 2.0), 30);  // never
}

class CmuClip : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(load_clip_case(SUITKF_DATA_DIR, "02_01", &c_, &error)) << error;
  }
  ClipCase c_;
};

TEST_F(CmuClip, TheFiltersInputKeepsTheTPoseFrameTheTruthStartsAfterIt) {
  EXPECT_EQ(c_.subject, 2);
  EXPECT_EQ(c_.input.frame_count, c_.truth.frame_count + 1);
  const baselines::OrientationTrack in = truth_track(c_.input);
  const baselines::OrientationTrack truth = truth_track(c_.truth);
  const baselines::OrientationTrack cut = drop_leading_frames(in, 1);
  ASSERT_EQ(cut.frame_count(), truth.frame_count());
  double worst = 0;
  for (size_t i = 0; i < cut.q_world.size(); ++i)
    worst = std::max(worst, angle_between_rad(cut.q_world[i], truth.q_world[i]));
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(cut.root_position_m.size(), size_t(truth.frame_count()));
}

// The joint model: each joint's parent-relative rotation carries the noise, white of the given
// degrees per axis (an angle of RMS sqrt(3) times that) and now and then a spike of its size.
TEST_F(CmuClip, JointNoiseIsOnEachJointsLocalRotation) {
  JointNoiseParams p;
  p.noise_deg = 2.0;
  p.spike_probability = 0.0;
  const baselines::OrientationTrack t = joint_noise_track(c_.truth, p, 7);
  ASSERT_EQ(baselines::check_track(t), Status::kOk);
  EXPECT_TRUE(t.rate_rad_s.empty());
  const metrics::QuatSeq local = local_rotations(t, c_.parents);
  double sum = 0;
  for (size_t i = 0; i < local.size(); ++i)
    sum += std::pow(angle_between_rad(local[i], c_.truth_local[i]), 2);
  EXPECT_NEAR(std::sqrt(sum / double(local.size())) * 180 / M_PI, std::sqrt(3.0) * 2.0, 0.05);
  p.noise_deg = 0.0;
  p.spike_probability = 0.05;
  p.spike_deg = 20.0;
  const metrics::QuatSeq spiked = local_rotations(joint_noise_track(c_.truth, p, 7), c_.parents);
  int spikes = 0;
  for (size_t i = 0; i < spiked.size(); ++i) {
    const double e = angle_between_rad(spiked[i], c_.truth_local[i]) * 180 / M_PI;
    EXPECT_TRUE(e < 1e-6 || std::abs(e - 20.0) < 1e-6) << e;
    spikes += e > 1.0;
  }
  EXPECT_NEAR(double(spikes) / double(spiked.size()), 0.05, 0.005);
}

// The capture's own glitch: CMU 06_01's left thumb turns 173 degrees for three frames (458-460
// of the file, 457-459 of the truth after its T-pose frame) and back; nothing else in it, or in
// the walk, jumps that way.
TEST(CaptureGlitch, TheThumbsHalfTurnInTheBasketballClipIsMaskedAndNothingElse) {
  ClipCase c;
  std::string error;
  ASSERT_TRUE(load_clip_case(SUITKF_DATA_DIR, "06_01", &c, &error)) << error;
  int thumb = -1;
  for (size_t j = 0; j < c.truth.joints.size(); ++j)
    if (c.truth.joints[j].name == "LThumb") thumb = int(j);
  ASSERT_GE(thumb, 0);
  const size_t n = c.truth.joints.size();
  std::vector<int> masked;
  for (size_t i = 0; i < c.truth_glitch.size(); ++i)
    if (c.truth_glitch[i]) {
      EXPECT_EQ(int(i % n), thumb);
      masked.push_back(int(i / n));
    }
  EXPECT_EQ(masked, (std::vector<int>{457, 458, 459}));
  ClipCase walk;
  ASSERT_TRUE(load_clip_case(SUITKF_DATA_DIR, "02_01", &walk, &error)) << error;
  for (uint8_t g : walk.truth_glitch) EXPECT_EQ(g, 0);
}

// A lasting step is no glitch: only a jump that comes back is masked.
TEST(CaptureGlitch, OnlyAJumpThatComesBackIsMasked) {
  const Quat<double> a(1, 0, 0, 0), b(0, 1, 0, 0);  // 180 degrees apart
  metrics::QuatSeq back = {a, a, b, b, a, a}, lasting = {a, a, b, b, b, b};
  EXPECT_EQ(capture_glitch_mask(back, 1), (std::vector<uint8_t>{0, 0, 1, 1, 0, 0}));
  EXPECT_EQ(capture_glitch_mask(lasting, 1), (std::vector<uint8_t>(6, 0)));
}

}  // namespace
}  // namespace suitkf::evaluation

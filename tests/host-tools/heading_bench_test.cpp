// suitkf bench heading's parts: a short clip looped into a long capture (loop_clip), and the bench
// on a one-minute capture of the host board with heading walk, offsets and two disturbances.
#include "suitkf/simrun/heading_bench.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/simrun/clip_input.hpp"

namespace suitkf::simrun {
namespace {

const std::string kClip = SUITKF_DATA_DIR "/mocap/cmu/02_01.bvh";  // a walk, 344 frames

// The largest change of any channel between two consecutive frames from `first` on.
double largest_step(const bvh::Clip& c, int first) {
  double worst = 0;
  const int n = c.channel_count();
  for (int f = first + 1; f < c.frame_count; ++f)
    for (int k = 0; k < n; ++k)
      worst = std::max(worst, std::fabs(c.frame(f)[k] - c.frame(f - 1)[k]));
  return worst;
}

TEST(LoopClip, PlaysTheClipForwardAndBackWithoutAJump) {
  bvh::ParseResult r = bvh::read_file(kClip);
  ASSERT_TRUE(r.ok()) << r.error.message;
  const bvh::Clip& clip = r.clip;
  bvh::Clip looped = clip;
  const int n = clip.frame_count - 1;  // from frame 1, after the T-pose frame
  const double seconds = 3.5 * n * clip.frame_time_s;
  loop_clip(&looped, 1, seconds);
  EXPECT_EQ(looped.frame_count, 1 + static_cast<int>(std::ceil(seconds / clip.frame_time_s)));
  const int channels = clip.channel_count();
  // Forward, back (the last frame not repeated), forward again.
  for (int k : {0, n - 1, n, 2 * (n - 1), 2 * (n - 1) + 5}) {
    const int m = k % (2 * (n - 1));
    const int source = 1 + (m < n ? m : 2 * (n - 1) - m);
    for (int c = 0; c < channels; ++c)
      ASSERT_EQ(looped.frame(1 + k)[c], clip.frame(source)[c]) << k;
  }
  for (int c = 0; c < channels; ++c) EXPECT_EQ(looped.frame(0)[c], clip.frame(0)[c]);
  // Every step of the loop is one of the clip's: the reversals add none.
  EXPECT_EQ(largest_step(looped, 1), largest_step(clip, 1));
  // A clip as long as asked is left alone.
  bvh::Clip same = clip;
  loop_clip(&same, 1, 0.5 * n * clip.frame_time_s);
  EXPECT_EQ(same.frame_count, clip.frame_count);
}

// A minute of a walk with every sensor's heading off by up to 30 deg and walking, and a 30-deg
// disturbance of 10 s on the left shank and the right forearm ending at 40 s: the boards' loop
// takes the knees and elbows back to within 1.5 deg over the last 15 s, where the loop without
// the heading alignment is off by the sensors' heading differences; both disturbed hinges
// recover within the capture.
TEST(HeadingBench, TheBoardsLoopTakesTheHingesHeadingErrorsOutOfAOneMinuteCapture) {
  HeadingBenchOptions o;
  o.clips = {kClip};
  o.seconds = 60;
  o.window_s = 15;
  o.work_dir = ::testing::TempDir();
  std::vector<HeadingCapture> captures;
  std::string error;
  ASSERT_TRUE(run_heading_bench(o, &captures, &error)) << error;
  ASSERT_EQ(captures.size(), 1u);
  const HeadingCapture& c = captures[0];
  EXPECT_NEAR(c.seconds, 60, 0.1);
  EXPECT_EQ(c.joints.size(), 17u);
  double on = 0, off = 0;
  int hinges = 0;
  for (const HeadingJoint& j : c.joints) {
    if (j.dof != 1) continue;
    ++hinges;
    EXPECT_LT(j.on_last, 1.5) << j.joint;
    EXPECT_LT(j.on_last, j.off_last) << j.joint;
    on += j.on_last;
    off += j.off_last;
    if (j.joint == "LeftLeg" || j.joint == "RightForeArm") {
      EXPECT_GE(j.recovery_on_s, 0.0) << j.joint;
      EXPECT_LT(j.recovery_on_s, 15.0) << j.joint;
    }
  }
  EXPECT_EQ(hinges, 4);
  EXPECT_LT(on, 0.2 * off);
  EXPECT_NE(heading_bench_json(o, captures).find("\"recovery_on_s\""), std::string::npos);
}

TEST(HeadingBench, AnUnknownBoardOrSegmentIsAnErrorBeforeAnythingRuns) {
  HeadingBenchOptions o;
  o.clips = {kClip};
  o.board = "no-such-board";
  std::vector<HeadingCapture> captures;
  std::string error;
  EXPECT_FALSE(run_heading_bench(o, &captures, &error));
  EXPECT_NE(error.find("no-such-board"), std::string::npos);
  o.board = "host";
  o.disturbed = {"LeftTail"};
  EXPECT_FALSE(run_heading_bench(o, &captures, &error));
  EXPECT_NE(error.find("LeftTail"), std::string::npos);
  EXPECT_TRUE(captures.empty());
}

}  // namespace
}  // namespace suitkf::simrun

// suitkf sim end to end on the host build of the boards' loop (board "host"): a real CMU walk
// through the simulated sensors, the Xbus byte stream, the device loop, the suit link, a
// LinkSession and a suitkf log, back into the clip's skeleton, against the clip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/simrun/simulation.hpp"

namespace suitkf::simrun {
namespace {

const std::string kClip = SUITKF_DATA_DIR "/mocap/cmu/02_01.bvh";  // a walk, 344 frames

SimOptions host_options(uint64_t seed, const std::string& log_name) {
  SimOptions o;
  o.input = kClip;
  o.board = "host";
  o.model = uniform_sensor_model(*log::find_topology("suit23"), sim::SensorModelParams{});
  std::string error;
  EXPECT_TRUE(set_suit_sensor_param("noise-deg", "2", &o.model, &error)) << error;
  o.seed = seed;
  // The boards' hinge constraints are the suit's anatomical axes; the CMU subject's knees and
  // elbows hinge 20 and 30 degrees off them (cmu31_joints.hpp), so at weight 1 the filter pulls
  // those joints off the truth (docs/sim.md). Weight 0 measures the filter itself.
  o.constraint_weight = 0;
  o.log_path = ::testing::TempDir() + log_name + std::to_string(::getpid()) + ".skflog";
  return o;
}

TEST(SimHost, FiltersARealClipThroughTheFirmwareLoopWithEveryFrameAccountedFor) {
  const SimOptions o = host_options(7, "sim_host_a");
  SimResult r;
  std::string error;
  ASSERT_TRUE(run_simulation(o, &r, &error)) << error;
  EXPECT_TRUE(r.started);
  // 343 frames at 120 Hz after the T-pose frame: 2.85 s, 285 frames at the board's 100 Hz.
  EXPECT_EQ(r.board_frames, 285);
  EXPECT_EQ(r.frames_received, r.board_frames);
  EXPECT_EQ(r.frames_held, 0);
  EXPECT_EQ(r.logged.stream.missed_frames, 0u);
  EXPECT_EQ(r.logged.stream.undecodable, 0u);
  EXPECT_EQ(r.logged.session.bad_frames, 0u);
  // Same skeleton, channel layout and frame count as the clip.
  ASSERT_EQ(r.out_clip.frame_count, r.input.clip.frame_count);
  ASSERT_EQ(r.out_clip.joints.size(), r.input.clip.joints.size());
  for (size_t j = 0; j < r.out_clip.joints.size(); ++j) {
    EXPECT_EQ(r.out_clip.joints[j].name, r.input.clip.joints[j].name);
    EXPECT_EQ(r.out_clip.joints[j].parent, r.input.clip.joints[j].parent);
    EXPECT_EQ(r.out_clip.joints[j].channels, r.input.clip.joints[j].channels);
  }
  // The figures cover the 17 sensed joints, and the filter beats its raw input at 2 degrees.
  EXPECT_EQ(r.figures.joints.size(), 17u);
  EXPECT_GT(r.figures.raw_rms_deg, 2.0);
  EXPECT_LT(r.figures.filtered_rms_deg, r.figures.raw_rms_deg);
  EXPECT_LT(r.figures.filtered.jitter_deg_s2, r.figures.raw.jitter_deg_s2);
  EXPECT_GT(r.figures.filtered.lag_frames, 0.0);
  EXPECT_TRUE(std::isfinite(r.figures.truth.foot_skate_m_s));
}

// --calibrate on sensors mounted 20 deg off their segments, at the boards' defaults (constraints
// on): the pose hold solves the mountings, the functional motion the clip's own hinge and
// two-axis axes (none of the simulator's knowledge reaches the device), and the output beats
// the raw sensors of a perfectly mounted suit.
TEST(SimHost, CalibrationSolvesTheMountingsAndFindsTheClipsOwnJointAxes) {
  SimOptions o = host_options(3, "sim_host_cal");
  o.constraint_weight = -1;  // the boards' defaults
  std::string error;
  SimOptions perfect = o;
  SimResult mounted_right;
  ASSERT_TRUE(run_simulation(perfect, &mounted_right, &error)) << error;
  ASSERT_TRUE(set_suit_sensor_param("mounting-deg", "20", &o.model, &error)) << error;
  o.calibrate = true;
  SimResult r;
  ASSERT_TRUE(run_simulation(o, &r, &error)) << error;
  EXPECT_TRUE(r.calibrated);
  EXPECT_EQ(r.commands_failed, 0) << "every SetJointAxis acked";
  ASSERT_GE(r.functional_joints.size(), 6u) << "knees, elbows, ankles";
  for (const FunctionalJoint& j : r.functional_joints) {
    ASSERT_EQ(j.fitted.outcome, calibration::AxisFitOutcome::kFitted) << j.segment;
    EXPECT_LT(j.axis_error_deg, 3.0) << j.segment;
  }
  EXPECT_EQ(r.frames_received, r.board_frames);
  EXPECT_GT(r.figures.raw_rms_deg, 15.0) << "the mountings are far off";
  EXPECT_LT(r.figures.filtered_rms_deg, mounted_right.figures.raw_rms_deg);
}

// The same walk with the wearer turned 150 deg about the vertical (the clip's root turned): a
// pose senses gravity only, so the facing must come from the functional motion's hinges
// (SetFacing) or every joint's axes would be turned by it.
TEST(SimHost, CalibrationFindsAWearerFacingFarFromTheModelsForward) {
  bvh::ParseResult walk = bvh::read_file(kClip);
  ASSERT_TRUE(walk.ok());
  const Eigen::Quaterniond turn(
      Eigen::AngleAxisd(150 * 3.14159265358979 / 180, Eigen::Vector3d::UnitY()));
  for (int f = 0; f < walk.clip.frame_count; ++f) {
    bvh::set_local_rotation(walk.clip, f, 0, turn * bvh::local_rotation(walk.clip, f, 0));
    bvh::set_root_position(walk.clip, f, turn * bvh::root_position(walk.clip, f));
  }
  SimOptions o = host_options(3, "sim_host_facing");
  o.input = ::testing::TempDir() + "sim_host_turned_walk.bvh";
  std::string error;
  ASSERT_TRUE(bvh::write_file(walk.clip, o.input, &error)) << error;
  o.constraint_weight = -1;  // the boards' defaults
  SimResult mounted_right;
  ASSERT_TRUE(run_simulation(o, &mounted_right, &error)) << error;
  ASSERT_TRUE(set_suit_sensor_param("mounting-deg", "20", &o.model, &error)) << error;
  o.calibrate = true;
  SimResult r;
  ASSERT_TRUE(run_simulation(o, &r, &error)) << error;
  EXPECT_TRUE(r.calibrated);
  EXPECT_EQ(r.commands_failed, 0) << "SetFacing and every SetJointAxis acked";
  EXPECT_GT(std::abs(r.facing_true_deg), 120.0);
  EXPECT_NEAR(r.facing_fitted_deg, r.facing_true_deg, 1.0);
  EXPECT_EQ(r.facing_hinges, 4);
  for (const FunctionalJoint& j : r.functional_joints) {
    ASSERT_EQ(j.fitted.outcome, calibration::AxisFitOutcome::kFitted) << j.segment;
    EXPECT_LT(j.axis_error_deg, 3.0) << j.segment;
  }
  EXPECT_LT(r.figures.filtered_rms_deg, mounted_right.figures.raw_rms_deg);
  std::remove(o.input.c_str());
}

TEST(SimHost, TheSameSeedGivesTheSameRunAndAnotherSeedAnother) {
  SimResult a, b, c;
  std::string error;
  ASSERT_TRUE(run_simulation(host_options(3, "sim_host_b"), &a, &error)) << error;
  ASSERT_TRUE(run_simulation(host_options(3, "sim_host_c"), &b, &error)) << error;
  ASSERT_TRUE(run_simulation(host_options(4, "sim_host_d"), &c, &error)) << error;
  EXPECT_EQ(a.out_clip.values, b.out_clip.values);
  EXPECT_EQ(a.figures.filtered_rms_deg, b.figures.filtered_rms_deg);
  EXPECT_NE(a.out_clip.values, c.out_clip.values);
}

TEST(SimHost, ABadBoardOrProtocolIsAnInputErrorBeforeAnythingRuns) {
  SimOptions o = host_options(1, "sim_host_e");
  o.board = "nonesuch";
  SimResult r;
  std::string error;
  EXPECT_FALSE(run_simulation(o, &r, &error));
  EXPECT_TRUE(r.bad_input);
  EXPECT_NE(error.find("nonesuch"), std::string::npos);
  o = host_options(1, "sim_host_f");
  o.board = "linux";  // without its program: a runtime failure that names it
  o.run.elf = "/nonexistent/suitkf-linux-board";
  EXPECT_FALSE(run_simulation(o, &r, &error));
  EXPECT_FALSE(r.bad_input);
  EXPECT_NE(error.find("suitkf-linux-board"), std::string::npos);
}

}  // namespace
}  // namespace suitkf::simrun

namespace suitkf::simrun {
namespace {

// The heading alignment (an experiment of board host, off on the boards) through the device loop:
// every sensor turned about the vertical by up to 30 deg, which the filter alone passes through (a
// knee 31 deg off); with the alignment the knees and elbows come back near the run without heading
// errors.
TEST(SimHost, TheHeadingAlignmentRemovesSensorHeadingErrorsAtTheHinges) {
  std::string error;
  const SimOptions clean = host_options(3, "sim_host_heading_clean");
  SimResult reference;
  ASSERT_TRUE(run_simulation(clean, &reference, &error)) << error;
  SimOptions o = host_options(3, "sim_host_heading");
  o.constraint_weight = -1;  // the boards' defaults
  ASSERT_TRUE(set_suit_sensor_param("heading-offset-deg", "30", &o.model, &error)) << error;
  SimResult off, on;
  ASSERT_TRUE(run_simulation(o, &off, &error)) << error;
  o.run.heading_alignment = true;
  ASSERT_TRUE(run_simulation(o, &on, &error)) << error;
  auto joint = [](const SimResult& r, const std::string& name) {
    for (const JointError& j : r.figures.joints)
      if (j.joint == name) return j.filtered_deg;
    ADD_FAILURE() << name;
    return 0.0;
  };
  double sum_on = 0, sum_off = 0;
  for (const char* hinge : {"LeftLeg", "RightLeg", "LeftForeArm", "RightForeArm"}) {
    EXPECT_LT(joint(on, hinge), 2.0 * joint(reference, hinge) + 0.5) << hinge;
    sum_on += joint(on, hinge);
    sum_off += joint(off, hinge);
  }
  EXPECT_LT(sum_on, 0.3 * sum_off) << "the offsets are drawn per sensor: some hinges' are small";
}

}  // namespace
}  // namespace suitkf::simrun

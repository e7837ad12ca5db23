// suitkf sim --board linux: the real suitkf-linux-board process on this host, its sensor bus a
// TCP socket the simulator serves the Xbus bytes on at the loop rate, its host link on TCP, logged
// through the same LinkSession as every board. On a short CMU clip with dropouts every frame must
// be logged, and the output must equal the host build's (the same loop in float; the Linux board
// runs it in double) within 0.05 deg.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cmath>
#include <string>

#include "short_clip_run.hpp"

namespace suitkf::simrun {
namespace {

SimOptions options(const std::string& board, const std::string& work) {
  SimOptions o = short_clip_options(board, work);
  o.constraint_weight = 0;
  o.run.elf = SUITKF_LINUX_BOARD;
  o.run.timeout_s = 30;
  // A real-time loop: on a loaded machine a board at normal priority misses sample deadlines
  // (the frame is then predicted, and the output is no longer the host board's).
  o.run.priority = ::geteuid() == 0 ? 20 : 0;
  return o;
}

TEST(SimLinux, TheLinuxBoardProcessLogsEveryFrameAndMatchesTheHostBuild) {
  char work[] = "/tmp/suitkf-siml-XXXXXX";
  ASSERT_NE(::mkdtemp(work), nullptr);
  SimResult linux_run, host;
  std::string error;
  ASSERT_TRUE(run_simulation(options("linux", work), &linux_run, &error)) << error;
  ASSERT_TRUE(run_simulation(options("host", work), &host, &error)) << error;
  EXPECT_EQ(linux_run.board_frames, 144);
  EXPECT_EQ(linux_run.frames_received, linux_run.board_frames) << linux_run.board.console;
  EXPECT_EQ(linux_run.frames_held, 0);
  EXPECT_EQ(linux_run.logged.stream.missed_frames, 0u);
  EXPECT_EQ(linux_run.logged.session.bad_frames, 0u);
  EXPECT_TRUE(linux_run.started);
  EXPECT_EQ(linux_run.commands_failed, 0);
  ASSERT_TRUE(linux_run.logged.stream.has_hello);
  EXPECT_EQ(linux_run.logged.stream.hello.frame_rate_hz, 100);
  EXPECT_EQ(linux_run.logged.stream.hello.segment_count, 23);
  EXPECT_GT(linux_run.model_dropouts, 0);
  ASSERT_EQ(linux_run.out_clip.frame_count, linux_run.input.clip.frame_count);
  const double max_deg = max_output_difference_deg(linux_run, host);
  std::printf("linux board vs host board: max %.4f deg; filtered RMS %.3f vs %.3f deg; %.1f s\n",
              max_deg, linux_run.figures.filtered_rms_deg, host.figures.filtered_rms_deg,
              linux_run.board.wall_s);
  EXPECT_LT(max_deg, 0.05);
  EXPECT_NEAR(linux_run.figures.filtered_rms_deg, host.figures.filtered_rms_deg, 0.01);
  for (const char* f : {"/linux.skflog", "/host.skflog"}) ::unlink((std::string(work) + f).c_str());
  ::rmdir(work);
}

// The calibration over the Linux board's TCP link (real time: the 8 s calibration session, then
// the clip's): the averaged pose hold and SetJointAxis give what the host build gives, up to when
// the hold begins (the commands reach the process some frames into the stream: another second of
// the pose is averaged; see sim_qemu_test.cpp).
TEST(SimLinux, TheCalibrationOnTheLinuxBoardMatchesTheHostBuild) {
  char work[] = "/tmp/suitkf-simlc-XXXXXX";
  ASSERT_NE(::mkdtemp(work), nullptr);
  SimOptions l = options("linux", work), h = options("host", work);
  std::string error;
  for (SimOptions* o : {&l, &h}) {
    ASSERT_TRUE(set_suit_sensor_param("mounting-deg", "20", &o->model, &error)) << error;
    o->calibrate = true;
    o->constraint_weight = -1;  // the boards' defaults
    o->run.timeout_s = 60;
  }
  SimResult linux_run, host;
  ASSERT_TRUE(run_simulation(l, &linux_run, &error)) << error;
  ASSERT_TRUE(run_simulation(h, &host, &error)) << error;
  EXPECT_TRUE(linux_run.calibrated);
  EXPECT_EQ(linux_run.commands_failed, 0);
  EXPECT_EQ(linux_run.frames_received, linux_run.board_frames);
  ASSERT_EQ(linux_run.functional_joints.size(), host.functional_joints.size());
  for (size_t k = 0; k < host.functional_joints.size(); ++k) {
    EXPECT_LT(linux_run.functional_joints[k].axis_error_deg, 3.0);
    EXPECT_NEAR(linux_run.functional_joints[k].axis_error_deg,
                host.functional_joints[k].axis_error_deg, 0.5);
  }
  EXPECT_LT(max_output_difference_deg(linux_run, host), 1.0);
  EXPECT_NEAR(linux_run.figures.filtered_rms_deg, host.figures.filtered_rms_deg, 0.05);
  for (const char* f :
       {"/linux.skflog", "/host.skflog", "/linux.skflog.calibration", "/host.skflog.calibration"})
    ::unlink((std::string(work) + f).c_str());
  ::rmdir(work);
}

TEST(SimLinux, AMissingBoardProgramIsARuntimeFailureThatNamesIt) {
  SimOptions o = options("linux", "/tmp");
  o.run.elf = "/nonexistent/suitkf-linux-board";
  o.log_path = "/tmp/suitkf-siml-missing-" + std::to_string(::getpid()) + ".skflog";
  SimResult r;
  std::string error;
  EXPECT_FALSE(run_simulation(o, &r, &error));
  EXPECT_FALSE(r.bad_input);
  EXPECT_NE(error.find("suitkf-linux-board"), std::string::npos) << error;
  ::unlink(o.log_path.c_str());
}

}  // namespace
}  // namespace suitkf::simrun

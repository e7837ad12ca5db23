// suitkf sim on the real Cortex-M4F image in qemu-system-arm, on a short real CMU clip (02_03,
// 144 board frames, 76 kB of Xbus at QEMU's ~10 kB/s): every frame arrives and is logged, and the
// image's output equals the host build's on the same bytes within the float tolerance of the
// firmware QEMU tests (0.01 deg, one Q14 step).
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
  o.run.elf = SUITKF_SIM_IMAGE;
  o.run.timeout_s = 100;
  return o;
}

TEST(SimQemu, TheImageInQemuLogsEveryFrameAndMatchesTheHostBuild) {
  char work[] = "/tmp/suitkf-simq-XXXXXX";
  ASSERT_NE(::mkdtemp(work), nullptr);
  SimResult qemu, host;
  std::string error;
  ASSERT_TRUE(run_simulation(options("mps2-an386", work), &qemu, &error)) << error;
  ASSERT_TRUE(run_simulation(options("host", work), &host, &error)) << error;
  EXPECT_EQ(qemu.board_frames, 144);
  EXPECT_EQ(qemu.frames_received, qemu.board_frames);
  EXPECT_EQ(qemu.logged.stream.missed_frames, 0u);
  EXPECT_EQ(qemu.logged.session.bad_frames, 0u);
  EXPECT_GT(qemu.model_dropouts, 0);
  ASSERT_EQ(qemu.out_clip.frame_count, qemu.input.clip.frame_count);
  EXPECT_LT(max_output_difference_deg(qemu, host), 0.01);
  EXPECT_NEAR(qemu.figures.filtered_rms_deg, host.figures.filtered_rms_deg, 0.01);
  for (const char* f : {"/mps2-an386.skflog", "/host.skflog", "/qemu-console.txt"})
    ::unlink((std::string(work) + f).c_str());
  ::rmdir(work);
}

// The calibration on the image: the averaged pose hold and SetJointAxis over the UART link give
// what the host build gives, up to when the hold begins. The host build serves CalibrateMounting
// at its first frame; QEMU's UART delivers it some frames later, more under load, so the image
// averages another second of the pose (other noise draws): measured 0.06 deg between the axes
// found and 0.16 deg between the outputs on a loaded machine, 0.00 on an idle one.
TEST(SimQemu, TheCalibrationInQemuMatchesTheHostBuild) {
  char work[] = "/tmp/suitkf-simqc-XXXXXX";
  ASSERT_NE(::mkdtemp(work), nullptr);
  SimResult qemu, host;
  std::string error;
  SimOptions q = options("mps2-an386", work), h = options("host", work);
  for (SimOptions* o : {&q, &h}) {
    ASSERT_TRUE(set_suit_sensor_param("mounting-deg", "20", &o->model, &error)) << error;
    o->calibrate = true;
    o->run.timeout_s = 200;
  }
  ASSERT_TRUE(run_simulation(q, &qemu, &error)) << error;
  ASSERT_TRUE(run_simulation(h, &host, &error)) << error;
  EXPECT_TRUE(qemu.calibrated);
  ASSERT_EQ(qemu.functional_joints.size(), host.functional_joints.size());
  for (size_t k = 0; k < qemu.functional_joints.size(); ++k) {
    EXPECT_LT(qemu.functional_joints[k].axis_error_deg, 3.0);
    EXPECT_NEAR(qemu.functional_joints[k].axis_error_deg, host.functional_joints[k].axis_error_deg,
                0.5);
  }
  EXPECT_LT(max_output_difference_deg(qemu, host), 1.0);
  EXPECT_NEAR(qemu.figures.filtered_rms_deg, host.figures.filtered_rms_deg, 0.05);
  for (const char* f : {"/mps2-an386.skflog", "/host.skflog", "/mps2-an386.skflog.calibration",
                        "/host.skflog.calibration", "/qemu-console.txt"})
    ::unlink((std::string(work) + f).c_str());
  ::rmdir(work);
}

}  // namespace
}  // namespace suitkf::simrun

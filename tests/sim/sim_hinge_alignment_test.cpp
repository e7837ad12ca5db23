// The CMU clips' knees and elbows hinge 20 and 30 deg off the suit's axes; sim::suit_retarget
// turns the suit's leg and arm frames so that each suit hinge sees an exact rotation about its own
// axis. Checked on the truth itself (off-axis rotation zero with the frame change, about 20 and
// 30 deg without it), and through the host build of the loop at the boards' default constraint
// weight 1: the knees and elbows come out better than the raw sensors, and the DOF violation
// below the raw one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "suitkf/sim/suit_retarget.hpp"
#include "suitkf/simrun/simulation.hpp"

namespace suitkf::sim {
namespace {

constexpr double kDeg = 180.0 / M_PI;

int segment(const log::KnownTopology& suit, const char* name) {
  for (int s = 0; s < suit.count; ++s) {
    if (std::strcmp(suit.segments[s].name, name) == 0) return s;
  }
  return -1;
}

// The largest rotation off `axis` (degrees) of `child` relative to its parent, over the clip.
double max_off_axis_deg(const bvh::Clip& clip, const SuitRetarget& map, const char* child,
                        const Eigen::Vector3d& axis) {
  const int c = segment(*map.suit, child);
  const int p = map.suit->segments[c].parent;
  double worst = 0;
  for (const std::vector<Eigen::Quaterniond>& f : suit_truth(clip, map)) {
    const Eigen::AngleAxisd aa(f[p].conjugate() * f[c]);
    const Eigen::Vector3d w = aa.axis() * aa.angle();
    worst = std::max(worst, (w - w.dot(axis) * axis).norm() * kDeg);
  }
  return worst;
}

TEST(SuitHinges, TheSuitsKneesAndElbowsSeeExactHingesAboutTheirOwnAxes) {
  bvh::ParseResult r = bvh::read_file(SUITKF_DATA_DIR "/mocap/cmu/02_01.bvh");
  ASSERT_TRUE(r.ok());
  SuitRetarget aligned, plain;
  std::string error;
  ASSERT_TRUE(retarget_to_suit23(r.clip, &aligned, &error)) << error;
  ASSERT_TRUE(retarget_to_suit23(r.clip, &plain, &error, false)) << error;
  const Eigen::Vector3d knee = Eigen::Vector3d::UnitX();  // suit23_joints.hpp
  const Eigen::Vector3d left_elbow = -Eigen::Vector3d::UnitY();
  EXPECT_LT(max_off_axis_deg(r.clip, aligned, "LeftLowerLeg", knee), 1e-3);
  EXPECT_LT(max_off_axis_deg(r.clip, aligned, "RightLowerLeg", knee), 1e-3);
  EXPECT_LT(max_off_axis_deg(r.clip, aligned, "LeftForeArm", left_elbow), 1e-3);
  EXPECT_GT(max_off_axis_deg(r.clip, plain, "LeftLowerLeg", knee), 10.0);
  EXPECT_GT(max_off_axis_deg(r.clip, plain, "LeftForeArm", left_elbow), 10.0);
}

TEST(SuitHinges, AtWeightOneTheKneesAndElbowsBeatTheRawSensors) {
  simrun::SimOptions o;
  o.input = SUITKF_DATA_DIR "/mocap/cmu/02_01.bvh";
  o.board = "host";
  o.model = simrun::uniform_sensor_model(*log::find_topology("suit23"), SensorModelParams{});
  std::string error;
  ASSERT_TRUE(simrun::set_suit_sensor_param("noise_deg", "2", &o.model, &error)) << error;
  o.constraint_weight = 1;
  o.log_path = ::testing::TempDir() + "sim_hinges.skflog";
  simrun::SimResult r;
  ASSERT_TRUE(simrun::run_simulation(o, &r, &error)) << error;
  int hinges = 0;
  for (const simrun::JointError& e : r.figures.joints) {
    if (e.joint == "LeftLeg" || e.joint == "RightLeg" || e.joint == "LeftForeArm" ||
        e.joint == "RightForeArm") {
      ++hinges;
      EXPECT_LT(e.filtered_deg, e.raw_deg) << e.joint;
    }
  }
  EXPECT_EQ(hinges, 4);
  EXPECT_LT(r.figures.filtered.dof_violation_deg, r.figures.raw.dof_violation_deg);
  std::remove(o.log_path.c_str());
}

}  // namespace
}  // namespace suitkf::sim

// A CMU clip onto the suit and back: the suit's segments see the clip's joints, and the clip
// rebuilt from them keeps its skeleton and reproduces every joint that carries a sensor.
#include "suitkf/sim/suit_retarget.hpp"

#include <gtest/gtest.h>

#include "suitkf/bvh/bvh_pose.hpp"

namespace suitkf::sim {
namespace {

bvh::Clip walk() {
  bvh::ParseResult r = bvh::read_file(std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh");
  EXPECT_TRUE(r.ok()) << r.error.message;
  return r.clip;
}

TEST(SuitRetarget, RoundTripKeepsTheSkeletonAndTheSensorJoints) {
  const bvh::Clip clip = walk();
  SuitRetarget map;
  std::string error;
  ASSERT_TRUE(retarget_to_suit23(clip, &map, &error)) << error;
  EXPECT_EQ(map.sensor_joints.size(), 17u);
  const auto truth = suit_truth(clip, map);
  ASSERT_EQ(static_cast<int>(truth.size()), clip.frame_count);
  ASSERT_EQ(truth[0].size(), 23u);

  std::vector<Eigen::Vector3d> root;
  for (int f = 0; f < clip.frame_count; ++f) root.push_back(bvh::root_position(clip, f) * 0.056444);
  const bvh::Clip back = suit_to_clip(clip, map, truth, root, 0.056444);
  ASSERT_EQ(back.frame_count, clip.frame_count);
  ASSERT_EQ(back.joints.size(), clip.joints.size());
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    EXPECT_EQ(back.joints[j].name, clip.joints[j].name);
    EXPECT_EQ(back.joints[j].channels, clip.joints[j].channels);
  }
  double worst = 0;
  for (int f = 0; f < clip.frame_count; f += 7) {
    const auto a = bvh::global_rotations(clip, f);
    const auto b = bvh::global_rotations(back, f);
    for (int j : map.sensor_joints) worst = std::max(worst, a[j].angularDistance(b[j]));
    EXPECT_LT((bvh::root_position(back, f) - bvh::root_position(clip, f)).norm(), 1e-9);
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(SuitRetarget, AClipWithoutTheCmuJointsIsAClearError) {
  bvh::Clip clip;
  clip.joints.push_back(bvh::Joint{"Root", -1, {}, {bvh::Channel::kZrotation}, 0, {}});
  SuitRetarget map;
  std::string error;
  EXPECT_FALSE(retarget_to_suit23(clip, &map, &error));
  EXPECT_NE(error.find("no joint 'Hips'"), std::string::npos) << error;
}

}  // namespace
}  // namespace suitkf::sim

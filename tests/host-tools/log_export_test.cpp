// Export of a logged pose stream: BVH that reads back to the logged rotations, and CSV.
#include "suitkf/log/log_export.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <sstream>

#include "suitkf/bvh/bvh_pose.hpp"

namespace suitkf::log {
namespace {

const KnownTopology& suit() {
  const KnownTopology* t = find_topology("suit23");
  EXPECT_NE(t, nullptr);
  return *t;
}

// Local rotation of segment i in frame f: a smooth, distinct rotation per segment.
Eigen::Quaterniond local_truth(int f, int i) {
  const double a = 0.02 * f + 0.1 * i;
  return Eigen::Quaterniond(Eigen::AngleAxisd(0.6 * std::sin(a), Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(0.4 * std::cos(a), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(0.3 * std::sin(2 * a), Eigen::Vector3d::UnitZ()));
}

TimedPose pose_for(int f, uint32_t sequence) {
  const KnownTopology& s = suit();
  std::vector<Eigen::Quaterniond> world(s.count);
  TimedPose t;
  t.pose.sequence = sequence;
  t.pose.timestamp_us = sequence * 4167ull;
  t.pose.segment_count = static_cast<uint8_t>(s.count);
  t.pose.root_position_mm[0] = 10 * f;
  t.pose.root_position_mm[1] = 950;
  t.pose.root_position_mm[2] = -3 * f;
  for (int i = 0; i < s.count; ++i) {
    const int p = s.segments[i].parent;
    world[i] = p < 0 ? local_truth(f, i) : world[p] * local_truth(f, i);
    const Eigen::Quaterniond& q = world[i];
    const double c[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int k = 0; k < 4; ++k) {
      t.pose.segments[i].q_world_segment_q14[k] = protocol::to_q14(static_cast<float>(c[k]));
    }
  }
  return t;
}

TEST(LogExport, BvhReadsBackToTheLoggedRotationsAndFillsGaps) {
  PoseStream stream;
  stream.has_hello = true;
  stream.hello.frame_rate_hz = 240;
  for (int f = 0; f < 60; ++f) {
    if (f == 20 || f == 21) continue;  // two frames the host missed
    stream.poses.push_back(pose_for(f, 1000 + f));
  }
  const BvhExport e = poses_to_bvh(stream, suit(), 0.0);
  EXPECT_EQ(e.filled_frames, 2);
  ASSERT_EQ(e.clip.frame_count, 60);
  EXPECT_NEAR(e.clip.frame_time_s, 1.0 / 240, 1e-12);

  const bvh::ParseResult back = bvh::parse(bvh::write(e.clip));
  ASSERT_TRUE(back.ok()) << back.error.message;
  ASSERT_EQ(static_cast<int>(back.clip.joints.size()), suit().count);
  double worst_deg = 0;
  for (int f = 0; f < 60; ++f) {
    const int truth_frame = (f == 20 || f == 21) ? 19 : f;  // gaps hold the last pose
    for (int i = 0; i < suit().count; ++i) {
      const Eigen::Quaterniond got = bvh::local_rotation(back.clip, f, i);
      worst_deg =
          std::max(worst_deg, got.angularDistance(local_truth(truth_frame, i)) * 180 / M_PI);
    }
    const Eigen::Vector3d root = bvh::root_position(back.clip, f);
    EXPECT_NEAR(root.x(), truth_frame * 1.0, 1e-9);  // 10 mm per frame -> 1 cm
    EXPECT_NEAR(root.y(), 95.0, 1e-9);
  }
  // Q14 quantisation of world quaternions, compounded down a chain of up to 7 joints.
  EXPECT_LT(worst_deg, 0.05);
}

TEST(LogExport, CsvHasOneRowPerReceivedFrameAndEveryColumn) {
  PoseStream stream;
  for (int f = 0; f < 5; ++f) stream.poses.push_back(pose_for(f, f));
  const std::string csv = poses_to_csv(stream, suit());
  std::istringstream in(csv);
  std::string line;
  int rows = 0;
  size_t header_columns = 0;
  while (std::getline(in, line)) {
    const size_t columns = std::count(line.begin(), line.end(), ',') + 1;
    if (rows == 0) {
      header_columns = columns;
      EXPECT_EQ(line.rfind("sequence,device_time_us,host_time_us,root_x_m", 0), 0u);
    } else {
      EXPECT_EQ(columns, header_columns) << line;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 6);
  EXPECT_EQ(header_columns, 6u + 5u * 23u);
}

TEST(LogExport, KnownTopologiesHaveDistinctFingerprints) {
  const KnownTopology* a = find_topology("suit23");
  const KnownTopology* b = find_topology("cmu31");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_NE(a->hash, b->hash);
  EXPECT_EQ(find_topology(a->hash), a);
  EXPECT_EQ(find_topology(0x12345678u), nullptr);
}

}  // namespace
}  // namespace suitkf::log

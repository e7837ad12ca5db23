// suitkf bench device on the host build of the boards' loop: the shipped defaults against the same
// loop at constraint weight 0 and the raw sensors, on the clips of two subjects the joint tables
// were not written for (CMU subjects 3 and 8), orientation only and with the gyro.
#include "suitkf/simrun/device_bench.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

namespace suitkf::simrun {
namespace {

TEST(DeviceBench, TheBoardsDefaultsNeverLoseToTheLoopWithoutConstraintsOnHeldOutSubjects) {
  DeviceBenchOptions o;
  o.clips = {SUITKF_DATA_DIR "/mocap/cmu/03_01.bvh", SUITKF_DATA_DIR "/mocap/cmu/08_02.bvh"};
  o.boards = {"host"};
  o.seed = 5;
  o.work_dir = ::testing::TempDir();
  std::vector<DeviceRow> rows;
  std::string error;
  ASSERT_TRUE(run_device_bench(o, &rows, &error)) << error;
  ASSERT_EQ(rows.size(), 4u);
  for (const DeviceRow& r : rows) {
    SCOPED_TRACE(r.clip + (r.gyro ? " gyro" : ""));
    EXPECT_EQ(r.frames_missed, 0);
    // The constraints never cost: before the worn-suit defaults they cost 1.7x (orientation
    // only) and 10x (gyro) on 08_02.
    EXPECT_LE(r.defaults_deg, r.weight0_deg);
    EXPECT_LT(r.defaults_deg, (r.gyro ? 0.55 : 0.95) * r.raw_deg);
    EXPECT_LT(r.dof_defaults_deg, 0.5 * r.dof_raw_deg);
    EXPECT_FALSE(r.worst_joint.empty());
  }
  const std::string table = device_bench_table(o, rows);
  EXPECT_NE(table.find("03_01    host"), std::string::npos) << table;
  const std::string json = device_bench_json(o, rows);
  EXPECT_EQ(json.front(), '{');
  EXPECT_NE(json.find("\"worst_joint\""), std::string::npos);
}

TEST(DeviceBench, AnUnknownBoardIsAnError) {
  DeviceBenchOptions o;
  o.clips = {SUITKF_DATA_DIR "/mocap/cmu/02_01.bvh"};
  o.boards = {"no-such-board"};
  std::vector<DeviceRow> rows;
  std::string error;
  EXPECT_FALSE(run_device_bench(o, &rows, &error));
  EXPECT_NE(error.find("no-such-board"), std::string::npos) << error;
}

}  // namespace
}  // namespace suitkf::simrun

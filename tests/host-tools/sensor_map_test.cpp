// The sensor map of a recording (io/sensor_map.hpp): its statements, its errors with their
// lines, and its resolution against a recording and a skeleton.
#include "suitkf/io/sensor_map.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace suitkf::io {
namespace {

SuitRecording two_sensors() {
  SuitRecording rec;
  LoadError err;
  EXPECT_TRUE(parse_suit_recording(
      "t,thigh.qw,thigh.qx,thigh.qy,thigh.qz,shin.qw,shin.qx,shin.qy,shin.qz\n0,1,0,0,0,1,0,0,0\n",
      &rec, &err))
      << err.message;
  return rec;
}

TEST(SensorMap, ReadsTopologyUpAndSensorsWithComments) {
  SensorMap map;
  LoadError err;
  ASSERT_TRUE(
      parse_sensor_map("# a lower-body suit\ntopology suit23\nup z  # Z up\n\n"
                       "sensor thigh LeftUpperLeg\nsensor shin LeftLowerLeg\n",
                       &map, &err))
      << err.message;
  EXPECT_EQ(map.topology, "suit23");
  EXPECT_EQ(map.up, 'z');
  ASSERT_EQ(map.sensors.size(), 2u);
  EXPECT_EQ(map.sensors[1].first, "shin");
  EXPECT_EQ(map.sensors[1].second, "LeftLowerLeg");

  std::vector<int> sensor_of_segment;
  std::string error;
  ASSERT_TRUE(resolve_sensor_map(map, two_sensors(), {"Pelvis", "LeftUpperLeg", "LeftLowerLeg"},
                                 &sensor_of_segment, &error))
      << error;
  EXPECT_EQ(sensor_of_segment, (std::vector<int>{-1, 0, 1}));
}

TEST(SensorMap, RefusesEveryBadLineWithItsNumber) {
  struct Case {
    const char* text;
    int line;
    const char* says;
  };
  for (const Case& c : {
           Case{"sensor a X\nsensor a Y\n", 2, "mapped twice"},
           Case{"sensor a X\nsensor b X\n", 2, "two sensors"},
           Case{"up w\nsensor a X\n", 1, "up takes x, y or z"},
           Case{"up y\nup z\nsensor a X\n", 2, "up given twice"},
           Case{"topology a\ntopology b\n", 2, "topology given twice"},
           Case{"sensor a\n", 1, "expected"},
           Case{"sensors a X\n", 1, "expected"},
           Case{"# nothing\n", 1, "no sensor lines"},
       }) {
    SensorMap map;
    LoadError err;
    EXPECT_FALSE(parse_sensor_map(c.text, &map, &err)) << c.text;
    EXPECT_EQ(err.line, c.line) << c.text;
    EXPECT_NE(err.message.find(c.says), std::string::npos) << c.text << ": " << err.message;
  }
  SensorMap map;
  LoadError err;
  EXPECT_FALSE(load_sensor_map("/nonexistent/suit.map", &map, &err));
  EXPECT_NE(err.message.find("cannot open"), std::string::npos);
}

TEST(SensorMap, RefusesASensorTheRecordingLacksAndASegmentTheSkeletonLacks) {
  std::vector<int> out;
  std::string error;
  SensorMap map;
  map.sensors = {{"thigh", "LeftUpperLeg"}, {"arm", "LeftUpperArm"}};
  EXPECT_FALSE(resolve_sensor_map(map, two_sensors(), {"LeftUpperLeg"}, &out, &error));
  EXPECT_NE(error.find("\"arm\" is not in the recording"), std::string::npos) << error;
  map.sensors = {{"thigh", "Tail"}};
  EXPECT_FALSE(resolve_sensor_map(map, two_sensors(), {"LeftUpperLeg"}, &out, &error));
  EXPECT_NE(error.find("\"Tail\" is not in suit23"), std::string::npos) << error;
}

TEST(SensorMap, TurnsEachUpAxisOntoTheModelsY) {
  for (char up : {'x', 'y', 'z'}) {
    double q[4];
    model_from_recording_world(up, q);
    const Eigen::Quaterniond r(q[0], q[1], q[2], q[3]);
    const Eigen::Vector3d axis = up == 'x'   ? Eigen::Vector3d::UnitX()
                                 : up == 'y' ? Eigen::Vector3d::UnitY()
                                             : Eigen::Vector3d::UnitZ();
    EXPECT_LT((r * axis - Eigen::Vector3d::UnitY()).norm(), 1e-12) << up;
    EXPECT_NEAR(r.norm(), 1.0, 1e-12);
  }
}

TEST(SensorMap, TheShippedMapOfDataSuitIsTheBuiltInOne) {
  SensorMap shipped;
  LoadError err;
  ASSERT_TRUE(load_sensor_map(SUITKF_DATA_DIR "/suit/qmt_fullbody_16imu.map", &shipped, &err))
      << err.message;
  const SensorMap builtin = qmt_sensor_map();
  EXPECT_EQ(shipped.topology, builtin.topology);
  EXPECT_EQ(shipped.up, builtin.up);
  EXPECT_EQ(shipped.sensors.size(), builtin.sensors.size());
  for (const auto& entry : builtin.sensors) {
    bool found = false;
    for (const auto& s : shipped.sensors) found = found || s == entry;
    EXPECT_TRUE(found) << entry.first;
  }
}

}  // namespace
}  // namespace suitkf::io

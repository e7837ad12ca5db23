// The suit's per-segment sensor model: a file with a global block and [Segment] sections, the
// command line's "name" and "Segment.name", and the file it writes back.
#include <gtest/gtest.h>

#include "suitkf/simrun/suit_sensor_model.hpp"

namespace suitkf::simrun {
namespace {

SuitSensorModel fresh() {
  return uniform_sensor_model(*log::find_topology("suit23"), sim::SensorModelParams{});
}

int segment(const char* name) {
  const log::KnownTopology* suit = log::find_topology("suit23");
  for (int s = 0; s < suit->count; ++s)
    if (std::string(suit->segments[s].name) == name) return s;
  return -1;
}

TEST(SuitSensorModel, SectionsOverrideTheGlobalBlockForTheirSegmentOnly) {
  SuitSensorModel m = fresh();
  std::string error;
  ASSERT_TRUE(
      parse_suit_sensor_model("noise_deg = 2\n[LeftHand]\nnoise-deg = 3 # noisier\n"
                              "dropout_rate_hz = 1\n",
                              &m, &error))
      << error;
  EXPECT_EQ(m.segment[segment("LeftHand")].noise_deg, 3.0);
  EXPECT_EQ(m.segment[segment("LeftHand")].dropout_rate_hz, 1.0);
  EXPECT_EQ(m.segment[segment("RightHand")].noise_deg, 2.0);
  EXPECT_EQ(m.segment[segment("RightHand")].dropout_rate_hz, 0.0);
  // The command line comes later and wins: everywhere, then for one segment.
  ASSERT_TRUE(set_suit_sensor_param("noise-deg", "1", &m, &error)) << error;
  ASSERT_TRUE(set_suit_sensor_param("Head.noise_deg", "4", &m, &error)) << error;
  EXPECT_EQ(m.segment[segment("LeftHand")].noise_deg, 1.0);
  EXPECT_EQ(m.segment[segment("Head")].noise_deg, 4.0);
}

TEST(SuitSensorModel, TheWrittenFileReadsBackToTheSameModel) {
  SuitSensorModel m = fresh();
  std::string error;
  ASSERT_TRUE(set_suit_sensor_param("LeftFoot.latency_s", "0.01", &m, &error)) << error;
  ASSERT_TRUE(set_suit_sensor_param("gyro", "true", &m, &error)) << error;
  SuitSensorModel back = fresh();
  ASSERT_TRUE(parse_suit_sensor_model(format_suit_sensor_model(m), &back, &error)) << error;
  EXPECT_EQ(format_suit_sensor_model(back), format_suit_sensor_model(m));
  EXPECT_EQ(back.segment[segment("LeftFoot")].latency_s, 0.01);
  EXPECT_TRUE(back.segment[segment("Pelvis")].gyro);
}

TEST(SuitSensorModel, BadLinesSegmentsAndValuesAreErrorsWithTheirLine) {
  SuitSensorModel m = fresh();
  std::string error;
  EXPECT_FALSE(parse_suit_sensor_model("noise_deg = 1\n[Tail]\n", &m, &error));
  EXPECT_EQ(error, "line 2: the suit has no segment 'Tail'");
  EXPECT_FALSE(parse_suit_sensor_model("noise_deg 1\n", &m, &error));
  EXPECT_EQ(error.rfind("line 1: ", 0), 0u);
  EXPECT_FALSE(set_suit_sensor_param("Tail.noise_deg", "1", &m, &error));
  EXPECT_FALSE(set_suit_sensor_param("noise_deg", "-1", &m, &error));
}

}  // namespace
}  // namespace suitkf::simrun

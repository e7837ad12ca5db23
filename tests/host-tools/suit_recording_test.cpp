// The suit-recording loader on the real data/suit recording (qmt toolbox, MIT; see its README)
// and on small malformed texts.
#include "suitkf/io/suit_recording.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "suitkf/estimator/topologies/suit23.hpp"

namespace suitkf::io {
namespace {

const std::string kRealFile = std::string(SUITKF_DATA_DIR) + "/suit/qmt_fullbody_16imu_100hz.csv";

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A header for one segment "a" and `rows` valid rows.
std::string small_text(int rows) {
  std::string t = "t,a.qw,a.qx,a.qy,a.qz,a.gyr_x,a.gyr_y,a.gyr_z,a.acc_x,a.acc_y,a.acc_z\n";
  for (int r = 0; r < rows; ++r) t += std::to_string(r) + ".0,1,0,0,0,0.1,0.2,0.3,0,0,9.81\n";
  return t;
}

TEST(SuitRecording, LoadsTheRealRecordingWith10000RowsOf16UnitQuaternions) {
  SuitRecording rec;
  LoadError err;
  ASSERT_TRUE(load_suit_recording(kRealFile, &rec, &err)) << err.line << ": " << err.message;
  EXPECT_EQ(rec.row_count(), 10000);
  EXPECT_EQ(rec.segment_count(), 16);
  ASSERT_EQ(rec.samples.size(), size_t(10000) * 16);
  EXPECT_EQ(rec.segment_names.front(), "foot_left");
  EXPECT_EQ(rec.segment_names.back(), "upper_arm_right");
  EXPECT_NEAR(rec.time_s.front(), 40.0, 1e-9);
  EXPECT_NEAR(rec.time_s.back(), 139.99, 1e-9);
  double max_norm_error = 0;
  for (const SuitRecording::Sample& s : rec.samples) {
    const double n = std::sqrt(s.q_wxyz[0] * s.q_wxyz[0] + s.q_wxyz[1] * s.q_wxyz[1] +
                               s.q_wxyz[2] * s.q_wxyz[2] + s.q_wxyz[3] * s.q_wxyz[3]);
    max_norm_error = std::max(max_norm_error, std::abs(n - 1.0));
  }
  EXPECT_LT(max_norm_error, 1e-3);
  // Accelerometers in m/s^2: the first sample (standing) is near gravity.
  const double* a = rec.at(0, 0).acc_m_s2;
  EXPECT_NEAR(std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), 9.81, 0.5);
}

TEST(SuitRecording, MapsEveryRecordedSegmentOntoADistinctSuit23SensorSegment) {
  SuitRecording rec;
  LoadError err;
  ASSERT_TRUE(load_suit_recording(kRealFile, &rec, &err)) << err.message;
  std::set<int> used;
  for (const std::string& name : rec.segment_names) {
    const int i = suit23_segment_for(name);
    ASSERT_GE(i, 0) << name;
    used.insert(i);
  }
  EXPECT_EQ(used.size(), 16u);
  auto name_of = [](const char* qmt) {
    const int i = suit23_segment_for(qmt);
    return i < 0 ? std::string("-") : std::string(topologies::kSuit23[i].name);
  };
  EXPECT_EQ(name_of("hip"), "Pelvis");
  EXPECT_EQ(name_of("lower_back"), "L3");
  EXPECT_EQ(name_of("upper_back"), "T8");
  EXPECT_EQ(name_of("head"), "Head");
  EXPECT_EQ(name_of("upper_arm_left"), "LeftUpperArm");
  EXPECT_EQ(name_of("forearm_right"), "RightForeArm");
  EXPECT_EQ(name_of("hand_left"), "LeftHand");
  EXPECT_EQ(name_of("upper_leg_right"), "RightUpperLeg");
  EXPECT_EQ(name_of("lower_leg_left"), "LeftLowerLeg");
  EXPECT_EQ(name_of("foot_right"), "RightFoot");
  EXPECT_EQ(suit23_segment_for("shoulder_left"), -1);
  EXPECT_EQ(suit23_segment_for(""), -1);
}

TEST(SuitRecording, ParsesFieldsIntoTheirSlotsWithCrlfAndBlankLines) {
  const std::string t =
      "t,b.acc_x,b.acc_y,b.acc_z,b.gyr_x,b.gyr_y,b.gyr_z,b.qw,b.qx,b.qy,b.qz\r\n"
      "0.5,7,8,9,4,5,6,0.1,0.2,0.3,0.4\r\n"
      "\r\n";
  SuitRecording rec;
  LoadError err;
  ASSERT_TRUE(parse_suit_recording(t, &rec, &err)) << err.line << ": " << err.message;
  ASSERT_EQ(rec.row_count(), 1);
  const SuitRecording::Sample& s = rec.at(0, 0);
  EXPECT_EQ(s.q_wxyz[0], 0.1);
  EXPECT_EQ(s.q_wxyz[3], 0.4);
  EXPECT_EQ(s.gyr_rad_s[0], 4);
  EXPECT_EQ(s.acc_m_s2[2], 9);
  EXPECT_EQ(rec.time_s[0], 0.5);
}

TEST(SuitRecording, RejectsATruncatedRowWithItsLineNumber) {
  std::string t = small_text(3);
  t += "3.0,1,0,0,0,0.1\n";  // line 5
  t += small_text(1).substr(t.find('\n') + 1);
  SuitRecording rec;
  LoadError err;
  EXPECT_FALSE(parse_suit_recording(t, &rec, &err));
  EXPECT_EQ(err.line, 5);
  EXPECT_NE(err.message.find("expected 11 fields, found 6"), std::string::npos) << err.message;
  EXPECT_EQ(rec.row_count(), 0);
  EXPECT_EQ(rec.segment_count(), 0);
}

TEST(SuitRecording, RejectsTheRealRecordingCutInTheMiddleOfItsLastRow) {
  std::string text = read_all(kRealFile);
  ASSERT_GT(text.size(), 1000u);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const size_t last_row = text.rfind('\n') + 1;
  text.resize(last_row + (text.size() - last_row) / 2);
  if (text.back() == ',') text.pop_back();
  SuitRecording rec;
  LoadError err;
  EXPECT_FALSE(parse_suit_recording(text, &rec, &err));
  EXPECT_EQ(err.line, 10001);  // header + 10000 rows
}

TEST(SuitRecording, RejectsBadNumbersWithTheirLineAndColumn) {
  for (const char* bad : {"abc", "1.0x", "nan", "inf", "", " ", "1e999", "--1"}) {
    std::string t = small_text(2);                                     // lines 1-3
    t += std::string("2.0,1,0,") + bad + ",0,0.1,0.2,0.3,0,0,9.81\n";  // line 4, column 4 (a.qy)
    SuitRecording rec;
    LoadError err;
    EXPECT_FALSE(parse_suit_recording(t, &rec, &err)) << bad;
    EXPECT_EQ(err.line, 4) << bad;
    EXPECT_NE(err.message.find("column 4 (a.qy)"), std::string::npos) << err.message;
  }
  SuitRecording rec;
  LoadError err;
  EXPECT_FALSE(parse_suit_recording(small_text(1) + "x,1,0,0,0,0,0,0,0,0,0\n", &rec, &err));
  EXPECT_EQ(err.line, 3);
}

// Orientation-only suits (many stream nothing else) and suits with a gyro but no accelerometer.
TEST(SuitRecording, TakesTheGyroAndTheAccelerometerAsOptionalTriples) {
  SuitRecording rec;
  LoadError err;
  ASSERT_TRUE(
      parse_suit_recording("t,a.qw,a.qx,a.qy,a.qz,b.qw,b.qx,b.qy,b.qz,b.gyr_x,b.gyr_y,b.gyr_z\n"
                           "0,1,0,0,0,0,1,0,0,0.5,0.25,0.125\n",
                           &rec, &err))
      << err.message;
  ASSERT_EQ(rec.segment_count(), 2);
  EXPECT_EQ(rec.has_gyro, (std::vector<uint8_t>{0, 1}));
  EXPECT_EQ(rec.has_acc, (std::vector<uint8_t>{0, 0}));
  EXPECT_EQ(rec.at(0, 0).gyr_rad_s[0], 0);
  EXPECT_EQ(rec.at(0, 1).q_wxyz[1], 1);
  EXPECT_EQ(rec.at(0, 1).gyr_rad_s[2], 0.125);
}

TEST(SuitRecording, RejectsBadHeaders) {
  SuitRecording rec;
  LoadError err;
  EXPECT_FALSE(parse_suit_recording("time,a.qw\n", &rec, &err));
  EXPECT_EQ(err.line, 1);
  EXPECT_FALSE(parse_suit_recording("t,a.qw,a.qx,a.qz\n", &rec, &err));  // a field missing
  EXPECT_EQ(err.line, 1);
  EXPECT_NE(err.message.find("lacks field qy"), std::string::npos) << err.message;
  EXPECT_FALSE(parse_suit_recording("t,a.qw,a.qx,a.qy,a.qz,a.gyr_x,a.gyr_y\n", &rec, &err));
  EXPECT_NE(err.message.find("only part of gyr_x,gyr_y,gyr_z"), std::string::npos) << err.message;
  EXPECT_FALSE(parse_suit_recording("t,a.qw,a.qw\n", &rec, &err));
  EXPECT_FALSE(parse_suit_recording("t,a.speed\n", &rec, &err));
  EXPECT_FALSE(parse_suit_recording("t,nodot\n", &rec, &err));
  EXPECT_FALSE(parse_suit_recording("", &rec, &err));
  EXPECT_FALSE(load_suit_recording("/nonexistent/suit.csv", &rec, &err));
  EXPECT_EQ(err.line, 0);
  EXPECT_NE(err.message.find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace suitkf::io

// The wearer's calibration from a recording (calibration/suit_calibration.hpp) on a synthetic
// suit whose truth is known: 16 sensors at random mountings on the suit23 skeleton, recorded
// in a Z-up world, the wearer facing 40 deg off the model's forward, standing in the N-pose and
// then bending knees and elbows. The pose gives each mounting up to the heading, the hinges give
// the heading, and the record, through its file, turns the recording back into the true joints.
#include "suitkf/calibration/suit_calibration.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "suitkf/edit/recording_clip.hpp"
#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/io/sensor_map.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/metrics/clip_rotations.hpp"

namespace suitkf::calibration {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
constexpr int kPoseRows = 100, kRows = 1300;
constexpr double kRateHz = 100, kFacingDeg = 40, kNoiseDeg = 0.3;

double angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b) / kDeg;
}

Eigen::Quaterniond q_of(const float q[4]) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

Eigen::Vector3d axis_of(const JointSpec& j) {
  return Eigen::Vector3d(j.axes[0][0], j.axes[0][1], j.axes[0][2]);
}

bool is_hinge_with_sensors(int seg, const std::vector<int>& sensor) {
  const int parent = topologies::kSuit23[seg].parent;
  return topologies::kSuit23Joints[seg].dof == 1 && sensor[seg] >= 0 && parent >= 0 &&
         sensor[parent] >= 0;
}

struct SyntheticSuit {
  io::SuitRecording recording;
  std::vector<int> sensor_of_segment;
  std::vector<Eigen::Quaterniond> mounting;            // true q_sensor_segment per segment
  std::vector<std::vector<Eigen::Quaterniond>> local;  // true joint rotations, rows x segments
  Eigen::Quaterniond q_model_recording;
};

// The motion about the pose of joint `seg` at time t: knees and elbows flex through 0..80 deg
// (each at its own rate, after the pose), every other joint wobbles a few degrees.
Eigen::Quaterniond joint_motion(int seg, double t, std::mt19937* rng, bool hinges_move) {
  if (t <= 0) return Eigen::Quaterniond::Identity();
  const JointSpec& j = topologies::kSuit23Joints[seg];
  if (j.dof == 1) {
    if (!hinges_move) return Eigen::Quaterniond::Identity();
    const double rate = 0.4 + 0.05 * seg;
    return Eigen::Quaterniond(
        Eigen::AngleAxisd(40 * kDeg * (1 - std::cos(2 * kPi * rate * t)), axis_of(j)));
  }
  (void)rng;
  const Eigen::Vector3d wobble(std::sin(1.3 * t + seg), std::sin(0.7 * t + 2 * seg),
                               std::sin(0.9 * t + 3 * seg));
  return Eigen::Quaterniond(Eigen::AngleAxisd(4 * kDeg * wobble.norm(), wobble.normalized()));
}

SyntheticSuit make_suit(bool hinges_move = true) {
  SyntheticSuit s;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0, 1);
  const firmware::SuitConfig suit = boards_suit();
  const io::SensorMap map = io::qmt_sensor_map();
  std::vector<std::string> names;
  for (int i = 0; i < suit.count; ++i) names.push_back(suit.segments[i].name);
  for (const auto& [sensor, segment] : map.sensors) s.recording.segment_names.push_back(sensor);
  s.recording.has_gyro.assign(s.recording.segment_names.size(), 0);
  s.recording.has_acc.assign(s.recording.segment_names.size(), 0);
  std::string error;
  EXPECT_TRUE(io::resolve_sensor_map(map, s.recording, names, &s.sensor_of_segment, &error));
  double q[4];
  io::model_from_recording_world(map.up, q);
  s.q_model_recording = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  for (int i = 0; i < suit.count; ++i)
    s.mounting.push_back(Eigen::Quaterniond(
        Eigen::AngleAxisd(kPi * std::abs(normal(rng)) / 2,
                          Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized())));
  const Eigen::Quaterniond facing(Eigen::AngleAxisd(kFacingDeg * kDeg, Eigen::Vector3d::UnitY()));
  const float(*pose)[4] = suit.n_pose;
  s.recording.samples.resize(size_t(kRows) * s.recording.segment_names.size());
  for (int row = 0; row < kRows; ++row) {
    const double t = (row - kPoseRows) / kRateHz;
    s.recording.time_s.push_back(row / kRateHz);
    std::vector<Eigen::Quaterniond> world(size_t(suit.count));
    std::vector<Eigen::Quaterniond> local(size_t(suit.count));
    for (int i = 0; i < suit.count; ++i) {
      const int p = suit.segments[i].parent;
      const Eigen::Quaterniond rest =
          p < 0 ? facing * q_of(pose[i]) : q_of(pose[p]).conjugate() * q_of(pose[i]);
      local[size_t(i)] = rest * joint_motion(i, t, &rng, hinges_move);
      world[size_t(i)] = p < 0 ? local[size_t(i)] : world[size_t(p)] * local[size_t(i)];
      const int sensor = s.sensor_of_segment[size_t(i)];
      if (sensor < 0) continue;
      const Eigen::Vector3d n(normal(rng), normal(rng), normal(rng));
      const Eigen::Quaterniond noise(
          Eigen::AngleAxisd(kNoiseDeg * kDeg * n.norm(), n.normalized()));
      const Eigen::Quaterniond q_rec = s.q_model_recording.conjugate() * world[size_t(i)] *
                                       s.mounting[size_t(i)].conjugate() * noise;
      double* out =
          s.recording.samples[size_t(row) * s.recording.segment_names.size() + sensor].q_wxyz;
      out[0] = q_rec.w();
      out[1] = q_rec.x();
      out[2] = q_rec.y();
      out[3] = q_rec.z();
    }
    s.local.push_back(local);
  }
  return s;
}

SuitCalibrationRequest request() {
  SuitCalibrationRequest r;
  r.pose_first = 0;
  r.pose_end = kPoseRows;
  r.functional_first = kPoseRows;
  return r;
}

TEST(SuitCalibration, RecoversTheMountingsTheWearersFacingAndTheHingeAxes) {
  const SyntheticSuit s = make_suit();
  const SuitCalibration c = calibrate_suit(s.recording, s.sensor_of_segment, boards_suit(),
                                           s.q_model_recording, request());
  ASSERT_TRUE(c.pose.ok()) << describe_calibration(c, boards_suit());
  EXPECT_EQ(c.heading_hinges, 4);
  EXPECT_NEAR(c.heading_deg, kFacingDeg, 1.0);
  for (const SegmentMounting& m : c.pose.mountings) {
    EXPECT_LT(angle_deg(m.q_sensor_segment, s.mounting[size_t(m.segment)]), 1.0)
        << topologies::kSuit23[m.segment].name;
    EXPECT_LT(angle_deg(q_of(c.record.mounting[m.segment]), s.mounting[size_t(m.segment)]), 1.0);
    EXPECT_LT(m.spread_deg, 1.0);
  }
  ASSERT_EQ(c.hinges.size(), 4u);  // both knees, both elbows
  for (const CalibratedHinge& h : c.hinges) {
    EXPECT_TRUE(h.used) << h.fit.segment;
    EXPECT_LT(h.from_table_deg, 1.5) << h.fit.segment;  // the truth is the table's axis
    EXPECT_LT(h.frames_disagree_deg, 1.5) << h.fit.segment;
    const Eigen::Vector3d recorded(c.record.axes[h.fit.segment_index][0][0],
                                   c.record.axes[h.fit.segment_index][0][1],
                                   c.record.axes[h.fit.segment_index][0][2]);
    EXPECT_GT(recorded.dot(axis_of(topologies::kSuit23Joints[h.fit.segment_index])),
              std::cos(1.5 * kDeg));
  }
}

// What the pose alone gives: without the hinges' heading the whole body is turned about the
// vertical, and every joint's axis with it.
TEST(SuitCalibration, WithoutExcitedHingesTheFacingIsUnknownAndSaidSo) {
  const SyntheticSuit s = make_suit(/*hinges_move=*/false);
  const SuitCalibration c = calibrate_suit(s.recording, s.sensor_of_segment, boards_suit(),
                                           s.q_model_recording, request());
  ASSERT_TRUE(c.pose.ok());
  EXPECT_EQ(c.heading_hinges, 0);
  EXPECT_EQ(c.heading_deg, 0);
  for (const CalibratedHinge& h : c.hinges) EXPECT_FALSE(h.used) << h.fit.segment;
  EXPECT_NE(describe_calibration(c, boards_suit()).find("no hinge fitted"), std::string::npos);
  for (int i = 0; i < topologies::kSuit23Count; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(c.record.axes[i][0][k], 0.0f);  // the device keeps its table
  const SegmentMounting& pelvis = c.pose.mountings[0];
  EXPECT_NEAR(angle_deg(pelvis.q_sensor_segment, s.mounting[0]), kFacingDeg, 1.0);
}

TEST(SuitCalibration, RefusesASensorThatMovedOrStayedSilentDuringThePose) {
  SyntheticSuit s = make_suit();
  const size_t n = s.recording.segment_names.size();
  const int moved = s.sensor_of_segment[size_t(topologies::kSuit23Count - 2)];  // LeftFoot
  const int silent = s.sensor_of_segment[0];                                    // Pelvis
  for (int row = 0; row < kPoseRows; ++row) {
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.5 * row * kDeg, Eigen::Vector3d::UnitX()));
    double* q = s.recording.samples[size_t(row) * n + size_t(moved)].q_wxyz;
    const Eigen::Quaterniond turned = Eigen::Quaterniond(q[0], q[1], q[2], q[3]) * turn;
    q[0] = turned.w();
    q[1] = turned.x();
    q[2] = turned.y();
    q[3] = turned.z();
    s.recording.samples[size_t(row) * n + size_t(silent)] = s.recording.samples[size_t(silent)];
  }
  const SuitCalibration c = calibrate_suit(s.recording, s.sensor_of_segment, boards_suit(),
                                           s.q_model_recording, request());
  EXPECT_FALSE(c.pose.ok());
  const std::string text = describe_calibration(c, boards_suit());
  int refused = 0;
  for (const SegmentMounting& m : c.pose.mountings) {
    if (m.ok) continue;
    ++refused;
    if (m.sensor == moved) EXPECT_NE(m.reason.find("moved during the pose"), std::string::npos);
    if (m.sensor == silent) EXPECT_NE(m.reason.find("silent"), std::string::npos);
  }
  EXPECT_EQ(refused, 2) << text;
  SuitCalibrationRequest few = request();
  few.pose_end = 5;
  EXPECT_FALSE(
      calibrate_suit(s.recording, s.sensor_of_segment, boards_suit(), s.q_model_recording, few)
          .pose.error.empty());
}

TEST(SuitCalibration, TheFileRoundTripsAndTurnsTheRecordingIntoTheTrueJoints) {
  const SyntheticSuit s = make_suit();
  const SuitCalibration c = calibrate_suit(s.recording, s.sensor_of_segment, boards_suit(),
                                           s.q_model_recording, request());
  ASSERT_TRUE(c.pose.ok());
  const std::string path = testing::TempDir() + "suit_calibration_test.skcal";
  std::string error;
  ASSERT_TRUE(write_calibration_file(path, c.record, &error)) << error;
  firmware::CalibrationRecord back;
  ASSERT_TRUE(read_calibration_file(path, boards_suit().topology_hash, &back, &error)) << error;

  edit::RecordingOnSuit on;
  on.recording = &s.recording;
  on.sensor_of_segment = s.sensor_of_segment;
  on.suit = log::find_topology("suit23");
  on.q_model_recording = s.q_model_recording;
  bvh::Clip uncalibrated, calibrated;
  ASSERT_TRUE(edit::recording_to_clip(on, &uncalibrated, &error)) << error;
  on.calibration = &back;
  ASSERT_TRUE(edit::recording_to_clip(on, &calibrated, &error)) << error;
  EXPECT_NEAR(calibrated.frame_time_s, 1 / kRateHz, 1e-9);
  const metrics::QuatSeq raw = metrics::clip_local_rotations(uncalibrated);
  const metrics::QuatSeq fixed = metrics::clip_local_rotations(calibrated);
  const int n = topologies::kSuit23Count;
  for (int seg = 1; seg < n; ++seg) {
    if (!is_hinge_with_sensors(seg, s.sensor_of_segment)) continue;
    double sq_raw = 0, sq_fixed = 0;
    for (int row = kPoseRows; row < kRows; ++row) {
      const Quat<double>& a = fixed[size_t(row) * n + seg];
      const Quat<double>& b = raw[size_t(row) * n + seg];
      const Eigen::Quaterniond truth = s.local[size_t(row)][size_t(seg)];
      const double e1 = angle_deg(Eigen::Quaterniond(a[0], a[1], a[2], a[3]), truth);
      const double e0 = angle_deg(Eigen::Quaterniond(b[0], b[1], b[2], b[3]), truth);
      sq_fixed += e1 * e1;
      sq_raw += e0 * e0;
    }
    const double rms_fixed = std::sqrt(sq_fixed / (kRows - kPoseRows));
    const double rms_raw = std::sqrt(sq_raw / (kRows - kPoseRows));
    EXPECT_LT(rms_fixed, 1.5) << topologies::kSuit23[seg].name;
    EXPECT_GT(rms_raw, 10.0) << topologies::kSuit23[seg].name;  // the mountings are random
  }
}

TEST(SuitCalibration, AFileForAnotherSuitOrCorruptOrTruncatedIsRefusedWithItsReason) {
  const SyntheticSuit s = make_suit();
  const SuitCalibration c = calibrate_suit(s.recording, s.sensor_of_segment, boards_suit(),
                                           s.q_model_recording, request());
  const std::string path = testing::TempDir() + "suit_calibration_bad.skcal";
  std::string error;
  ASSERT_TRUE(write_calibration_file(path, c.record, &error));
  firmware::CalibrationRecord back;
  EXPECT_FALSE(read_calibration_file(path, boards_suit().topology_hash ^ 1u, &back, &error));
  EXPECT_NE(error.find("another suit"), std::string::npos) << error;

  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  auto write = [&](const std::string& b) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << b;
  };
  std::string flipped = bytes;
  flipped[40] = char(flipped[40] ^ 0x10);
  write(flipped);
  EXPECT_FALSE(read_calibration_file(path, boards_suit().topology_hash, &back, &error));
  EXPECT_NE(error.find("corrupt"), std::string::npos) << error;
  write(bytes.substr(0, bytes.size() / 2));
  EXPECT_FALSE(read_calibration_file(path, boards_suit().topology_hash, &back, &error));
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  write(bytes + "x");
  EXPECT_FALSE(read_calibration_file(path, boards_suit().topology_hash, &back, &error));
  EXPECT_NE(error.find("bytes after"), std::string::npos) << error;
  EXPECT_FALSE(read_calibration_file("/nonexistent/x.skcal", 0, &back, &error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

}  // namespace
}  // namespace suitkf::calibration

// suitkf sim on the real suit recording (data/suit) instead of a clip: rows 1000..1299 mapped onto
// the suit (io::suit23_segment_for, as the firmware's QEMU tests do), through the sensor model
// without added noise, into the host build of the boards' loop. There is no ground truth: every
// frame must be logged, the two shoulder sensors (no data) must stay silent, the output must be
// in the suit's skeleton at the board's frames, the filter must be smoother than its input, and
// the report must say that error figures need a clip.
#include <gtest/gtest.h>
#include <unistd.h>

#include <string>

#include "suitkf/simrun/sim_report.hpp"
#include "suitkf/simrun/simulation.hpp"

namespace suitkf::simrun {
namespace {

constexpr const char* kRecording = SUITKF_DATA_DIR "/suit/qmt_fullbody_16imu_100hz.csv";

SimOptions recording_options(const std::string& name) {
  SimOptions o;
  o.input = kRecording;
  o.board = "host";
  sim::SensorModelParams none;
  none.noise_deg = 0;
  o.model = uniform_sensor_model(*log::find_topology("suit23"), none);
  o.first_frame = 1000;
  o.frames = 300;
  o.constraint_weight = 0;
  o.log_path = ::testing::TempDir() + name + ".skflog";
  return o;
}

TEST(SimRecording, TheSuitRecordingRunsThroughTheFirmwareWithoutGroundTruth) {
  const SimOptions o = recording_options("sim_recording_a");
  SimResult r;
  std::string error;
  ASSERT_TRUE(run_simulation(o, &r, &error)) << error;
  EXPECT_TRUE(r.input.recording);
  EXPECT_EQ(r.board_frames, 300);
  EXPECT_EQ(r.frames_received, 300);
  EXPECT_EQ(r.frames_held, 0);
  EXPECT_EQ(r.logged.stream.missed_frames, 0u);
  EXPECT_TRUE(r.started);
  // 15 of the 16 IMUs sit on suit sensors (lower_back is on L3, which has none); the two
  // shoulder sensors have no data.
  EXPECT_EQ(r.sensor_messages, 300 * 15);
  const log::KnownTopology& suit = *o.model.suit;
  int recorded = 0;
  for (int s = 0; s < suit.count; ++s) recorded += r.input.recorded[s];
  EXPECT_EQ(recorded, 15);
  const protocol::PoseFrame& last = r.logged.stream.poses.back().pose;
  for (int s = 0; s < suit.count; ++s) {
    if (suit.segments[s].has_sensor && !r.input.recorded[s]) {
      EXPECT_NE(last.segments[s].status, protocol::SegmentStatus::kFresh) << suit.segments[s].name;
    }
  }
  // OUT.bvh: the suit's skeleton, one frame per board frame.
  EXPECT_EQ(r.out_clip.joints.size(), static_cast<size_t>(suit.count));
  EXPECT_EQ(r.out_clip.joints[0].name, suit.segments[0].name);
  EXPECT_EQ(r.out_clip.frame_count, 300);
  EXPECT_EQ(r.raw_clip.frame_count, 300);
  const RecordingFigures& f = r.recording_figures;
  EXPECT_EQ(f.frames, 300);
  EXPECT_EQ(f.segments.size(), 15u);
  EXPECT_GT(f.raw_jitter_deg_s2, 0);
  EXPECT_LT(f.filtered_jitter_deg_s2, f.raw_jitter_deg_s2);
  EXPECT_GE(f.raw_dof_violation_deg, 0);
  std::printf("%s", report_table(o, r).c_str());
  const std::string json = report_json(o, r);
  EXPECT_NE(json.find("\"ground_truth\": false"), std::string::npos);
  EXPECT_NE(json.find("need a clip"), std::string::npos);
  EXPECT_EQ(json.find("joint_angle_rms_deg"), std::string::npos);
  EXPECT_NE(report_table(o, r).find("no ground truth"), std::string::npos);
  ::unlink(o.log_path.c_str());
}

TEST(SimRecording, RowsOutsideTheRecordingAreAnInputError) {
  SimOptions o = recording_options("sim_recording_b");
  o.first_frame = 100000000;
  SimResult r;
  std::string error;
  EXPECT_FALSE(run_simulation(o, &r, &error));
  EXPECT_TRUE(r.bad_input);
  EXPECT_NE(error.find("rows"), std::string::npos) << error;
}

}  // namespace
}  // namespace suitkf::simrun

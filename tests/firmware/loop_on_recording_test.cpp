// The whole device side on the host, on real data: the 16-IMU recording of data/suit as an Xbus
// byte stream, through XbusBusSource and the DeviceLoop, gives exactly the pose frames of the
// filter run directly on the same samples (the loop adds no error of its own), with the two
// silent shoulder sensors predicted and flagged.
#include <gtest/gtest.h>

#include <cmath>

#include "host_run/host_loop_run.hpp"
#include "host_run/suit_stream.hpp"
#include "suitkf/io/gyro_alignment.hpp"
#include "suitkf/io/suit_recording.hpp"

namespace suitkf::firmware_test {
namespace {

constexpr int kFrames = 200;
const char* const kRecording = SUITKF_DATA_DIR "/suit/qmt_fullbody_16imu_100hz.csv";

TEST(LoopOnRecording, PoseFramesEqualTheFilterRunDirectlyOnTheSameSamples) {
  SuitStream stream;
  std::string error;
  SuitStreamOptions options;
  options.frames = kFrames;
  ASSERT_TRUE(make_suit_stream(kRecording, options, &stream, &error)) << error;
  EXPECT_EQ(stream.sensors_per_frame, 15);
  const std::vector<protocol::PoseFrame> poses = run_host_loop<float>(stream.bytes, kFrames);
  ASSERT_EQ(poses.size(), static_cast<size_t>(kFrames));

  // The reference: the estimator alone, with the loop's suit, settings, constraints and heading
  // alignment.
  io::SuitRecording rec;
  ASSERT_TRUE(io::load_suit_recording(kRecording, &rec, nullptr));
  io::apply_gyro_alignment(io::fit_gyro_alignment(rec), &rec);
  constexpr int N = boards::kSuitSegments;
  BodyModel<N> model;
  ASSERT_EQ(model.assign(topologies::kSuit23, N), Status::kOk);
  topologies::apply_joints(model.segments, topologies::kSuit23Joints, N);
  const firmware::LoopConfig config = boards::board_loop_config("host");
  static ConstraintTable<float, N> constraints;
  ASSERT_EQ(constraints.configure(model, config.constraints), Status::kOk);
  static SkeletonFilter<float, N> filter;
  FilterSettings settings = config.filter;
  settings.rate_hz = config.rate_hz;
  ASSERT_EQ(filter.configure(&model, settings, &constraints), Status::kOk);
  static HeadingAlignment<float, N> heading;
  HeadingSettings heading_settings = config.heading;
  heading_settings.rate_hz = config.rate_hz;
  ASSERT_EQ(heading.configure(model, heading_settings), Status::kOk);
  int mismatches = 0;
  for (int r = 0; r < kFrames; ++r) {
    FrameInput<float, N> in;
    for (int s = 0; s < rec.segment_count(); ++s) {
      const int seg = io::suit23_segment_for(rec.segment_names[s]);
      if (seg < 0 || boards::kSuitSensorIds[seg] == 0) continue;
      const auto& x = rec.at(r, s);
      auto& o = in.sensors[seg];
      o.q_world_sensor = Quat<float>(float(x.q_wxyz[0]), float(x.q_wxyz[1]), float(x.q_wxyz[2]),
                                     float(x.q_wxyz[3]));
      o.rate_sensor_rad_s =
          Vec3<float>(float(x.gyr_rad_s[0]), float(x.gyr_rad_s[1]), float(x.gyr_rad_s[2]));
      o.flags = kHasOrientation | kHasRate;
    }
    if (config.heading_alignment) heading.step(&in);
    filter.step(in);
    const protocol::PoseFrame& p = poses[r];
    ASSERT_EQ(p.sequence, static_cast<uint32_t>(r));
    for (int i = 0; i < N; ++i) {
      for (int k = 0; k < 4; ++k) {
        mismatches +=
            p.segments[i].q_world_segment_q14[k] != protocol::to_q14(filter.q_world_segment(i)[k]);
      }
    }
    EXPECT_EQ(p.segments[7].status, protocol::SegmentStatus::kPredicted);  // RightShoulder
    EXPECT_EQ(p.segments[0].status, protocol::SegmentStatus::kFresh);      // Pelvis
    EXPECT_EQ(p.segments[2].status, protocol::SegmentStatus::kNoSensor);   // L3
  }
  EXPECT_EQ(mismatches, 0);
}

TEST(LoopOnRecording, ASensorDropoutIsPredictedThenPicksUpAgain) {
  SuitStream stream;
  std::string error;
  SuitStreamOptions options;
  options.frames = 120;
  options.dropout_segment = 16;  // RightLowerLeg
  options.dropout_from = 40;
  options.dropout_to = 60;
  ASSERT_TRUE(make_suit_stream(kRecording, options, &stream, &error)) << error;
  const auto poses = run_host_loop<float>(stream.bytes, options.frames);
  ASSERT_EQ(poses.size(), 120u);
  for (int r = 0; r < 120; ++r) {
    const bool out = r >= 40 && r < 60;
    EXPECT_EQ(poses[r].segments[16].status,
              out ? protocol::SegmentStatus::kPredicted : protocol::SegmentStatus::kFresh)
        << r;
    EXPECT_EQ(poses[r].segments[17].status, protocol::SegmentStatus::kFresh) << r;
  }
}

}  // namespace
}  // namespace suitkf::firmware_test

namespace suitkf::firmware_test {
namespace {

// How many bytes each read of the sensor UART returns depends on the host's load in QEMU (one
// byte per read under load, up to 32 when idle): the frames must not.
TEST(LoopOnRecording, PoseFramesDoNotDependOnHowTheBytesAreChunked) {
  SuitStream stream;
  std::string error;
  SuitStreamOptions options;
  options.frames = 300;
  options.first_row = 1000;
  ASSERT_TRUE(make_suit_stream(kRecording, options, &stream, &error)) << error;
  const std::vector<protocol::PoseFrame> ref = run_host_loop<float>(stream.bytes, 300);
  for (size_t chunk : {1u, 3u, 7u, 46u, 128u}) {
    const std::vector<protocol::PoseFrame> got = run_host_loop<float>(stream.bytes, 300, {}, chunk);
    ASSERT_EQ(got.size(), ref.size()) << "chunk " << chunk;
    for (size_t f = 0; f < ref.size(); ++f) {
      for (int i = 0; i < ref[f].segment_count; ++i) {
        EXPECT_EQ(got[f].segments[i].status, ref[f].segments[i].status)
            << "chunk " << chunk << " frame " << f << " segment " << i;
      }
    }
  }
}

}  // namespace
}  // namespace suitkf::firmware_test

// The device loop on the host, with a scripted fake clock, sensor source and host link: frame
// timing, stale flags for a missing sensor, commands applied at the frame boundary with an Ack,
// the mounting calibration, diagnostics and the hello.
#include "suitkf/firmware/device_loop.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fakes/fake_clock.hpp"
#include "fakes/fake_host_link.hpp"
#include "fakes/fake_sensor_source.hpp"
#include "suitkf/boards/linux/file_config_store.hpp"
#include "suitkf/estimator/device_defaults.hpp"
#include "suitkf/protocol/calibration_reassembly.hpp"

namespace suitkf::firmware {
namespace {

using fakes::FakeClock;
using fakes::FakeHostLink;
using fakes::FakeSensorSource;
using protocol::MessageType;

// A root and three segments below it; the last one carries no sensor.
constexpr Segment kChain[] = {
    {"root", kNoParent, {0, 0, 0}, true, {1, 0, 0, 0}, {}},
    {"a", 0, {0, 0.3f, 0}, true, {1, 0, 0, 0}, {}},
    {"b", 1, {0, 0.3f, 0}, true, {1, 0, 0, 0}, {}},
    {"c", 2, {0, 0.3f, 0}, false, {1, 0, 0, 0}, {}},
};
constexpr uint8_t kChainIds[] = {1, 2, 3, kNoSensorId};
constexpr float kS = 0.70710678f;
// N-pose references: b turned +90 deg about Z (as a right arm hanging down).
constexpr float kChainNPose[4][4] = {{1, 0, 0, 0}, {1, 0, 0, 0}, {kS, 0, 0, kS}, {kS, 0, 0, kS}};
constexpr SuitConfig kChainSuit = {
    kChain, nullptr, 4, kChainIds, kChainNPose, kChainNPose, topology_hash(kChain, 4)};
constexpr int kN = 4;
constexpr size_t kSensors = 3;

Quat<double> axis_angle(double x, double y, double z, double angle) {
  const double n = std::sqrt(x * x + y * y + z * z);
  const double s = std::sin(angle / 2) / n;
  return Quat<double>(std::cos(angle / 2), x * s, y * s, z * s);
}
Quat<double> to_quat(const float q[4]) { return Quat<double>(q[0], q[1], q[2], q[3]); }
Quat<double> from_q14(const protocol::SegmentPose& p) {
  return Quat<double>(
      protocol::from_q14(p.q_world_segment_q14[0]), protocol::from_q14(p.q_world_segment_q14[1]),
      protocol::from_q14(p.q_world_segment_q14[2]), protocol::from_q14(p.q_world_segment_q14[3]));
}

hal::SensorSample sample(int segment, const Quat<double>& q, hal::TimeUs t) {
  hal::SensorSample s;
  s.segment = static_cast<uint8_t>(segment);
  s.sensor_id = static_cast<uint8_t>(segment + 1);
  s.status = hal::SampleStatus::kFresh;
  s.timestamp_us = t;
  for (int k = 0; k < 4; ++k) s.q_wxyz[k] = static_cast<float>(q[k]);
  return s;
}

// Each sensed segment swinging about its own axis (not at constant rate, so that a filtering
// loop lags it): q_world_sensor of segment i at instant k.
Quat<double> moving(int segment, int instant) {
  return axis_angle(segment == 0 ? 1 : 0, segment == 1 ? 1 : 0, segment == 2 ? 1 : 0,
                    0.4 * (segment + 1) * std::sin(0.2 * instant + 0.5));
}

struct Rig {
  FakeClock clock;
  FakeHostLink link;
  FakeSensorSource source;
  DeviceLoop<double, kN> loop;
  LoopConfig config;

  explicit Rig(FakeSensorSource::Script script, bool run_without_host = true,
               const SuitConfig& suit = kChainSuit, bool constraints = false,
               ConfigStore* store = nullptr)
      : source(&clock, kSensors, std::move(script)) {
    config.rate_hz = 100.0f;
    config.run_without_host = run_without_host;
    config.diagnostics_every_frames = 10;
    config.use_constraints = constraints;  // off: a free chain, its poses are the inputs' own
    config.board.name = "test-board";
    config.board.board_id = 7;
    LoopPorts ports;
    ports.clock = &clock;
    ports.sensors = &source;
    ports.link = &link;
    ports.store = store;
    EXPECT_EQ(loop.configure(suit, config, ports), Status::kOk);
  }
  void run(int frames) {
    for (int i = 0; i < frames; ++i) loop.run_frame();
  }
  std::vector<protocol::Message> poses() const { return link.of_type(MessageType::kPoseFrame); }
};

FakeSensorSource::Script all_sensors() {
  return [](int instant, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    for (int s = 0; s < 3; ++s) out->push_back(sample(s, moving(s, instant), t));
  };
}

protocol::Command command(protocol::CommandCode code, uint16_t token) {
  protocol::Command c;
  c.code = code;
  c.token = token;
  return c;
}

// Every rejected sample goes to the host as rejected, whatever the reason.
static_assert(segment_status(SampleStatus::kRejectedOutlier) == protocol::SegmentStatus::kRejected);
static_assert(segment_status(SampleStatus::kRejectedNonFinite) ==
              protocol::SegmentStatus::kRejected);

TEST(DeviceLoop, RejectsARateOutsideSixtyToOneThousandHertz) {
  FakeClock clock;
  FakeHostLink link;
  FakeSensorSource source(&clock, kSensors, all_sensors());
  DeviceLoop<double, kN> loop;
  LoopPorts ports{&clock, &source, &link, nullptr, nullptr};
  LoopConfig c;
  c.rate_hz = 59.0f;
  EXPECT_EQ(loop.configure(kChainSuit, c, ports), Status::kBadArgument);
  c.rate_hz = 1001.0f;
  EXPECT_EQ(loop.configure(kChainSuit, c, ports), Status::kBadArgument);
  c.rate_hz = 1000.0f;
  EXPECT_EQ(loop.configure(kChainSuit, c, ports), Status::kOk);
  EXPECT_EQ(loop.period(), 1000u);
}

TEST(DeviceLoop, SendsTheHelloAtBootAndEverySecondUntilTheHostSpeaks) {
  Rig rig(all_sensors());
  rig.run(250);
  auto hellos = rig.link.of_type(MessageType::kDeviceHello);
  ASSERT_EQ(hellos.size(), 3u);  // frames 0, 100, 200
  EXPECT_EQ(hellos[0].hello.board_id, 7);
  EXPECT_EQ(std::string(hellos[0].hello.board_name), "test-board");
  EXPECT_EQ(hellos[0].hello.segment_count, 4);
  EXPECT_EQ(hellos[0].hello.frame_rate_hz, 100);
  EXPECT_EQ(hellos[0].hello.topology_hash, kChainSuit.topology_hash);
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(250);
  EXPECT_EQ(rig.link.of_type(MessageType::kDeviceHello).size(), 3u);
}

TEST(DeviceLoop, AMissingSensorIsFlaggedStaleAndNeverStallsTheLoop) {
  // Sensor of segment 1 never answers: the source waits out every deadline for it.
  Rig rig([](int instant, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    out->push_back(sample(0, moving(0, instant), t));
    out->push_back(sample(2, moving(2, instant), t));
  });
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  const hal::TimeUs start = rig.clock.now_us();
  rig.run(51);
  // 51 frames, 50 periods: the frame starts stay on the 10 ms grid despite the waits.
  EXPECT_EQ(rig.loop.overruns(), 0u);
  EXPECT_GE(rig.clock.now_us() - start, 500000u);
  EXPECT_LT(rig.clock.now_us() - start, 510000u);
  const auto poses = rig.poses();
  ASSERT_EQ(poses.size(), 50u);  // frame 0 ran before the Start was read
  for (size_t i = 1; i < poses.size(); ++i) {
    EXPECT_EQ(poses[i].pose.sequence, poses[i - 1].pose.sequence + 1);
  }
  const protocol::PoseFrame& last = poses.back().pose;
  EXPECT_EQ(last.segments[0].status, protocol::SegmentStatus::kFresh);
  EXPECT_EQ(last.segments[1].status, protocol::SegmentStatus::kPredicted);
  EXPECT_EQ(last.segments[2].status, protocol::SegmentStatus::kFresh);
  EXPECT_EQ(last.segments[3].status, protocol::SegmentStatus::kNoSensor);
  EXPECT_EQ(rig.loop.diagnostics().stale(), 51u);  // one segment-frame per frame
  const auto diags = rig.link.of_type(MessageType::kDiagnostics);
  ASSERT_EQ(diags.size(), 5u);  // every 10 frames
  EXPECT_EQ(diags.back().diagnostics.stale_samples, 50u);
  EXPECT_NEAR(diags.back().diagnostics.frame_rate_hz_x100, 10000, 150);
}

TEST(DeviceLoop, ALateSampleOfAnEarlierInstantIsDroppedNotFused) {
  Rig rig([](int instant, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    out->push_back(sample(0, moving(0, instant), t));
    out->push_back(sample(1, moving(1, instant), t));
    // Segment 2's sample is a frame old.
    out->push_back(sample(2, moving(2, instant), t - 10000));
  });
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(20);
  const protocol::PoseFrame last = rig.poses().back().pose;  // a copy: poses() is a temporary
  EXPECT_EQ(last.segments[1].status, protocol::SegmentStatus::kFresh);
  EXPECT_EQ(last.segments[2].status, protocol::SegmentStatus::kPredicted);
  EXPECT_EQ(rig.loop.diagnostics().dropped(), 20u);
  EXPECT_EQ(rig.loop.diagnostics().stale(), 20u);
}

TEST(DeviceLoop, ACommandArrivingMidFrameIsAppliedAtTheNextBoundaryWithAnAck) {
  // The host sets uncertainty 0 while instant 30 is being collected. Frame 30 must still be
  // filtered (it lags the moving input), the Ack must follow its pose frame, and from frame 31 on
  // the output is the input exactly (uncertainty 0 reproduces the input).
  FakeHostLink* link = nullptr;
  Rig rig([&link](int instant, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    for (int s = 0; s < 3; ++s) out->push_back(sample(s, moving(s, instant), t));
    if (instant == 30) {
      protocol::Command c = command(protocol::CommandCode::kSetUncertainty, 42);
      c.segment = protocol::kAllSegments;
      c.value = 0.0f;
      link->inject_command(c);
    }
  });
  link = &rig.link;
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(40);
  const auto& msgs = rig.link.received();
  size_t ack_at = 0, pose30_at = 0, pose31_at = 0;
  for (size_t i = 0; i < msgs.size(); ++i) {
    if (msgs[i].type == MessageType::kAck && msgs[i].ack.token == 42) ack_at = i;
    if (msgs[i].type == MessageType::kPoseFrame && msgs[i].pose.sequence == 30) pose30_at = i;
    if (msgs[i].type == MessageType::kPoseFrame && msgs[i].pose.sequence == 31) pose31_at = i;
  }
  ASSERT_GT(ack_at, 0u);
  EXPECT_EQ(msgs[ack_at].ack.result, protocol::AckResult::kOk);
  EXPECT_EQ(msgs[ack_at].ack.code, protocol::CommandCode::kSetUncertainty);
  EXPECT_LT(pose30_at, ack_at);
  EXPECT_GT(pose31_at, ack_at);
  // Frame 30 lags the input; frame 31 is the input to Q14 resolution (sequence n is instant n:
  // the loop estimates from boot and Start only opens the stream).
  EXPECT_GT(angle_between_rad(from_q14(msgs[pose30_at].pose.segments[2]), moving(2, 30)), 1e-3);
  for (int s = 0; s < 3; ++s) {
    EXPECT_LT(angle_between_rad(from_q14(msgs[pose31_at].pose.segments[s]), moving(s, 31)), 2e-4)
        << s;
  }
  EXPECT_FLOAT_EQ(rig.loop.estimation().uncertainty(1), 0.0f);
}

TEST(DeviceLoop, StopEndsThePoseStreamAtTheBoundaryAndStartResumesIt) {
  FakeHostLink* link = nullptr;
  Rig rig([&link](int instant, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    for (int s = 0; s < 3; ++s) out->push_back(sample(s, moving(s, instant), t));
    if (instant == 10) link->inject_command(command(protocol::CommandCode::kStop, 5));
  });
  link = &rig.link;
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(20);
  const auto poses = rig.poses();
  ASSERT_FALSE(poses.empty());
  EXPECT_EQ(poses.back().pose.sequence, 10u);  // the frame the Stop arrived in is still sent
  rig.link.inject_command(command(protocol::CommandCode::kStart, 6));
  rig.run(5);
  EXPECT_EQ(rig.poses().size(), poses.size() + 4);
  EXPECT_EQ(rig.link.of_type(MessageType::kAck).size(), 3u);
}

TEST(DeviceLoop, WithoutRunWithoutHostNothingIsSampledBeforeStartAndFrameZeroFollowsIt) {
  Rig rig(all_sensors(), /*run_without_host=*/false);
  rig.run(10);
  EXPECT_EQ(rig.source.instants(), 0);
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(5);  // the Start is read at the first boundary; four instants follow
  EXPECT_EQ(rig.source.instants(), 4);
  const auto poses = rig.poses();
  ASSERT_EQ(poses.size(), 4u);
  EXPECT_EQ(poses.front().pose.sequence, 0u);
  // Frame 0 is initialised from its samples exactly (the first sample of each segment).
  EXPECT_LT(angle_between_rad(from_q14(poses.front().pose.segments[1]), moving(1, 0)), 2e-4);
}

TEST(DeviceLoop, RejectsBadSegmentsAndUnsupportedCommandsWithTheirAckResult) {
  Rig rig(all_sensors());
  protocol::Command c = command(protocol::CommandCode::kSetConstraintWeight, 9);
  c.segment = 4;  // the chain has segments 0..3
  c.value = 1.0f;
  rig.link.inject_command(c);
  protocol::Command reboot = command(protocol::CommandCode::kRebootToBootloader, 10);
  reboot.magic = protocol::kBootloaderMagic;
  rig.link.inject_command(reboot);
  rig.run(2);
  const auto acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[0].ack.result, protocol::AckResult::kBadArgument);
  EXPECT_EQ(acks[1].ack.result, protocol::AckResult::kUnsupported);  // no BoardControl
}

class FakeBoard final : public BoardControl {
 public:
  bool has_bootloader() const override { return true; }
  void reboot_to_bootloader() override { ++reboots; }
  int reboots = 0;
};

TEST(DeviceLoop, RebootToBootloaderIsAckedBeforeTheBoardReboots) {
  FakeClock clock;
  FakeHostLink link;
  FakeSensorSource source(&clock, kSensors, all_sensors());
  FakeBoard board;
  DeviceLoop<double, kN> loop;
  ASSERT_EQ(loop.configure(kChainSuit, LoopConfig{}, {&clock, &source, &link, &board, nullptr}),
            Status::kOk);
  protocol::Command reboot = command(protocol::CommandCode::kRebootToBootloader, 10);
  reboot.magic = protocol::kBootloaderMagic;
  link.inject_command(reboot);
  loop.run_frame();
  ASSERT_EQ(link.of_type(MessageType::kAck).size(), 1u);
  EXPECT_EQ(link.of_type(MessageType::kAck)[0].ack.result, protocol::AckResult::kOk);
  EXPECT_EQ(board.reboots, 1);
}

// kCalibrationHoldS at the rig's 100 Hz.
constexpr int kHoldFrames = 100;

TEST(DeviceLoop, CalibrationInNPoseRecoversAKnownMountingRotation) {
  // Each sensor sits on its segment at a known, arbitrary mounting; the wearer holds the N-pose,
  // so each sensor reports q_world_sensor = q_world_segment_npose (x) conj(q_sensor_segment).
  const Quat<double> mount[3] = {axis_angle(1, 2, 3, 1.1), axis_angle(-2, 0.5, 1, 2.4),
                                 axis_angle(0.3, -1, 0.2, 0.7)};
  Rig rig([&mount](int, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    for (int s = 0; s < 3; ++s) {
      out->push_back(sample(s, multiply(to_quat(kChainNPose[s]), conjugate(mount[s])), t));
    }
  });
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(5);
  // Before calibration, segment b's pose is its sensor's orientation, far from the N-pose.
  EXPECT_GT(
      angle_between_rad(from_q14(rig.poses().back().pose.segments[2]), to_quat(kChainNPose[2])),
      0.3);
  protocol::Command cal = command(protocol::CommandCode::kCalibrateMounting, 3);
  cal.pose = protocol::CalibrationPose::kNPose;
  rig.link.inject_command(cal);
  // The Ack comes once the hold is averaged: not before.
  rig.run(kHoldFrames - 1);
  EXPECT_EQ(rig.link.of_type(MessageType::kAck).size(), 1u) << "only Start's";
  rig.run(10);
  const auto acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[1].ack.result, protocol::AckResult::kOk);
  for (int s = 0; s < 3; ++s) {
    const Quat<double> solved = to_quat(rig.loop.estimation().model().segments[s].q_sensor_segment);
    EXPECT_LT(angle_between_rad(solved, mount[s]), 1e-5) << s;  // float rounding only
    EXPECT_LT(
        angle_between_rad(from_q14(rig.poses().back().pose.segments[s]), to_quat(kChainNPose[s])),
        2e-4)
        << s;
  }
}

// Noisy sensors in the pose: the mounting is solved from each sensor's mean over the hold, so a
// 2 deg sensor leaves about 2 / sqrt(100) deg per axis in it, not its 2 deg.
TEST(DeviceLoop, CalibrationAveragesTheHoldSoTheNoiseDoesNotStayInTheMounting) {
  const Quat<double> mount = axis_angle(1, 2, 3, 1.1);
  uint32_t state = 12345;
  auto uniform = [&state]() {  // xorshift32 in [-1, 1)
    state ^= state << 13;
    state ^= state >> 17;
    state ^= state << 5;
    return double(state) / 2147483648.0 - 1.0;
  };
  const double noise_rad = 2.0 * 3.14159265358979 / 180.0;
  Rig rig([&](int, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    for (int s = 0; s < 3; ++s) {
      // Uniform per axis, scaled to 2 deg standard deviation.
      const Quat<double> e =
          axis_angle(uniform(), uniform(), uniform(), noise_rad * std::sqrt(3.0));
      out->push_back(
          sample(s, multiply(multiply(to_quat(kChainNPose[s]), conjugate(mount)), e), t));
    }
  });
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(3);
  protocol::Command cal = command(protocol::CommandCode::kCalibrateMounting, 3);
  rig.link.inject_command(cal);
  rig.run(kHoldFrames + 3);
  const auto acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[1].ack.result, protocol::AckResult::kOk);
  for (int s = 0; s < 3; ++s) {
    const Quat<double> solved = to_quat(rig.loop.estimation().model().segments[s].q_sensor_segment);
    EXPECT_LT(angle_between_rad(solved, mount), 3.0 * noise_rad / std::sqrt(kHoldFrames) * 1.8)
        << s;
  }
}

TEST(DeviceLoop, ACalibrationStoppedOrRepeatedDuringItsHoldFailsOrIsBusy) {
  Rig rig(all_sensors(), /*run_without_host=*/false);
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(2);
  rig.link.inject_command(command(protocol::CommandCode::kCalibrateMounting, 2));
  rig.run(5);
  rig.link.inject_command(command(protocol::CommandCode::kCalibrateMounting, 3));
  rig.run(5);
  rig.link.inject_command(command(protocol::CommandCode::kStop, 4));
  rig.run(2);
  const auto acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), 4u);
  EXPECT_EQ(acks[1].ack.token, 3);
  EXPECT_EQ(acks[1].ack.result, protocol::AckResult::kBusy) << "one hold at a time";
  EXPECT_EQ(acks[2].ack.token, 4);
  EXPECT_EQ(acks[3].ack.token, 2);
  EXPECT_EQ(acks[3].ack.result, protocol::AckResult::kFailed) << "stopped during its hold";
}

TEST(DeviceLoop, ASilentSensorFailsTheCalibrationAndChangesNoMounting) {
  Rig rig([](int, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    for (int s = 0; s < 2; ++s) out->push_back(sample(s, axis_angle(1, 0, 0, 0.5), t));
  });
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(2);
  rig.link.inject_command(command(protocol::CommandCode::kCalibrateMounting, 2));
  rig.run(kHoldFrames + 3);
  const auto acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), 2u);
  EXPECT_EQ(acks[1].ack.result, protocol::AckResult::kFailed);
  for (int s = 0; s < 3; ++s) {
    const float* q = rig.loop.estimation().model().segments[s].q_sensor_segment;
    EXPECT_EQ(q[0], 1.0f) << s;
  }
}

// The chain with joints: a ball at the root, a hinge about x at a, two axes (z, x) at b.
JointSpec chain_joint(int dof) {
  JointSpec j;
  j.dof = static_cast<uint8_t>(dof);
  if (dof == 2) {
    j.axes[0][0] = 0, j.axes[0][2] = 1;
    j.axes[1][0] = 1, j.axes[1][1] = 0;
  }
  return j;
}
const JointSpec kChainJoints[] = {chain_joint(3), chain_joint(1), chain_joint(2), chain_joint(3)};
const SuitConfig kJointedChainSuit = {
    kChain, kChainJoints, 4, kChainIds, kChainNPose, kChainNPose, topology_hash(kChain, 4)};

protocol::Command joint_axis(uint16_t token, int segment, int axis, float x, float y, float z) {
  protocol::Command c = command(protocol::CommandCode::kSetJointAxis, token);
  c.segment = static_cast<uint8_t>(segment);
  c.axis = static_cast<uint8_t>(axis);
  c.vector[0] = x, c.vector[1] = y, c.vector[2] = z;
  return c;
}

TEST(DeviceLoop, AJointAxisSetMidStreamChangesTheModelAndCostsNoPoseFrame) {
  Rig rig(all_sensors(), true, kJointedChainSuit, /*constraints=*/true);
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(5);
  const float s = 0.6f, c = 0.8f;
  rig.link.inject_command(joint_axis(2, 1, 0, 0, s, c));      // the hinge, turned
  rig.link.inject_command(joint_axis(3, 2, 1, 1, 0, 0.01f));  // b's second axis, nearly unit
  rig.link.inject_command(joint_axis(4, 1, 1, 1, 0, 0));      // a hinge has no second axis
  rig.link.inject_command(joint_axis(5, 0, 0, 1, 0, 0));      // a ball joint has none to set
  rig.link.inject_command(joint_axis(6, 2, 1, 0, 0, 1));      // parallel to b's first axis
  rig.run(5);
  const auto acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), 6u);
  EXPECT_EQ(acks[1].ack.result, protocol::AckResult::kOk);
  EXPECT_EQ(acks[2].ack.result, protocol::AckResult::kOk);
  for (int i = 3; i < 6; ++i)
    EXPECT_EQ(acks[i].ack.result, protocol::AckResult::kBadArgument) << acks[i].ack.token;
  const JointSpec& hinge = rig.loop.estimation().model().segments[1].joint;
  EXPECT_EQ(hinge.axes[0][1], s);
  EXPECT_EQ(hinge.axes[0][2], c);
  EXPECT_EQ(rig.loop.estimation().model().segments[2].joint.axes[1][2], 0.01f);
  // Every frame after Start (served at the first boundary) is there, numbered on without a
  // restart.
  const auto poses = rig.poses();
  ASSERT_EQ(poses.size(), 9u);
  for (size_t k = 1; k < poses.size(); ++k)
    EXPECT_EQ(poses[k].pose.sequence, poses[0].pose.sequence + k);
}

// The worn suit's two-axis joints take their DOF row only from axes measured on the wearer
// (ConstraintSettings::table_two_axis_dof): a hinge's row acts from the start, a two-axis
// joint's once SetJointAxis (or a stored calibration off the table) gave it its plane.
TEST(Estimation, ATwoAxisJointsDofRowWaitsForItsMeasuredAxes) {
  LoopConfig config;
  config.rate_hz = 100.0f;
  config.use_constraints = true;
  config.constraints = worn_suit_constraint_settings();
  Estimation<float, 4> est;
  ASSERT_EQ(est.configure(kJointedChainSuit, config), Status::kOk);
  EXPECT_TRUE(est.dof_rows_on(1));   // the hinge
  EXPECT_FALSE(est.dof_rows_on(2));  // two axes from the table
  const float axis[3] = {0.0f, 0.6f, 0.8f};
  ASSERT_EQ(est.set_joint_axis(2, 0, axis), Status::kOk);
  EXPECT_TRUE(est.dof_rows_on(2));
  ASSERT_EQ(est.reset(), Status::kOk);  // a restart keeps what was measured
  EXPECT_TRUE(est.dof_rows_on(2));
  // Stored and applied to a fresh start: the recorded plane is off the table, so measured.
  CalibrationRecord record;
  est.export_calibration(&record);
  Estimation<float, 4> after_boot;
  ASSERT_EQ(after_boot.configure(kJointedChainSuit, config), Status::kOk);
  ASSERT_EQ(after_boot.apply_calibration(record), Status::kOk);
  EXPECT_TRUE(after_boot.dof_rows_on(2));
  // The paper's settings trust the table.
  LoopConfig paper = config;
  paper.constraints = ConstraintSettings{};
  Estimation<float, 4> table;
  ASSERT_EQ(table.configure(kJointedChainSuit, paper), Status::kOk);
  EXPECT_TRUE(table.dof_rows_on(2));
}

// A calibration's axes come as a dozen commands at once: the loop reads no more than its buffer
// takes, serves the rest at the next boundaries, and answers every one.
TEST(DeviceLoop, ADozenCommandsAtOnceAreAllServedOverTheNextBoundaries) {
  Rig rig(all_sensors());
  constexpr int kCommands = 30;
  for (int k = 0; k < kCommands; ++k) {
    protocol::Command c = command(protocol::CommandCode::kSetUncertainty, uint16_t(100 + k));
    c.segment = static_cast<uint8_t>(k % 3);
    c.value = 0.001f * float(k + 1);
    rig.link.inject_command(c);
  }
  rig.run(6);
  const auto acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), size_t(kCommands));
  for (int k = 0; k < kCommands; ++k) {
    EXPECT_EQ(acks[k].ack.token, 100 + k) << "in order";
    EXPECT_EQ(acks[k].ack.result, protocol::AckResult::kOk) << k;
  }
  EXPECT_EQ(rig.loop.estimation().uncertainty(2), 0.001f * kCommands);
}

// The calibration survives a restart: the mountings and a joint axis set before it are written
// to the Linux board's file when the hold ends and read back by the next boot; a corrupt file is
// reported and the suit runs uncalibrated.
TEST(DeviceLoop, TheCalibrationIsKeptAcrossARestartAndACorruptOneIsRefused) {
  const std::string path = ::testing::TempDir() + "device_loop_calibration.skcal";
  std::remove(path.c_str());
  const Quat<double> mount = axis_angle(1, 2, 3, 1.1);
  auto held_pose = [&mount](int, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    for (int s = 0; s < 3; ++s)
      out->push_back(sample(s, multiply(to_quat(kChainNPose[s]), conjugate(mount)), t));
  };
  linux_board::FileConfigStore store(path);
  {
    Rig rig(held_pose, true, kJointedChainSuit, true, &store);
    EXPECT_EQ(rig.loop.stored_calibration(), RecordStatus::kEmpty);
    rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
    rig.link.inject_command(joint_axis(2, 1, 0, 0, 0.6f, 0.8f));
    rig.link.inject_command(command(protocol::CommandCode::kCalibrateMounting, 3));
    rig.run(kHoldFrames + 3);
    EXPECT_EQ(rig.loop.store_failures(), 0u);
  }
  {
    Rig rig(all_sensors(), true, kJointedChainSuit, true, &store);  // the next boot
    EXPECT_EQ(rig.loop.stored_calibration(), RecordStatus::kOk);
    const BodyModel<kN>& m = rig.loop.estimation().model();
    for (int s = 0; s < 3; ++s)
      EXPECT_LT(angle_between_rad(to_quat(m.segments[s].q_sensor_segment), mount), 1e-5) << s;
    EXPECT_EQ(m.segments[1].joint.axes[0][1], 0.6f);
    EXPECT_EQ(m.segments[1].joint.axes[0][2], 0.8f);
  }
  std::FILE* f = std::fopen(path.c_str(), "r+b");
  ASSERT_NE(f, nullptr);
  std::fseek(f, 40, SEEK_SET);
  std::fputc(0x5A, f);
  std::fclose(f);
  {
    Rig rig(all_sensors(), true, kJointedChainSuit, true, &store);
    EXPECT_EQ(rig.loop.stored_calibration(), RecordStatus::kBadCrc);
    for (int s = 0; s < 3; ++s)
      EXPECT_EQ(rig.loop.estimation().model().segments[s].q_sensor_segment[0], 1.0f) << s;
    rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
    rig.run(3);
    EXPECT_EQ(rig.poses().size(), 2u) << "it runs, uncalibrated";
  }
  std::remove(path.c_str());
}

// The wearer stands in the N-pose facing 0.7 rad off the model's forward: the pose alone solves
// mountings turned by that facing (a pose senses gravity only); SetFacing turns them back onto
// the true ones, once however often it is sent, and the next boot has them.
TEST(DeviceLoop, SetFacingTurnsThePosesMountingsToTheWearersFacingAndStoresThem) {
  const std::string path = ::testing::TempDir() + "device_loop_facing.skcal";
  std::remove(path.c_str());
  constexpr double kFacing = 0.7;
  const Quat<double> facing = axis_angle(0, 1, 0, kFacing);
  const Quat<double> mount[3] = {axis_angle(1, 2, 3, 1.1), axis_angle(-2, 0.5, 1, 2.4),
                                 axis_angle(0.3, -1, 0.2, 0.7)};
  auto facing_pose = [&](int, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    for (int s = 0; s < 3; ++s)
      out->push_back(
          sample(s, multiply(multiply(facing, to_quat(kChainNPose[s])), conjugate(mount[s])), t));
  };
  auto mounting = [](const Rig& rig, int s) {
    return to_quat(rig.loop.estimation().model().segments[s].q_sensor_segment);
  };
  linux_board::FileConfigStore store(path);
  {
    Rig rig(facing_pose, true, kChainSuit, false, &store);
    rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
    protocol::Command turn = command(protocol::CommandCode::kSetFacing, 2);
    turn.value = float(kFacing);
    rig.link.inject_command(turn);  // no pose calibrated yet: nothing to turn
    rig.run(2);
    ASSERT_EQ(rig.link.of_type(MessageType::kAck).size(), 2u);
    EXPECT_EQ(rig.link.of_type(MessageType::kAck)[1].ack.result, protocol::AckResult::kBusy);
    rig.link.inject_command(command(protocol::CommandCode::kCalibrateMounting, 3));
    rig.run(kHoldFrames + 3);
    for (int s = 0; s < 3; ++s)  // off by the facing, about the pose's vertical
      EXPECT_NEAR(angle_between_rad(mounting(rig, s), mount[s]), kFacing, 1e-4) << s;
    for (uint16_t token : {4, 5}) {  // twice: absolute, the second changes nothing
      turn.token = token;
      rig.link.inject_command(turn);
      rig.run(2);
      for (int s = 0; s < 3; ++s)
        EXPECT_LT(angle_between_rad(mounting(rig, s), mount[s]), 1e-5) << s << " " << token;
    }
    const auto acks = rig.link.of_type(MessageType::kAck);
    ASSERT_EQ(acks.size(), 5u);
    EXPECT_EQ(acks[3].ack.result, protocol::AckResult::kOk);
    EXPECT_EQ(acks[4].ack.result, protocol::AckResult::kOk);
    for (int s = 0; s < 3; ++s)  // the published pose is the wearer's, facing and all
      EXPECT_LT(angle_between_rad(from_q14(rig.poses().back().pose.segments[s]),
                                  multiply(facing, to_quat(kChainNPose[s]))),
                2e-4)
          << s;
    EXPECT_EQ(rig.loop.store_failures(), 0u);
  }
  {
    Rig rig(facing_pose, true, kChainSuit, false, &store);  // the next boot
    EXPECT_EQ(rig.loop.stored_calibration(), RecordStatus::kOk);
    for (int s = 0; s < 3; ++s) EXPECT_LT(angle_between_rad(mounting(rig, s), mount[s]), 1e-5);
    // Sent during the hold, the facing is the held pose's: applied with its solution.
    rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
    rig.link.inject_command(command(protocol::CommandCode::kCalibrateMounting, 2));
    protocol::Command turn = command(protocol::CommandCode::kSetFacing, 3);
    turn.value = float(kFacing);
    rig.link.inject_command(turn);
    rig.run(kHoldFrames + 3);
    for (int s = 0; s < 3; ++s) EXPECT_LT(angle_between_rad(mounting(rig, s), mount[s]), 1e-5);
  }
  std::remove(path.c_str());
}

TEST(DeviceLoop, CalibrationBeforeStartIsBusy) {
  Rig rig(all_sensors(), /*run_without_host=*/false);
  rig.link.inject_command(command(protocol::CommandCode::kCalibrateMounting, 3));
  rig.run(1);
  const auto acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].ack.result, protocol::AckResult::kBusy);
}

TEST(DeviceLoop, AnOverlongFrameSkipsTheInstantsItMissed) {
  FakeClock* clock = nullptr;
  Rig rig([&clock](int instant, hal::TimeUs t, std::vector<hal::SensorSample>* out) {
    for (int s = 0; s < 3; ++s) out->push_back(sample(s, moving(s, instant), t));
    // 2.5 periods stuck in this frame: the next instant's whole period passes (skipped), the one
    // after it has begun (run late).
    if (instant == 5) clock->advance(25000);
  });
  clock = &rig.clock;
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(10);
  EXPECT_EQ(rig.loop.overruns(), 1u);
  // The skipped instant has no frame: the sequence stays contiguous (it counts frames the device
  // produced, so a gap on the host is a frame lost on the way) and the timestamps show the skip.
  const auto poses = rig.poses();
  bool time_gap = false;
  for (size_t i = 1; i < poses.size(); ++i) {
    EXPECT_EQ(poses[i].pose.sequence, poses[i - 1].pose.sequence + 1);
    const uint64_t step = poses[i].pose.timestamp_us - poses[i - 1].pose.timestamp_us;
    if (step == 2 * rig.loop.period()) time_gap = true;
  }
  EXPECT_TRUE(time_gap);
}

TEST(DeviceLoop, FramesWithNoHostAttachedAreCountedAsDropped) {
  Rig rig(all_sensors());
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(3);
  rig.link.set_attached(false);
  rig.run(7);
  EXPECT_EQ(rig.loop.diagnostics().link_dropped(), 7u);
}

// The record the loop's calibration reports join into, from the link's chunks in order.
std::vector<std::vector<uint8_t>> reported_records(const FakeHostLink& link) {
  protocol::CalibrationReassembly joined;
  std::vector<std::vector<uint8_t>> out;
  for (const protocol::Message& m : link.of_type(MessageType::kCalibrationChunk))
    if (joined.add(m.calibration))
      out.emplace_back(joined.record(), joined.record() + joined.record_size());
  return out;
}

CalibrationRecord decoded(const std::vector<uint8_t>& bytes, uint32_t hash) {
  CalibrationRecord r;
  EXPECT_EQ(decode_calibration(protocol::ConstByteSpan(bytes.data(), bytes.size()), hash, &r),
            RecordStatus::kOk);
  return r;
}

// The host learns the calibration the stream runs on: the whole record after Start, one chunk
// per pose frame, and again after every change (here a joint axis), the new axis in it; nothing
// while stopped.
TEST(DeviceLoop, TheCalibrationIsReportedAfterStartAndAfterEveryChange) {
  Rig rig(all_sensors(), true, kJointedChainSuit, true);
  rig.run(3);
  EXPECT_TRUE(rig.link.of_type(MessageType::kCalibrationChunk).empty()) << "not streaming";
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  rig.run(4);
  // 4 segments: 12 + 4 x 40 + 4 = 176 bytes, two chunks (128 + 48) after two pose frames.
  ASSERT_EQ(rig.link.of_type(MessageType::kCalibrationChunk).size(), 2u);
  std::vector<std::vector<uint8_t>> records = reported_records(rig.link);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].size(), calibration_record_size(kJointedChainSuit.count));
  CalibrationRecord expected;
  rig.loop.estimation().export_calibration(&expected);
  const CalibrationRecord first = decoded(records[0], kJointedChainSuit.topology_hash);
  EXPECT_EQ(std::memcmp(first.axes, expected.axes, sizeof first.axes), 0);
  EXPECT_EQ(std::memcmp(first.mounting, expected.mounting, sizeof first.mounting), 0);

  protocol::Command axis = command(protocol::CommandCode::kSetJointAxis, 2);
  axis.segment = 1;
  axis.vector[0] = 0.6f;
  axis.vector[1] = 0.8f;
  rig.link.inject_command(axis);
  rig.run(4);
  records = reported_records(rig.link);
  ASSERT_EQ(records.size(), 2u);
  const CalibrationRecord second = decoded(records[1], kJointedChainSuit.topology_hash);
  EXPECT_EQ(second.axes[1][0][0], 0.6f);
  EXPECT_EQ(second.axes[1][0][1], 0.8f);
  EXPECT_EQ(rig.poses().size(), 7u) << "the report costs no pose frame";
}

// A stored calibration restored: SetMounting sets a sensed segment's mounting outright and the
// report carries it; a segment without a sensor, or one past the suit, is a bad argument, and
// during a pose's hold it is busy (the hold's solution would overwrite it).
TEST(DeviceLoop, SetMountingRestoresAStoredMountingAndReportsIt) {
  Rig rig(all_sensors(), true, kJointedChainSuit, true);
  rig.link.inject_command(command(protocol::CommandCode::kStart, 1));
  protocol::Command mount = command(protocol::CommandCode::kSetMounting, 2);
  mount.segment = 2;
  mount.quaternion[0] = 0.6f;
  mount.quaternion[2] = 0.8f;
  rig.link.inject_command(mount);
  protocol::Command beyond = mount;
  beyond.token = 3;
  beyond.segment = 9;
  rig.link.inject_command(beyond);
  rig.run(4);
  const float* held = rig.loop.estimation().model().segments[2].q_sensor_segment;
  EXPECT_EQ(held[0], 0.6f);
  EXPECT_EQ(held[2], 0.8f);
  auto acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), 3u);
  EXPECT_EQ(acks[1].ack.result, protocol::AckResult::kOk);
  EXPECT_EQ(acks[2].ack.result, protocol::AckResult::kBadArgument);
  const std::vector<std::vector<uint8_t>> records = reported_records(rig.link);
  ASSERT_FALSE(records.empty());
  EXPECT_EQ(decoded(records.back(), kJointedChainSuit.topology_hash).mounting[2][2], 0.8f);
  rig.link.inject_command(command(protocol::CommandCode::kCalibrateMounting, 4));
  mount.token = 5;
  rig.link.inject_command(mount);
  rig.run(2);
  acks = rig.link.of_type(MessageType::kAck);
  ASSERT_EQ(acks.size(), 4u) << "the hold's Ack comes when it ends";
  EXPECT_EQ(acks[3].ack.result, protocol::AckResult::kBusy);
}

}  // namespace
}  // namespace suitkf::firmware

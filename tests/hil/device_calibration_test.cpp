// suitkf calibrate --device end to end on loopback, every part real but the wearer: a simulated
// wearer (a CMU clip's own skeleton, every sensor mounted 20 deg off its segment, 2 deg noise,
// the simulator's sensor model) stands in the T-pose, then bends every hinge and turns every
// two-axis joint about the clip's true axes (simrun::functional_session), and stands again. Its
// sensors' Xbus stream feeds suitkf-linux-board in real time; the real `suitkf calibrate --device
// tcp:...` guides the take over the board's TCP host link, sends the axes and the facing, and
// writes the record the board reports back. The wearer does not follow the guide: it keeps its
// own timeline, long enough in each phase for the host's (countdown 3 s, hold 1 s, motion 12 s).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "child_process.hpp"
#include "suitkf/calibration/suit_calibration.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/simrun/clip_input.hpp"
#include "suitkf/simrun/functional_calibration.hpp"
#include "suitkf/simrun/linux_board.hpp"
#include "suitkf/simrun/sensor_feed.hpp"
#include "suitkf/simrun/sensor_protocol.hpp"
#include "suitkf/simrun/suit_sensors.hpp"

namespace suitkf::hil {
namespace {

constexpr double kRateHz = 100;
constexpr double kTailS = 10;  // standing after the motion, until the host is done
constexpr double kPi = 3.14159265358979323846;
// Where the wearer faces, far from the model's forward: a pose cannot sense it, the host must
// find it from the hinges.
constexpr double kWearerFacingRad = 2.0;

std::string temp_dir() {
  std::string t = ::testing::TempDir() + "device_calibration_XXXXXX";
  return mkdtemp(&t[0]) != nullptr ? t : ::testing::TempDir();
}

struct Wearer {
  simrun::FunctionalSession session;
  std::vector<std::vector<uint8_t>> frames;  // the sensors' bytes, one sampling instant each
};

// The wearer's timeline: `hold_s` in the pose, the functional motion, kTailS standing.
bool make_wearer(double hold_s, Wearer* out, std::string* error) {
  simrun::ClipInput input;
  if (!simrun::load_clip_input(SUITKF_DATA_DIR "/mocap/cmu/02_01.bvh", kRateHz, 1, &input, error,
                               false))
    return false;
  const log::KnownTopology& suit = *log::find_topology("suit23");
  input.wearer_facing_rad = kWearerFacingRad;
  out->session = simrun::functional_session(input, suit, hold_s);
  simrun::OrientationSeq truth = out->session.truth_board;
  for (int k = 0; k < int(kTailS * kRateHz); ++k) truth.push_back(out->session.truth_board.front());
  sim::SensorModelParams params;
  params.noise_deg = 2;
  params.mounting_deg = 20;
  const simrun::SuitReadings readings =
      simrun::simulate_suit_sensors(truth, kRateHz, simrun::uniform_sensor_model(suit, params), 5);
  for (size_t f = 0; f < readings.frames.size(); ++f) {
    std::vector<uint8_t> bytes;
    const uint32_t time_us = 1000000u + static_cast<uint32_t>(f * 1e6 / kRateHz);
    if (!simrun::encode_sensor_frame(simrun::SensorProtocol::kXbus, readings.frames[f], time_us,
                                     &bytes, error))
      return false;
    out->frames.push_back(std::move(bytes));
  }
  return true;
}

struct Take {
  int status = -1;
  std::string output;
  std::string record_path;
  std::string board_record_path;  // what the board stored
};

std::string file_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream text;
  text << f.rdbuf();
  return text.str();
}

// The board fed by the wearer (its calibration kept in board.cal), and `suitkf calibrate
// --device` against it with `extra` (default: the guided take, writing wearer.cal).
Take run_take(const Wearer& wearer, const std::vector<std::string>& extra) {
  Take take;
  simrun::SensorFeed feed;
  std::string error;
  EXPECT_TRUE(feed.listen(&error)) << error;
  simrun::FeedOptions feed_options;
  feed_options.rate_hz = kRateHz;
  feed.start(
      [&wearer](uint64_t k, std::vector<uint8_t>* bytes) {
        if (k >= wearer.frames.size()) return false;
        *bytes = wearer.frames[k];
        return true;
      },
      feed_options);
  const std::string dir = temp_dir();
  const std::string port = std::to_string(simrun::free_loopback_port());
  take.record_path = dir + "/wearer.cal";
  take.board_record_path = dir + "/board.cal";
  ChildProcess board, calibrate;
  EXPECT_TRUE(
      board.start({SUITKF_LINUX_BOARD, "--sensors-tcp", "127.0.0.1:" + std::to_string(feed.port()),
                   "--host-tcp", port, "--rate", "100", "--calibration", take.board_record_path},
                  dir + "/board.out"));
  std::vector<std::string> argv = {SUITKF_CLI, "calibrate", "--device", "tcp:127.0.0.1:" + port};
  if (extra.empty())
    argv.insert(argv.end(),
                {"--pose", "t", "--countdown", "3", "--motion-s", "12", "-o", take.record_path});
  argv.insert(argv.end(), extra.begin(), extra.end());
  EXPECT_TRUE(calibrate.start(argv, dir + "/calibrate.out"));
  take.status = calibrate.wait(60000);
  take.output = calibrate.output();
  board.terminate();
  board.wait(5000);
  feed.stop();
  return take;
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b, bool signed_axis) {
  double c = a.normalized().dot(b.normalized());
  if (!signed_axis) c = std::fabs(c);
  return std::acos(std::min(1.0, std::max(-1.0, c))) * 180 / kPi;
}

Eigen::Vector3d direction(const float (*axes)[3], int dof) {
  const Eigen::Vector3d a(axes[0][0], axes[0][1], axes[0][2]);
  if (dof == 1) return a;
  return a.cross(Eigen::Vector3d(axes[1][0], axes[1][1], axes[1][2]));
}

TEST(DeviceCalibration, AGuidedTakeOnTheBoardFindsTheWearersAxesAndStoresThem) {
  Wearer wearer;
  std::string error;
  ASSERT_TRUE(make_wearer(6.0, &wearer, &error)) << error;
  const Take take = run_take(wearer, {});
  ASSERT_EQ(take.status, 0) << take.output;
  EXPECT_NE(take.output.find("Hold still"), std::string::npos) << take.output;
  EXPECT_NE(take.output.find("wrote " + take.record_path), std::string::npos) << take.output;

  // The record is the board's own (reported over the link), for the boards' suit.
  const firmware::SuitConfig suit = calibration::boards_suit();
  firmware::CalibrationRecord record;
  ASSERT_TRUE(
      calibration::read_calibration_file(take.record_path, suit.topology_hash, &record, &error))
      << error;
  ASSERT_GE(wearer.session.joints.size(), 6u) << "knees, elbows, ankles";
  for (const simrun::FunctionalJoint& j : wearer.session.joints) {
    float axes[2][3];
    for (int a = 0; a < 2; ++a)
      for (int k = 0; k < 3; ++k) axes[a][k] = j.truth.axes[a][k];
    const double error_deg = angle_deg(direction(record.axes[j.segment], j.truth.dof),
                                       direction(axes, j.truth.dof), j.truth.dof == 1);
    EXPECT_LT(error_deg, 3.0) << suit.segments[j.segment].name;
    std::printf("%-14s axis %.2f deg from the clip's\n", suit.segments[j.segment].name, error_deg);
  }
  // The facing the host found, against where the wearer stood.
  const size_t at = take.output.find("; facing ");
  ASSERT_NE(at, std::string::npos) << take.output;
  const double facing_deg = std::stod(take.output.substr(at + 9));
  EXPECT_NEAR(facing_deg, wearer.session.facing_true_rad * 180 / kPi, 2.0) << take.output;
  std::printf("facing %.2f deg, the wearer's %.2f\n", facing_deg,
              wearer.session.facing_true_rad * 180 / kPi);
  EXPECT_EQ(file_bytes(take.board_record_path), file_bytes(take.record_path))
      << "the record written is the one the board stored";

  // Restored on another controller (a fresh board, nothing stored): it stores the same bytes.
  const Take restored = run_take(wearer, {"--upload", take.record_path});
  ASSERT_EQ(restored.status, 0) << restored.output;
  EXPECT_NE(restored.output.find("the device holds"), std::string::npos) << restored.output;
  EXPECT_EQ(file_bytes(restored.board_record_path), file_bytes(take.record_path));
}

TEST(DeviceCalibration, AWearerWhoMovesDuringThePoseIsRefusedWithTheReason) {
  Wearer wearer;
  std::string error;
  // The functional motion starts 1.2 s in and lasts 6 s: through the host's hold (3.3 s in).
  ASSERT_TRUE(make_wearer(1.2, &wearer, &error)) << error;
  const Take take = run_take(wearer, {});
  EXPECT_EQ(take.status, 1) << take.output;
  EXPECT_NE(take.output.find("the pose was not still"), std::string::npos) << take.output;
  std::ifstream written(take.record_path);
  EXPECT_FALSE(written.good()) << "a refused take writes nothing";
}

}  // namespace
}  // namespace suitkf::hil

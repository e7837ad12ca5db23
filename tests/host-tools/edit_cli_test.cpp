// suitkf edit as a user runs it: the real binary on real clips (data/mocap/cmu), checking what it
// writes (same hierarchy, channel layout and frame count; uncertainty 0 is the identity), and how
// it fails on malformed input (one line naming file and line, exit code 2).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/log/log_writer.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf {
namespace {

struct CliRun {
  int exit_code;
  std::string output;  // stdout and stderr
};

CliRun run_cli(const std::string& args) {
  const std::string command = std::string(SUITKF_CLI) + " " + args + " 2>&1";
  CliRun r{-1, ""};
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string temp_path(const std::string& name) {
  return testing::TempDir() + "/suitkf_edit_cli_" + name;
}

bvh::Clip read(const std::string& path) {
  bvh::ParseResult r = bvh::read_file(path);
  EXPECT_TRUE(r.ok()) << path << ":" << r.error.line << ": " << r.error.message;
  return r.clip;
}

void expect_same_layout(const bvh::Clip& a, const bvh::Clip& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (size_t j = 0; j < a.joints.size(); ++j) {
    EXPECT_EQ(a.joints[j].name, b.joints[j].name);
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
    EXPECT_EQ(a.joints[j].channels, b.joints[j].channels);
    EXPECT_EQ(a.joints[j].end_sites.size(), b.joints[j].end_sites.size());
    EXPECT_LT((a.joints[j].offset - b.joints[j].offset).norm(), 1e-9);
  }
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_DOUBLE_EQ(a.frame_time_s, b.frame_time_s);
}

TEST(EditCli, FiltersEveryShippedClipKeepingItsLayout) {
  for (const char* clip : {"02_01", "02_03", "02_04", "02_05", "02_06", "07_01"}) {
    const std::string in = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/" + clip + ".bvh";
    const std::string out = temp_path(std::string(clip) + ".bvh");
    const CliRun r = run_cli("edit " + in + " -o " + out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    expect_same_layout(read(in), read(out));
  }
}

TEST(EditCli, ZeroUncertaintyWritesTheInputBack) {
  const std::string in = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_03.bvh";
  const std::string out = temp_path("identity.bvh");
  const CliRun r = run_cli("edit " + in + " -o " + out + " --uncertainty 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const bvh::Clip a = read(in), b = read(out);
  ASSERT_EQ(a.values.size(), b.values.size());
  double worst = 0;
  for (size_t i = 0; i < a.values.size(); ++i)
    worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
  EXPECT_LT(worst, 1e-3);
}

// The jitter line of --report: (noisy input, filtered).
std::pair<double, double> reported_jitter(const std::string& output) {
  std::istringstream lines(output);
  std::string line;
  double noisy = 0, filtered = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("jitter", 0) != 0) continue;
    std::istringstream numbers(line.substr(line.rfind(')') + 1));
    numbers >> noisy >> filtered;
  }
  return {noisy, filtered};
}

TEST(EditCli, ReportShowsLessJitterThanTheNoisyInput) {
  const std::string in = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh";
  const CliRun r =
      run_cli("edit " + in + " -o " + temp_path("report.bvh") + " --noise-deg 2 --seed 1 --report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto [noisy, filtered] = reported_jitter(r.output);
  EXPECT_GT(noisy, 0) << r.output;
  EXPECT_LT(filtered, noisy / 2) << r.output;
}

// The "RMS joint-angle error" line of --report: the filtered figure.
double reported_joint_error(const std::string& output) {
  std::istringstream lines(output);
  std::string line;
  double noisy = 0, filtered = 0;
  while (std::getline(lines, line)) {
    if (line.rfind("RMS joint-angle error", 0) != 0) continue;
    std::istringstream numbers(line.substr(line.rfind(')') + 1));
    numbers >> noisy >> filtered;
  }
  return filtered;
}

// A subject the CMU joint table was not written for (subject 6): in the filter the constraints
// double its error (docs/results.md), on the output they lower it, causal and smoothed.
TEST(EditCli, OnAnotherSubjectTheConstraintsOnTheOutputBeatNoneAndTheFedBackOnes) {
  const std::string in = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/06_01.bvh";
  for (const std::string smoother : {"none", "rts"}) {
    SCOPED_TRACE(smoother);
    const std::string base = "edit " + in + " -o " + temp_path("stage.bvh") +
                             " --noise-deg 2 --seed 1 --report --smoother " + smoother;
    const CliRun out = run_cli(base), in_filter = run_cli(base + " --constraint-stage filter"),
                 none = run_cli(base + " --constraints off");
    ASSERT_EQ(out.exit_code, 0) << out.output;
    ASSERT_EQ(in_filter.exit_code, 0) << in_filter.output;
    ASSERT_EQ(none.exit_code, 0) << none.output;
    const double e_out = reported_joint_error(out.output);
    EXPECT_GT(e_out, 0) << out.output;
    EXPECT_LT(e_out, reported_joint_error(none.output));
    EXPECT_LT(e_out, reported_joint_error(in_filter.output));
  }
  EXPECT_EQ(run_cli("edit " + in + " -o x.bvh --constraint-stage sideways").exit_code, 2);
}

// The two figures of `--report` for the hinges: {input, filtered} of the line starting `name`.
std::pair<double, double> reported_pair(const std::string& output, const std::string& name) {
  std::istringstream lines(output);
  std::string line;
  std::pair<double, double> out{-1, -1};
  while (std::getline(lines, line)) {
    if (line.rfind(name, 0) != 0) continue;
    std::istringstream numbers(line.substr(line.rfind(')', line.find("   (")) + 1));
    numbers >> out.first >> out.second;
  }
  return out;
}

TEST(EditCli, FittedAxesKeepTheFlexionAndRemoveMoreOffAxisRotationThanTheTable) {
  const std::string in = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/08_02.bvh";
  const std::string joints = temp_path("fitted.joints");
  const std::string base =
      "edit " + in + " -o " + temp_path("fit.bvh") + " --noise-deg 2 --seed 3 --report";
  const CliRun fit = run_cli(base + " --write-joints " + joints),
               table = run_cli(base + " --fit-axes off"),
               none = run_cli(base + " --constraints off");
  ASSERT_EQ(fit.exit_code, 0) << fit.output;
  ASSERT_EQ(table.exit_code, 0) << table.output;
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_NE(fit.output.find("LeftLeg             1 fitted"), std::string::npos) << fit.output;
  const auto angle_fit = reported_pair(fit.output, "hinge angle error");
  const auto angle_none = reported_pair(none.output, "hinge angle error");
  const auto off_fit = reported_pair(fit.output, "hinge off-axis rotation");
  const auto off_table = reported_pair(table.output, "hinge off-axis rotation");
  ASSERT_GT(angle_fit.second, 0) << fit.output;
  EXPECT_LE(angle_fit.second, angle_none.second * 1.005);
  EXPECT_LT(off_fit.second, off_table.second);
  EXPECT_LT(off_fit.second, 0.25 * off_fit.first) << "the input's off-axis rotation";

  // The joint file written is the one used: fed back, it reproduces the output.
  const CliRun replay = run_cli("edit " + in + " -o " + temp_path("replay.bvh") +
                                " --noise-deg 2 --seed 3 --report --constraints " + joints);
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NEAR(reported_pair(replay.output, "hinge angle error").second, angle_fit.second, 0.02);
  EXPECT_EQ(run_cli("edit " + in + " -o x.bvh --fit-axes maybe").exit_code, 2);
}

// The real 16-IMU recording (data/suit): its knees are hinges whatever the unknown mountings,
// its elbows are not (the forearm sensor turns with pronation), and the command says so.
TEST(CalibrateCli, FitsTheRecordedKneesAndRefusesTheElbowsWithTheReason) {
  const std::string rec = std::string(SUITKF_DATA_DIR) + "/suit/qmt_fullbody_16imu_100hz.csv";
  const CliRun r = run_cli("calibrate " + rec);
  EXPECT_EQ(r.exit_code, 1) << "a refused hinge fails the take: " << r.output;
  EXPECT_NE(r.output.find("RightLowerLeg  RightUpperLeg  fitted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("LeftLowerLeg   LeftUpperLeg   fitted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("LeftForeArm    LeftUpperArm   refused"), std::string::npos) << r.output;
  const size_t summary = r.output.find("(RMS): ");
  ASSERT_NE(summary, std::string::npos) << r.output;
  double uncalibrated = 0, calibrated = 0;
  ASSERT_EQ(std::sscanf(r.output.c_str() + summary, "(RMS): %lf deg uncalibrated, %lf",
                        &uncalibrated, &calibrated),
            2);
  EXPECT_LT(calibrated, 0.5 * uncalibrated);

  const CliRun few = run_cli("calibrate " + rec + " --functional-frames 0:30");
  EXPECT_EQ(few.exit_code, 1);
  EXPECT_NE(few.output.find("too few frames"), std::string::npos) << few.output;
  EXPECT_EQ(run_cli("calibrate " + rec + " --functional-frames 5:2").exit_code, 2);
  EXPECT_EQ(run_cli("calibrate " + rec + " --functional-frames 0:99999").exit_code, 2);
  EXPECT_EQ(run_cli("calibrate /nonexistent.csv").exit_code, 2);
}

// "NAME  before uncalibrated  after calibrated" of suitkf calibrate's DOF table.
std::pair<double, double> dof_row(const std::string& output, const std::string& name) {
  const size_t at = output.find("  " + name + " ");
  std::pair<double, double> v{-1, -1};
  if (at == std::string::npos) return v;
  std::sscanf(output.c_str() + at + name.size() + 2, "%lf uncalibrated %lf calibrated", &v.first,
              &v.second);
  return v;
}

// The whole calibration of the real recording: the still rows at its start (its sensors' fusion
// settles over the first half second, and the command refuses those rows), the heading from the
// knees, and suitkf edit replaying the written calibration.
TEST(CalibrateCli, CalibratesTheRecordingFromItsStillStartAndEditReplaysIt) {
  const std::string rec = std::string(SUITKF_DATA_DIR) + "/suit/qmt_fullbody_16imu_100hz.csv";
  const std::string map = std::string(SUITKF_DATA_DIR) + "/suit/qmt_fullbody_16imu.map";
  const std::string cal = temp_path("qmt.skcal");
  std::remove(cal.c_str());
  const CliRun settling =
      run_cli("calibrate " + rec + " --map " + map + " --pose-frames 0:100 -o " + cal);
  EXPECT_EQ(settling.exit_code, 1) << settling.output;
  EXPECT_NE(settling.output.find("moved during the pose"), std::string::npos) << settling.output;
  EXPECT_NE(settling.output.find("nothing written"), std::string::npos) << settling.output;
  EXPECT_FALSE(std::ifstream(cal).good());

  const CliRun r =
      run_cli("calibrate " + rec + " --map " + map + " --pose-frames 100:200 -o " + cal);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("the wearer faced"), std::string::npos) << r.output;
  for (const char* knee : {"RightLowerLeg", "LeftLowerLeg"}) {
    const auto [before, after] = dof_row(r.output, knee);
    EXPECT_GT(before, 40) << knee << "\n" << r.output;  // raw sensor frames: far off any hinge
    EXPECT_LT(after, 0.3 * before) << knee << "\n" << r.output;
  }

  const std::string out = temp_path("qmt.bvh");
  const CliRun edit = run_cli("edit " + rec + " --map " + map + " --calibration " + cal + " -o " +
                              out + " --report");
  ASSERT_EQ(edit.exit_code, 0) << edit.output;
  EXPECT_NE(edit.output.find("DOF violation, hinges"), std::string::npos) << edit.output;
  const bvh::Clip clip = read(out);
  EXPECT_EQ(clip.frame_count, 10000);
  EXPECT_EQ(clip.joints.size(), 23u);
  EXPECT_EQ(clip.joints[0].name, "Pelvis");
  EXPECT_NEAR(clip.frame_time_s, 0.01, 1e-9);

  // Bad input: one line with the reason, exit 2.
  std::ifstream in(cal, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes[30] = char(bytes[30] ^ 1);
  const std::string corrupt = temp_path("corrupt.skcal");
  std::ofstream(corrupt, std::ios::binary) << bytes;
  const CliRun bad = run_cli("edit " + rec + " --calibration " + corrupt + " -o " + out);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("corrupt"), std::string::npos) << bad.output;
  const std::string wrong_map = temp_path("wrong.map");
  std::ofstream(wrong_map) << "up z\nsensor hip Pelvis\nsensor tail L5\n";
  const CliRun missing =
      run_cli("calibrate " + rec + " --map " + wrong_map + " --pose-frames 100:200");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.output.find("\"tail\" is not in the recording"), std::string::npos)
      << missing.output;
  const std::string clip_path = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh";
  EXPECT_EQ(run_cli("edit " + clip_path + " --map " + map + " -o " + out).exit_code, 2);
  // --find-pose offers the still start the take above used (rows 100:200 inside one run).
  const CliRun find = run_cli("calibrate " + rec + " --map " + map + " --find-pose");
  ASSERT_EQ(find.exit_code, 0) << find.output;
  bool covers = false;
  for (size_t at = find.output.find("--pose-frames "); at != std::string::npos;
       at = find.output.find("--pose-frames ", at + 1)) {
    int first = -1, end = -1;
    if (std::sscanf(find.output.c_str() + at, "--pose-frames %d:%d", &first, &end) == 2)
      covers = covers || (first <= 100 && end >= 200);
  }
  EXPECT_TRUE(covers) << find.output;
  EXPECT_EQ(run_cli("calibrate " + rec + " -o " + cal).exit_code, 2);  // -o needs the pose
  EXPECT_EQ(run_cli("calibrate " + rec + " --pose-frames 100:20000").exit_code, 2);
}

// Any suit: four orientation-only sensors of the left leg under other names, in another column
// order, with their own map (a lower-body suit), calibrate as the full suit's do.
TEST(CalibrateCli, ALowerBodySuitOfOrientationsOnlyCalibratesWithItsOwnMap) {
  const std::string rec = std::string(SUITKF_DATA_DIR) + "/suit/qmt_fullbody_16imu_100hz.csv";
  std::ifstream in(rec);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) header.push_back(c);
  }
  const std::vector<std::pair<std::string, std::string>> keep = {{"lower_leg_left", "imu_c"},
                                                                 {"hip", "imu_a"},
                                                                 {"foot_left", "imu_d"},
                                                                 {"upper_leg_left", "imu_b"}};
  std::vector<size_t> columns;
  std::string text = "t";
  for (const auto& [from, to] : keep)
    for (const char* f : {"qw", "qx", "qy", "qz"}) {
      columns.push_back(
          size_t(std::find(header.begin(), header.end(), from + "." + f) - header.begin()));
      text += "," + to + "." + f;
    }
  text += "\n";
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    text += cells[0];
    for (size_t c : columns) text += "," + cells[c];
    text += "\n";
  }
  const std::string csv = temp_path("lower_body.csv"), map = temp_path("lower_body.map");
  std::ofstream(csv) << text;
  std::ofstream(map) << "topology suit23\nup z\nsensor imu_a Pelvis\nsensor imu_b LeftUpperLeg\n"
                        "sensor imu_c LeftLowerLeg\nsensor imu_d LeftFoot\n";
  const CliRun r = run_cli("calibrate " + csv + " --map " + map + " --pose-frames 100:200 -o " +
                           temp_path("lower_body.skcal"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("from 1 fitted hinges"), std::string::npos) << r.output;
  const auto [before, after] = dof_row(r.output, "LeftLowerLeg");
  EXPECT_LT(after, 0.3 * before) << r.output;
  const CliRun edit = run_cli("edit " + csv + " --map " + map + " --calibration " +
                              temp_path("lower_body.skcal") + " -o " + temp_path("lower_body.bvh"));
  EXPECT_EQ(edit.exit_code, 0) << edit.output;
}

TEST(EditCli, SensorNoiseTuningSmoothesTheNoisyInputToo) {
  const std::string in = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh";
  const CliRun r = run_cli("edit " + in + " -o " + temp_path("sensor_noise.bvh") +
                           " --noise-deg 2 --seed 1 --sensor-noise 2 --report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto [noisy, filtered] = reported_jitter(r.output);
  EXPECT_GT(noisy, 0) << r.output;
  EXPECT_LT(filtered, noisy / 2) << r.output;
  EXPECT_EQ(run_cli("edit " + in + " -o x.bvh --sensor-noise -1").exit_code, 2);
}

// --joint-noise: the optical capture's setting (joint_noise_settings) smooths the same noisy walk,
// and gives a different output from --sensor-noise (no blend of the parent's reference).
TEST(EditCli, JointNoiseTuningSmoothesAndExcludesSensorNoise) {
  const std::string in = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh";
  const CliRun r = run_cli("edit " + in + " -o " + temp_path("joint_noise.bvh") +
                           " --noise-deg 2 --seed 1 --joint-noise 2 --report");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto [noisy, filtered] = reported_jitter(r.output);
  EXPECT_LT(filtered, noisy / 2) << r.output;
  const CliRun s = run_cli("edit " + in + " -o " + temp_path("sensor_noise_2.bvh") +
                           " --noise-deg 2 --seed 1 --sensor-noise 2 --report");
  ASSERT_EQ(s.exit_code, 0) << s.output;
  EXPECT_NE(reported_jitter(s.output).second, filtered);
  for (const char* bad :
       {"--joint-noise -1", "--joint-noise x", "--joint-noise 2 --sensor-noise 2"})
    EXPECT_EQ(run_cli("edit " + in + " -o x.bvh " + bad).exit_code, 2) << bad;
}

TEST(EditCli, MalformedFileGetsOneLineWithItsLineNumberAndExitCode2) {
  const std::string bad = temp_path("bad.bvh");
  std::ofstream(bad)
      << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xrotation Yrotation\n}\n";
  const CliRun r = run_cli("edit " + bad + " -o " + temp_path("never.bvh"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(bad + ":5:"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

// A suitkf log as input: its pose frames on the suit's skeleton, filtered like a clip.
TEST(EditCli, EditsASuitkfLog) {
  const std::string log_path = temp_path("input.skflog");
  std::remove(log_path.c_str());
  log::LogWriter writer;
  std::string error;
  ASSERT_TRUE(writer.open(log_path, log::WriterOptions{}, &error)) << error;
  protocol::DeviceHello hello;
  hello.topology_hash = log::find_topology("suit23")->hash;
  hello.segment_count = 23;
  hello.frame_rate_hz = 100;
  uint8_t wire[protocol::kMaxWireFrameSize];
  protocol::EncodeResult e = protocol::encode_payload(hello, protocol::ByteSpan(wire));
  ASSERT_TRUE(writer.append_link_frame(0, 1, wire, e.size - 1, &error));
  const int frames = 120;
  for (int f = 0; f < frames; ++f) {
    protocol::PoseFrame p;
    p.sequence = static_cast<uint32_t>(f);
    p.timestamp_us = 10000ull * f;
    p.segment_count = 23;
    p.flags = protocol::kPoseRootPositionValid;
    p.root_position_mm[1] = 950;
    // The pelvis turns about Y; every other segment follows it (world = pelvis).
    const float half = 0.005f * f;
    for (int s = 0; s < 23; ++s) {
      p.segments[s].q_world_segment_q14[0] = protocol::to_q14(std::cos(half));
      p.segments[s].q_world_segment_q14[2] = protocol::to_q14(std::sin(half));
    }
    e = protocol::encode_payload(p, protocol::ByteSpan(wire));
    ASSERT_TRUE(writer.append_link_frame(0, 2 + f, wire, e.size - 1, &error));
  }
  ASSERT_TRUE(writer.close(&error));

  const std::string out = temp_path("from_log.bvh");
  const CliRun r = run_cli("edit " + log_path + " -o " + out + " --uncertainty 0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const bvh::Clip clip = read(out);
  ASSERT_EQ(clip.frame_count, frames);
  EXPECT_EQ(clip.joints[0].name, "Pelvis");
  EXPECT_NEAR(clip.frame_time_s, 0.01, 1e-12);
  // Uncertainty 0 reproduces the input: the pelvis's turn, 2 * 0.005 rad per frame.
  const Eigen::Quaterniond q = bvh::local_rotation(clip, frames - 1, 0);
  EXPECT_NEAR(Eigen::AngleAxisd(q).angle(), 0.01 * (frames - 1), 1e-3);
}

TEST(EditCli, BadUsageExitsWith2) {
  EXPECT_EQ(run_cli("edit").exit_code, 2);
  EXPECT_EQ(run_cli("edit in.bvh -o out.bvh --uncertainty -1").exit_code, 2);
  EXPECT_EQ(run_cli("edit in.bvh -o out.bvh --uncertainty abc").exit_code, 2);
  EXPECT_EQ(run_cli("frobnicate").exit_code, 2);
}

// Numbers that parse but that the run cannot use are refused up front, naming the option
// (issue 22: 1e39 overflowed the float uncertainty and exited 1 after the run, 1e20 of process
// noise exited 0 with output 100 degrees off, a seed of 0.5 or 1e300 became 0, --at 1e300 frame
// -2147483648, a negative --length or --noise-deg was taken).
TEST(EditCli, NumbersOutsideWhatTheRunCanUseExitWith2NamingTheOption) {
  const std::string in = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh";
  const std::pair<const char*, const char*> bad[] = {
      {"--uncertainty 1e39", "--uncertainty"},
      {"--position-uncertainty 1e300", "--position-uncertainty"},
      {"--process-noise 1e20", "--process-noise"},
      {"--weight -1", "--weight"},
      {"--noise-deg -1", "--noise-deg"},
      {"--sensor-noise 91", "--sensor-noise"},
      {"--seed 0.5", "--seed"},
      {"--seed 1e300", "--seed"},
      {"--seed -1", "--seed"},
      {"--transition IN --at 1e300", "--at"},
      {"--transition IN --at 10 --length -5", "--length"}};
  for (const auto& [args, option] : bad) {
    std::string a = args;
    const size_t at = a.find("IN");
    if (at != std::string::npos) a.replace(at, 2, in);
    const CliRun r = run_cli("edit " + in + " -o " + temp_path("never.bvh") + " " + a);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find(std::string("option ") + option), std::string::npos)
        << args << ": " << r.output;
  }
  EXPECT_EQ(run_cli("edit " + in + " -o " + temp_path("seeded.bvh") +
                    " --noise-deg 1 --seed 18446744073709551615 --uncertainty 100")
                .exit_code,
            0);
}

TEST(BenchCli, EstimatorBenchmarkPrintsOneJsonObjectWithEveryVariant) {
  const CliRun r = run_cli("bench estimator --json --frames 50");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key : {"\"float\"", "\"double\"", "\"fixed\"", "\"fixed+joints\"", "\"dense\"",
                          "\"monolithic\"", "\"segment_updates_per_s\"", "\"state_bytes_float\""})
    EXPECT_NE(r.output.find(key), std::string::npos) << key;
  EXPECT_EQ(r.output.front(), '{');
}

// The noise-derived setting's jitter at each noise level, in the JSON's order.
std::vector<double> causal_jitters(const std::string& json) {
  std::vector<double> out;
  const std::string key = "\"causal_jitter_deg_s2\":";
  for (size_t at = json.find(key); at != std::string::npos; at = json.find(key, at + 1))
    out.push_back(std::strtod(json.c_str() + at + key.size(), nullptr));
  return out;
}

TEST(BenchCli, AccuracyUncertaintyFactorSmoothsOursAndBadNumbersExitWith2) {
  const CliRun base = run_cli("bench accuracy --quick --json --out " + testing::TempDir());
  const CliRun wide =
      run_cli("bench accuracy --quick --json --uncertainty-factor 30 --out " + testing::TempDir());
  ASSERT_EQ(base.exit_code, 0) << base.output;
  ASSERT_EQ(wide.exit_code, 0) << wide.output;
  const std::vector<double> a = causal_jitters(base.output), b = causal_jitters(wide.output);
  // Two noise models at two levels each.
  ASSERT_EQ(a.size(), 4u) << base.output.substr(0, 400);
  ASSERT_EQ(b.size(), 4u);
  // Three times the uncertainty smooths more at every noise level.
  for (size_t k = 0; k < a.size(); ++k) EXPECT_LT(b[k], a[k]) << k;
  // The leave-one-subject-out table has both clips, each of its own subject.
  EXPECT_NE(base.output.find("\"held_out\": {\"clips\": [{\"clip\": \"02_01\", \"subject\": 2"),
            std::string::npos);
  EXPECT_NE(base.output.find("{\"clip\": \"07_01\", \"subject\": 7"), std::string::npos);
  for (const char* bad : {"--seed x", "--seed -1", "--seed 1.5", "--uncertainty-factor 0",
                          "--uncertainty-factor -3", "--uncertainty-factor 2x"}) {
    const CliRun r = run_cli(std::string("bench accuracy --quick ") + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.output.find("usage: suitkf bench accuracy"), std::string::npos) << bad;
  }
}

}  // namespace
}  // namespace suitkf

namespace suitkf {
namespace {

// The constraint goals that hold today, pinned as regressions (docs/results.md has the table).
TEST(FiguresCli, ConstraintsRemoveDofViolationsAndKeepJointsInRangeOnEveryClip) {
  const std::string out = temp_path("figures");
  const CliRun r = run_cli("figures --json --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  int rows = 0;
  for (size_t at = r.output.find("\"dof_reduction_pct\": "); at != std::string::npos;
       at = r.output.find("\"dof_reduction_pct\": ", at + 1)) {
    EXPECT_GE(std::stod(r.output.substr(at + 21)), 90.0) << r.output.substr(at - 120, 200);
    ++rows;
  }
  EXPECT_EQ(rows, 12);  // six clips, causal and smoothed
  // Foot skate of both walks at least 80 percent below the clip's own.
  for (size_t at = r.output.find("\"skate_in_m_s\": "); at != std::string::npos;
       at = r.output.find("\"skate_in_m_s\": ", at + 1)) {
    const double in = std::stod(r.output.substr(at + 16));
    const size_t o = r.output.find("\"skate_out_m_s\": ", at);
    EXPECT_LE(std::stod(r.output.substr(o + 17)), 0.2 * in) << r.output.substr(at, 80);
  }
  // The transition's steps (smoothed) no larger than the largest inside either clip.
  const size_t smoothed = r.output.find("\"boundary_step_smoothed_deg\": ");
  const size_t inside = r.output.find("\"largest_step_inside_deg\": ");
  ASSERT_NE(smoothed, std::string::npos);
  EXPECT_LE(std::stod(r.output.substr(smoothed + 30)), std::stod(r.output.substr(inside + 27)));
  for (size_t at = r.output.find("\"range_violations\": "); at != std::string::npos;
       at = r.output.find("\"range_violations\": ", at + 1))
    EXPECT_EQ(std::stoi(r.output.substr(at + 20)), 0);
  for (const char* svg :
       {"/figure4_uncertainty.svg", "/figure5_weights.svg", "/figure6_transition.svg"}) {
    std::ifstream f(out + svg);
    std::string head;
    std::getline(f, head);
    EXPECT_NE(head.find("<"), std::string::npos) << svg;
  }
}

}  // namespace
}  // namespace suitkf

namespace suitkf {
namespace {

// A calibrated suit's log replays its calibration: the simulated device (the firmware loop on
// the host, sensors mounted 20 deg off, the wearer calibrated through it) reports the record it
// runs on into the log; inspect shows it, export writes it, edit uses its axes for the log and
// for the exported clip, and refuses it for a clip on another skeleton.
TEST(LogCalibrationCli, ALogOfACalibratedSuitCarriesItsCalibrationToExportAndEdit) {
  const std::string clip = std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh";
  const std::string log = temp_path("calibrated.skflog"), cal = temp_path("calibrated.cal");
  const CliRun sim = run_cli("sim " + clip + " --board host --noise-deg 2 --mounting-deg 20 " +
                             "--calibrate t-pose --report " + temp_path("sim.json") + " --out " +
                             temp_path("sim.bvh") + " --log " + log);
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const CliRun inspect = run_cli("inspect " + log);
  EXPECT_NE(inspect.output.find("calibration reports:"), std::string::npos) << inspect.output;
  EXPECT_NE(inspect.output.find("valid for the suit"), std::string::npos) << inspect.output;
  const std::string exported = temp_path("calibrated.bvh");
  const CliRun exp = run_cli("export " + log + " -o " + exported + " --calibration-out " + cal);
  ASSERT_EQ(exp.exit_code, 0) << exp.output;
  const CliRun from_log = run_cli("edit " + log + " -o " + temp_path("from_log.bvh"));
  EXPECT_EQ(from_log.exit_code, 0) << from_log.output;
  EXPECT_NE(from_log.output.find("the wearer's calibration the device reported"), std::string::npos)
      << from_log.output;
  const CliRun from_clip =
      run_cli("edit " + exported + " --calibration " + cal + " -o " + temp_path("from_clip.bvh"));
  EXPECT_EQ(from_clip.exit_code, 0) << from_clip.output;
  EXPECT_EQ(read(temp_path("from_clip.bvh")).frame_count, read(exported).frame_count);
  const CliRun other =
      run_cli("edit " + clip + " --calibration " + cal + " -o " + temp_path("other.bvh"));
  EXPECT_EQ(other.exit_code, 2) << other.output;
  EXPECT_NE(other.output.find("suit's skeleton"), std::string::npos) << other.output;
}

}  // namespace
}  // namespace suitkf

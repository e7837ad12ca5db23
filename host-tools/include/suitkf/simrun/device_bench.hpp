// suitkf bench device: the boards' shipped defaults on the device path. Every clip runs through
// `suitkf sim` (the simulated suit into the real firmware, its pose frames logged) on each board,
// orientation only and with the gyro, twice: at the boards' defaults and with the constraint
// weight set to 0 over the link; the figures compare the two and the raw sensors.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::simrun {

struct DeviceBenchOptions {
  std::vector<std::string> clips;  // CLIP.bvh files
  std::vector<std::string> boards = {"host", "mps2-an386"};
  double noise_deg = 2.0;
  uint64_t seed = 1;
  std::string build_dir;  // where the board images are (default_image_path)
  std::string work_dir;   // logs and QEMU sockets
  // Also each row with its sensors mounted `mounting_deg` off and `suitkf sim --calibrate` (the
  // pose hold and the functional motion first: two sessions, about a minute in QEMU).
  bool calibration = true;
  double mounting_deg = 20.0;
};

struct DeviceRow {
  std::string clip, board;
  bool gyro = false;
  double raw_deg = 0;       // joint-angle RMS of the raw sensors, every sensed joint
  double weight0_deg = 0;   // the same loop with the constraint weight 0
  double defaults_deg = 0;  // the boards' defaults
  std::string worst_joint;  // the sensed joint whose defaults/raw ratio is the largest
  double worst_ratio = 0;
  // DOF violation at the hinges of both the clip's and the suit's tables (knees, elbows), and at
  // every hinge of the clip's (with CMU's forearm twist, a 3-DOF wrist on the suit).
  double dof_raw_deg = 0, dof_defaults_deg = 0;
  double dof_clip_hinges_raw_deg = 0, dof_clip_hinges_defaults_deg = 0;
  int frames_missed = 0;  // pose frames lost in any run
  // With calibration (options.calibration): the output of the mis-mounted, calibrated suit, and
  // the largest error of the joint axes the functional calibration found (-1: one refused).
  bool calibrated = false;
  double calibrated_deg = 0;
  double dof_calibrated_deg = 0;  // DOF violation at the knees and elbows, calibrated
  double axis_error_max_deg = 0;
};

// Runs every clip x board x {orientation, gyro} x {defaults, weight 0}; `progress` (may be null)
// is told each run's name. False with *error on the first failed run.
bool run_device_bench(const DeviceBenchOptions& options, std::vector<DeviceRow>* rows,
                      std::string* error, void (*progress)(const std::string&) = nullptr);

// The goals of issue 15, per row: defaults at most 0.95 x weight 0; at most 0.75 x raw
// orientation-only and 0.5 x raw with the gyro; no sensed joint worse than raw; DOF violation at
// most 20 % of raw; calibrated: the same bound against the raw error of the perfectly mounted
// sensors, every axis within 3 deg.
struct DeviceGoals {
  bool constraints_pay = false, beats_raw = false, no_joint_worse = false, dof = false;
  bool calibrated_beats_raw = false, axes = false;
};
DeviceGoals device_goals(const DeviceRow& row);

std::string device_bench_table(const DeviceBenchOptions& options,
                               const std::vector<DeviceRow>& rows);
std::string device_bench_json(const DeviceBenchOptions& options,
                              const std::vector<DeviceRow>& rows);

}  // namespace suitkf::simrun

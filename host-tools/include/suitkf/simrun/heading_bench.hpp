// suitkf bench heading (issue 17): long captures with the heading errors of sensors that have no
// magnetometer, or one near steel. A shipped clip is played forward and back (loop_clip) for
// `seconds` through `suitkf sim` with the boards' defaults, three times on the same noise draws:
//   - clean: no heading error (the reference);
//   - errors, the boards' loop (the heading alignment on);
//   - errors, the same loop with the heading alignment off (board host only: the images run the
//     boards' default).
// The errors: every sensor's heading walks (walk_deg_per_sqrt_s) from a constant offset drawn
// within +-offset_deg, and each sensor of `disturbed` (a shank, a forearm) turns by
// disturbance_deg for disturbance_s (a magnetic disturbance, 1-s ramps) from disturbance_at_s.
// Per sensed joint: the RMS error over the first and the last window, and for the joints of a
// disturbed sensor the time from the disturbance's end until the error is back near the clean
// run's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace suitkf::simrun {

struct HeadingBenchOptions {
  std::vector<std::string> clips;  // CLIP.bvh files, one capture each
  std::string board = "host";
  double seconds = 600;
  double window_s = 60;
  double noise_deg = 2.0;
  bool gyro = true;
  double walk_deg_per_sqrt_s = 0.3;
  double offset_deg = 30;
  std::vector<std::string> disturbed = {"LeftLowerLeg", "RightForeArm"};  // suit segments
  double disturbance_deg = 30;
  double disturbance_s = 10;
  double disturbance_at_s = -1;  // < 0: at half the capture
  uint64_t seed = 1;
  std::string build_dir;  // where the board images are (default_image_path)
  std::string work_dir;   // logs and QEMU sockets
};

// Within this of the clean run's error, held for kRecoveryHoldS, a joint has recovered.
inline constexpr double kRecoveredWithinDeg = 1.0;
inline constexpr double kRecoveryHoldS = 1.0;

struct HeadingJoint {
  std::string joint;  // the clip's joint
  int dof = 3;        // its suit joint's: 1 a hinge, 2 a two-axis joint, 3 a ball joint (or root)
  // RMS error (deg) over the first and the last window.
  double clean_first = 0, clean_last = 0;  // no heading error
  double raw_first = 0, raw_last = 0;      // the raw sensors, with the errors
  double on_first = 0, on_last = 0;        // the boards' loop, with the errors
  double off_first = -1, off_last = -1;    // without the heading alignment (-1: not run)
  // A joint of a disturbed sensor: seconds from the disturbance's end until recovered (-1: not
  // such a joint; -2: not within the capture).
  double recovery_on_s = -1, recovery_off_s = -1;
};

struct HeadingCapture {
  std::string clip, board;
  double seconds = 0, window_s = 0, disturbance_end_s = 0;
  std::vector<HeadingJoint> joints;
};

// Runs every clip; `progress` (may be null) is told each run's name. False with *error on the
// first failed run.
bool run_heading_bench(const HeadingBenchOptions& options, std::vector<HeadingCapture>* captures,
                       std::string* error, void (*progress)(const std::string&) = nullptr);

// Issue 17's goals for a joint: hinges and two-axis joints at most 1.25 x the clean run over the
// last window; ball joints no worse than raw.
inline constexpr double kHeadingGoalRatio = 1.25;
bool heading_goal_met(const HeadingJoint& joint);

std::string heading_bench_table(const HeadingBenchOptions& options,
                                const std::vector<HeadingCapture>& captures);
std::string heading_bench_json(const HeadingBenchOptions& options,
                               const std::vector<HeadingCapture>& captures);

}  // namespace suitkf::simrun

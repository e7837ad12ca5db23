// One simulated run, end to end: a mocap clip's motion -> the suit's sensors (a sensor model per
// segment, seeded) at the board's loop rate -> their sensor protocol's bytes -> the real
// firmware (an MCU image in QEMU, or the same loop built for the host) -> its pose frames through
// a LinkSession into a suitkf log -> read back, resampled to the clip's frames and written in the
// clip's skeleton -> figures against the clip (the ground truth).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/simrun/board_runner.hpp"
#include "suitkf/simrun/clip_input.hpp"
#include "suitkf/simrun/functional_calibration.hpp"
#include "suitkf/simrun/link_log.hpp"
#include "suitkf/simrun/recording_figures.hpp"
#include "suitkf/simrun/sim_figures.hpp"
#include "suitkf/simrun/suit_sensor_model.hpp"

namespace suitkf::simrun {

struct SimOptions {
  std::string input;  // CLIP.bvh
  std::string board = "mps2-an386";
  std::string protocol = "xbus";
  std::string transport = "uart";
  SuitSensorModel model;  // uniform_sensor_model(...) then the file and the command line
  uint64_t seed = 1;
  int first_frame = 1;           // the CMU clips' frame 0 is a T-pose, not motion (clip_input.hpp)
                                 // a suit recording (SUIT.csv): its first row
  int frames = 0;                // a suit recording: its rows used (0: to the end)
  double loop_s = 0;             // a clip: > 0 plays it forward and back this long (loop_clip)
  std::string log_path;          // required
  BoardRunOptions run;           // the image, QEMU, the work directory
  float uncertainty = -1;        // >= 0: SetUncertainty(all segments) after Start
  float constraint_weight = -1;  // >= 0: SetConstraintWeight(all segments) after Start
  // The wearer's calibration first (a clip only; the suit's frames are the clip's joints', no
  // retarget knowledge of its hinges): a session of kCalibrationPoseHoldS in the T-pose with
  // CalibrateMounting(T-pose) after Start and then the functional motion, from whose stream the
  // host fits the joint axes (functional_calibration.hpp); then the clip's session with the axes
  // sent as SetJointAxis before Start, the pose hold and calibration again (a suit put on anew
  // keeps its joint axes, not its mountings), and the turn into the clip. The figures cover the
  // clip only.
  bool calibrate = false;
};

// The calibration's pose hold and the turn into the motion (s): the device averages the first
// second of the hold after the command (firmware/mounting_calibration.hpp), the rest is margin
// for a link that delivers the command late.
constexpr double kCalibrationPoseHoldS = 2.0;
constexpr double kCalibrationTurnS = 1.0;

struct SimResult {
  ClipInput input;
  // The raw sensors and the controller's output, in the clip's skeleton (a suit recording: in the
  // suit's, at the board's rate).
  bvh::Clip raw_clip, out_clip;
  SimFigures figures;                  // a clip: against its ground truth
  RecordingFigures recording_figures;  // a suit recording (input.recording): raw vs filtered
  LoggedRun logged;
  BoardRun board;
  int board_frames = 0;  // frames the sensors sent (at the board rate)
  double board_rate_hz = 0;
  long sensor_messages = 0, sensor_bytes = 0;
  long model_dropouts = 0, model_spikes = 0, model_twists = 0;
  int frames_received = 0, frames_held = 0;  // of board_frames, in the log
  bool started = false;                      // Start was acked kOk
  bool calibrated = false;                   // CalibrateMounting was acked kOk
  int calibration_frames = 0;                // board frames of the calibration, before the clip
  // --calibrate: the functional calibration's joints (true and fitted axes), sent to the device
  // as SetJointAxis before the clip's session, and that session's log.
  std::vector<FunctionalJoint> functional_joints;
  // The wearer's facing in the pose: the simulator's, and the one found and sent (SetFacing).
  double facing_true_deg = 0, facing_fitted_deg = 0;
  int facing_hinges = 0;
  std::string calibration_log;
  int commands_failed = 0;  // other commands not acked kOk
  bool bad_input = false;   // the failure was an option or the input file, not the run
};

// False with *error (and a partial *out) when a step fails; a bad option is reported before
// anything runs.
bool run_simulation(const SimOptions& options, SimResult* out, std::string* error);

}  // namespace suitkf::simrun

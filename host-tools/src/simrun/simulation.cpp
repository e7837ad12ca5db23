#include "suitkf/simrun/simulation.hpp"

#include <algorithm>

#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/firmware/end_of_input.hpp"
#include "suitkf/simrun/device_motion.hpp"
#include "suitkf/simrun/recording_input.hpp"
#include "suitkf/simrun/sensor_protocol.hpp"
#include "suitkf/simrun/suit_sensors.hpp"

namespace suitkf::simrun {
namespace {

constexpr uint32_t kFirstSampleTimeUs = 1000000;  // the sensors' clock at frame 0
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::string describe_run(const SimOptions& o) {
  return "suitkf sim: " + o.input + " on " + o.board + " (" + o.protocol + " over " + o.transport +
         "), seed " + std::to_string(o.seed);
}

protocol::Command all_segments(protocol::CommandCode code, float value) {
  protocol::Command c;
  c.code = code;
  c.segment = protocol::kAllSegments;
  c.value = value;
  return c;
}

protocol::Command calibrate_in_t_pose() {
  protocol::Command c;
  c.code = protocol::CommandCode::kCalibrateMounting;
  c.pose = protocol::CalibrationPose::kTPose;
  return c;
}

// The wearer's facing found by the functional calibration, for the pose the device now holds.
protocol::Command set_facing(double facing_deg) {
  protocol::Command c;
  c.code = protocol::CommandCode::kSetFacing;
  c.value = static_cast<float>(facing_deg * kDegToRad);
  return c;
}

// The fitted axes of the functional calibration, one command per allowed axis.
std::vector<protocol::Command> joint_axis_commands(const std::vector<FunctionalJoint>& joints) {
  std::vector<protocol::Command> out;
  for (const FunctionalJoint& j : joints) {
    if (j.fitted.outcome != calibration::AxisFitOutcome::kFitted) continue;
    for (int a = 0; a < j.fitted.joint.dof; ++a) {
      protocol::Command c;
      c.code = protocol::CommandCode::kSetJointAxis;
      c.segment = static_cast<uint8_t>(j.segment);
      c.axis = static_cast<uint8_t>(a);
      for (int k = 0; k < 3; ++k) c.vector[k] = j.fitted.joint.axes[a][k];
      out.push_back(c);
    }
  }
  return out;
}

// One session of the suit on the board: the sensors over `truth`, the commands (settings first,
// then Start: the board takes the settings while idle, so they hold from the first frame on
// whenever its UART delivers them; QEMU's pace depends on the host's load), the device's stream
// logged to `log_path` and read back. tokens[k] is commands[k]'s.
struct Session {
  SuitReadings readings;
  long sensor_messages = 0, sensor_bytes = 0;
  BoardRun board;
  LoggedRun logged;
  std::vector<uint16_t> tokens;

  // The Ack of commands[k]: kOk, or false when it failed or never came.
  bool acked_ok(size_t k) const {
    for (const protocol::Ack& a : logged.acks)
      if (a.token == tokens[k]) return a.result == protocol::AckResult::kOk;
    return false;
  }
};

bool run_session(const SimOptions& o, const BoardInfo& board, const SensorProtocol& protocol,
                 const OrientationSeq& truth, const std::vector<bool>& silent,
                 const std::vector<protocol::Command>& commands, const std::string& log_path,
                 const std::string& event, double rate_hz, Session* out, std::string* error) {
  out->readings = simulate_suit_sensors(truth, rate_hz, o.model, o.seed);
  for (std::vector<sim::SensorReading>& frame : out->readings.frames) {
    for (size_t s = 0; s < silent.size(); ++s) frame[s].present = frame[s].present && !silent[s];
  }
  SensorBytes bytes;
  if (!encode_sensor_stream(protocol, out->readings, rate_hz, kFirstSampleTimeUs, &bytes, error))
    return false;
  // The stream's end, as the bus master says it: the QEMU images pace their clock on the sensor
  // UART and end (semihosting) once it has come; the host build's decoder passes it over.
  bytes.bytes.insert(bytes.bytes.end(), firmware::kEndOfInput,
                     firmware::kEndOfInput + firmware::kEndOfInputSize);
  out->sensor_messages = bytes.messages;
  out->sensor_bytes = static_cast<long>(bytes.bytes.size());
  SimLink link;
  if (!link.open(log_path, event, error)) return false;
  out->tokens.assign(commands.size(), 0);
  for (size_t k = 0; k < commands.size(); ++k)
    if (!link.send(commands[k], &out->tokens[k], error)) return false;
  const int frames = static_cast<int>(out->readings.frames.size());
  BoardRunOptions run = o.run;
  run.max_frames = static_cast<uint32_t>(frames) + 1000;
  run.sensor_frame_ends = bytes.frame_ends;
  run.rate_hz = rate_hz;
  run.frames = static_cast<uint32_t>(frames);
  out->board = run_board(board, run, bytes.bytes, link.commands_for_device());
  // The log keeps what the device sent even when its run failed: evidence.
  const bool logged = link.finish(out->board.device_bytes, &out->logged, error);
  if (!out->board.error.empty()) {
    *error = o.board + ": " + out->board.error + " (" +
             std::to_string(out->logged.stream.poses.size()) + " pose frames logged)";
    return false;
  }
  return logged;
}

// The functional calibration's session (the pose hold, then every joint's functional motion),
// streamed with the constraints off so that the fit sees the sensors' motion and not the table's.
bool run_functional_calibration(const SimOptions& o, const BoardInfo& board,
                                const SensorProtocol& protocol, SimResult* out,
                                std::string* error) {
  FunctionalSession session = functional_session(out->input, *o.model.suit, kCalibrationPoseHoldS);
  const std::vector<protocol::Command> commands = {
      all_segments(protocol::CommandCode::kSetConstraintWeight, 0.0f),
      [] {
        protocol::Command c;
        c.code = protocol::CommandCode::kStart;
        return c;
      }(),
      calibrate_in_t_pose()};
  Session run;
  const std::string log_path = o.log_path + ".calibration";
  if (!run_session(o, board, protocol, session.truth_board, {}, commands, log_path,
                   describe_run(o) + ", functional calibration", out->board_rate_hz, &run, error))
    return false;
  if (!run.acked_ok(1) || !run.acked_ok(2)) {
    *error = o.board + ": the calibration session was not acknowledged (Start, CalibrateMounting)";
    return false;
  }
  const int frames = static_cast<int>(run.readings.frames.size());
  fit_functional_axes(device_motion(run.logged.stream, frames, *o.model.suit).world, *o.model.suit,
                      boards::kSuitTPose, &session);
  out->functional_joints = session.joints;
  out->facing_true_deg = session.facing_true_rad / kDegToRad;
  out->facing_fitted_deg = session.facing_fitted_rad / kDegToRad;
  out->facing_hinges = session.facing_hinges;
  out->calibration_log = log_path;
  return true;
}

void drop_front(OrientationSeq* seq, int frames) {
  seq->erase(seq->begin(), seq->begin() + std::min<size_t>(seq->size(), size_t(frames)));
}

// A suit recording's sensors without data send nothing (the clips drive every sensor).
std::vector<bool> silent_sensors(const ClipInput& in) {
  std::vector<bool> silent(in.recorded.size());
  for (size_t s = 0; s < silent.size(); ++s) silent[s] = !in.recorded[s];
  return silent;
}

}  // namespace

bool run_simulation(const SimOptions& o, SimResult* out, std::string* error) {
  out->bad_input = true;
  const BoardInfo* board = find_board(o.board);
  SensorProtocol protocol;
  if (board == nullptr) {
    *error = "unknown board '" + o.board + "'";
    return false;
  }
  if (!parse_sensor_protocol(o.protocol, &protocol)) {
    *error = "unknown sensor protocol '" + o.protocol + "' (this simulator speaks xbus)";
    return false;
  }
  if (o.transport != "uart") {
    *error = "unknown transport '" + o.transport + "' (the boards' sensor bus is a uart)";
    return false;
  }
  if (o.model.suit == nullptr || o.log_path.empty()) {
    *error = "no sensor model or no log path";
    return false;
  }
  out->board_rate_hz = board_rate_hz(*board);
  const bool loaded = is_suit_recording(o.input)
                          ? load_recording_input(o.input, out->board_rate_hz, o.first_frame,
                                                 o.frames, &out->input, error)
                          : load_clip_input(o.input, out->board_rate_hz, o.first_frame, &out->input,
                                            error, !o.calibrate, o.loop_s);
  if (!loaded) return false;
  if (o.calibrate && out->input.recording) {
    *error = "--calibrate needs a clip (a recording has no calibration pose marked)";
    return false;
  }
  if (o.calibrate) {
    out->calibration_frames =
        prepend_calibration_pose(&out->input, kCalibrationPoseHoldS, kCalibrationTurnS);
  }
  out->bad_input = false;
  const ClipInput& in = out->input;
  std::vector<protocol::Command> commands;
  if (o.calibrate) {
    if (!run_functional_calibration(o, *board, protocol, out, error)) return false;
    commands = joint_axis_commands(out->functional_joints);
  }
  if (o.uncertainty >= 0)
    commands.push_back(all_segments(protocol::CommandCode::kSetUncertainty, o.uncertainty));
  if (o.constraint_weight >= 0) {
    commands.push_back(
        all_segments(protocol::CommandCode::kSetConstraintWeight, o.constraint_weight));
  }
  const size_t start = commands.size();
  commands.push_back(protocol::Command{});  // kStart
  if (o.calibrate) {
    commands.push_back(calibrate_in_t_pose());
    commands.push_back(set_facing(out->facing_fitted_deg));  // arrives during the hold
  }
  const std::vector<bool> silent = silent_sensors(in);
  Session run;
  if (!run_session(o, *board, protocol, in.truth_board, silent, commands, o.log_path,
                   describe_run(o), out->board_rate_hz, &run, error)) {
    out->board = run.board;
    out->logged = run.logged;
    return false;
  }
  const SuitReadings& readings = run.readings;
  out->board_frames = static_cast<int>(readings.frames.size());
  out->model_dropouts = readings.dropped;
  out->model_spikes = readings.spikes;
  out->model_twists = readings.twists;
  out->sensor_messages = run.sensor_messages;
  out->sensor_bytes = run.sensor_bytes;
  out->board = run.board;
  out->logged = run.logged;
  out->started = run.acked_ok(start);
  out->calibrated = o.calibrate && run.acked_ok(start + 1);
  for (size_t k = 0; k < commands.size(); ++k)
    if (k != start && !(o.calibrate && k == start + 1)) out->commands_failed += !run.acked_ok(k);
  if (!out->started) {
    *error = o.board + ": the device did not acknowledge Start";
    return false;
  }
  if (o.calibrate && !out->calibrated) {
    *error = o.board + ": the device did not acknowledge CalibrateMounting with ok";
    return false;
  }
  DeviceMotion device = device_motion(out->logged.stream, out->board_frames, *o.model.suit);
  out->frames_received = device.received;
  out->frames_held = device.held;
  OrientationSeq raw = raw_motion(readings, *o.model.suit, silent);
  // The figures are the clip's: the calibration before it is left out.
  drop_front(&device.world, out->calibration_frames);
  drop_front(&raw, out->calibration_frames);
  if (in.recording) {
    out->out_clip = motion_to_suit_clip(device.world, *o.model.suit, out->board_rate_hz);
    out->raw_clip = motion_to_suit_clip(raw, *o.model.suit, out->board_rate_hz);
    return compute_recording_figures(raw, device.world, *o.model.suit, in.recorded,
                                     out->board_rate_hz, &out->recording_figures, error);
  }
  out->out_clip = motion_to_clip(device.world, in);
  out->raw_clip = motion_to_clip(raw, in);
  return compute_figures(in.clip, out->raw_clip, out->out_clip, in.map, in.first_frame,
                         &out->figures, error);
}

}  // namespace suitkf::simrun

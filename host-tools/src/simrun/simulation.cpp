#include "suitkf/simrun/simulation.hpp"

#include <algorithm>

#include "suitkf/firmware/end_of_input.hpp"
#include "suitkf/simrun/device_motion.hpp"
#include "suitkf/simrun/recording_input.hpp"
#include "suitkf/simrun/sensor_protocol.hpp"
#include "suitkf/simrun/suit_sensors.hpp"

namespace suitkf::simrun {
namespace {

constexpr uint32_t kFirstSampleTimeUs = 1000000;  // the sensors' clock at frame 0

// Settings first, then Start: the board takes the settings while idle, so they hold from the
// first frame on whenever its UART delivers them (QEMU's pace depends on the host's load).
bool send_commands(const SimOptions& o, SimLink* link, uint16_t* start_token,
                   uint16_t* calibrate_token, std::string* error) {
  uint16_t token = 0;
  if (o.uncertainty >= 0) {
    protocol::Command c;
    c.code = protocol::CommandCode::kSetUncertainty;
    c.segment = protocol::kAllSegments;
    c.value = o.uncertainty;
    if (!link->send(c, &token, error)) return false;
  }
  if (o.constraint_weight >= 0) {
    protocol::Command c;
    c.code = protocol::CommandCode::kSetConstraintWeight;
    c.segment = protocol::kAllSegments;
    c.value = o.constraint_weight;
    if (!link->send(c, &token, error)) return false;
  }
  protocol::Command start;
  start.code = protocol::CommandCode::kStart;
  if (!link->send(start, start_token, error)) return false;
  if (!o.calibrate) return true;
  protocol::Command calibrate;
  calibrate.code = protocol::CommandCode::kCalibrateMounting;
  calibrate.pose = protocol::CalibrationPose::kTPose;
  return link->send(calibrate, calibrate_token, error);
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

std::string describe_run(const SimOptions& o) {
  return "suitkf sim: " + o.input + " on " + o.board + " (" + o.protocol + " over " + o.transport +
         "), seed " + std::to_string(o.seed);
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
                                            error, !o.calibrate);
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
  SuitReadings readings =
      simulate_suit_sensors(in.truth_board, out->board_rate_hz, o.model, o.seed);
  const std::vector<bool> silent = silent_sensors(in);
  for (std::vector<sim::SensorReading>& frame : readings.frames) {
    for (size_t s = 0; s < silent.size(); ++s) frame[s].present = frame[s].present && !silent[s];
  }
  out->board_frames = static_cast<int>(readings.frames.size());
  out->model_dropouts = readings.dropped;
  out->model_spikes = readings.spikes;
  out->model_twists = readings.twists;
  SensorBytes bytes;
  if (!encode_sensor_stream(protocol, readings, out->board_rate_hz, kFirstSampleTimeUs, &bytes,
                            error)) {
    return false;
  }
  // The stream's end, as the bus master says it: the QEMU images pace their clock on the sensor
  // UART and end (semihosting) once it has come; the host build's decoder passes it over.
  bytes.bytes.insert(bytes.bytes.end(), firmware::kEndOfInput,
                     firmware::kEndOfInput + firmware::kEndOfInputSize);
  out->sensor_messages = bytes.messages;
  out->sensor_bytes = static_cast<long>(bytes.bytes.size());

  SimLink link;
  uint16_t start_token = 0, calibrate_token = 0;
  if (!link.open(o.log_path, describe_run(o), error) ||
      !send_commands(o, &link, &start_token, &calibrate_token, error)) {
    return false;
  }
  BoardRunOptions run = o.run;
  run.max_frames = static_cast<uint32_t>(out->board_frames) + 1000;
  run.sensor_frame_ends = bytes.frame_ends;
  run.rate_hz = out->board_rate_hz;
  run.frames = static_cast<uint32_t>(out->board_frames);
  out->board = run_board(*board, run, bytes.bytes, link.commands_for_device());
  // The log keeps what the device sent even when its run failed: evidence.
  const bool logged = link.finish(out->board.device_bytes, &out->logged, error);
  if (!out->board.error.empty()) {
    *error = o.board + ": " + out->board.error + " (" +
             std::to_string(out->logged.stream.poses.size()) + " pose frames logged)";
    return false;
  }
  if (!logged) return false;
  for (const protocol::Ack& a : out->logged.acks) {
    if (a.token == start_token) {
      out->started = a.result == protocol::AckResult::kOk;
    } else if (o.calibrate && a.token == calibrate_token) {
      out->calibrated = a.result == protocol::AckResult::kOk;
    } else {
      out->commands_failed += a.result != protocol::AckResult::kOk;
    }
  }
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

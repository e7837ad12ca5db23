// Serves one host command at a frame boundary and says what to answer. The loop calls it only
// between frames, so a setting never changes in the middle of a filter step, and the frame after
// the Ack is the first one computed with it.
#pragma once

#include <cstdint>

#include "suitkf/firmware/board_control.hpp"
#include "suitkf/firmware/estimation.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::firmware {

// Start/stop state of the loop (device_loop.hpp acts on the transitions).
struct StreamState {
  bool running = false;    // sampling and estimating
  bool streaming = false;  // sending pose frames
  bool restart = false;    // set by Start when estimation begins anew (frame numbering too)
  bool reboot = false;     // reboot to the bootloader once the Ack is out
  // The command's Ack comes later, from the loop (a mounting calibration, after the hold).
  bool ack_deferred = false;
  // The wearer's calibration changed (an axis, the facing): the loop stores it once the
  // frame boundary's commands are served.
  bool calibration_changed = false;
};

template <class S, int N>
protocol::AckResult handle_command(const protocol::Command& cmd, bool run_without_host,
                                   const BoardControl* board, uint32_t hold_frames,
                                   Estimation<S, N>* est, StreamState* state) {
  using protocol::AckResult;
  using protocol::CommandCode;
  switch (cmd.code) {
    case CommandCode::kStart:
      if (!state->running) {
        if (est->reset() != Status::kOk) return AckResult::kFailed;
        state->running = true;
        state->restart = true;
      }
      state->streaming = true;
      return AckResult::kOk;
    case CommandCode::kStop:
      state->streaming = false;
      if (!run_without_host) state->running = false;
      return AckResult::kOk;
    case CommandCode::kSetUncertainty:
    case CommandCode::kSetConstraintWeight: {
      const bool all = cmd.segment == protocol::kAllSegments;
      if (!all && cmd.segment >= est->count()) return AckResult::kBadArgument;
      const int first = all ? 0 : cmd.segment;
      const int last = all ? est->count() - 1 : cmd.segment;
      for (int i = first; i <= last; ++i) {
        const Status st = cmd.code == CommandCode::kSetUncertainty
                              ? est->set_uncertainty(i, cmd.value)
                              : est->set_constraint_weight(i, cmd.value);
        if (st != Status::kOk) return AckResult::kBadArgument;
      }
      return AckResult::kOk;
    }
    case CommandCode::kCalibrateMounting:
      if (!state->running) return AckResult::kBusy;  // no samples to calibrate from
      if (!est->begin_calibration(cmd.pose == protocol::CalibrationPose::kTPose, hold_frames))
        return AckResult::kBusy;  // one already holding (or no reference for the pose)
      state->ack_deferred = true;
      return AckResult::kOk;
    case CommandCode::kSetJointAxis:
      if (est->set_joint_axis(cmd.segment, cmd.axis, cmd.vector) != Status::kOk)
        return AckResult::kBadArgument;
      state->calibration_changed = true;
      return AckResult::kOk;
    case CommandCode::kSetFacing:
      // No pose calibrated yet: nothing to turn (kBusy, as a calibration while idle).
      if (est->set_facing(cmd.value) != Status::kOk) return AckResult::kBusy;
      // A pose still held saves with its solution.
      if (!est->calibrating()) state->calibration_changed = true;
      return AckResult::kOk;
    case CommandCode::kSetMounting:
      if (est->calibrating()) return AckResult::kBusy;  // the hold's solution would overwrite it
      if (est->set_mounting(cmd.segment, cmd.quaternion) != Status::kOk)
        return AckResult::kBadArgument;
      state->calibration_changed = true;
      return AckResult::kOk;
    case CommandCode::kRebootToBootloader:
      if (board == nullptr || !board->has_bootloader()) return AckResult::kUnsupported;
      state->reboot = true;
      return AckResult::kOk;
  }
  return AckResult::kBadArgument;
}

}  // namespace suitkf::firmware

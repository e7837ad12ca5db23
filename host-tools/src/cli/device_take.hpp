// The wearer's calibration taken on a live suit (suitkf calibrate --device): over the suit link,
// with the device's constraints off, the wearer stands in the pose while the device solves the
// mountings (kCalibrateMounting), then performs the functional motion while the host records the
// stream; the host fits every hinge's and two-axis joint's axes and the wearer's facing
// (calibration/streamed_functional_fit.hpp), sends them (kSetFacing, kSetJointAxis), and reads
// back the record the device stored (its calibration report, firmware 0.4). The guide tells the
// wearer what to do and counts down; a bad take is refused with its reason.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "suitkf/calibration/streamed_functional_fit.hpp"
#include "suitkf/firmware/calibration_record.hpp"
#include "suitkf/firmware/suit_config.hpp"
#include "suitkf/logger/link_session.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::cli {

struct TakeSettings {
  protocol::CalibrationPose pose = protocol::CalibrationPose::kNPose;
  double countdown_s = 3;       // before the pose hold
  double motion_s = 20;         // the functional motion's recording
  float restore_weight = 1.0f;  // the constraint weight the device gets back (the boards' 1)
  bool partial = false;         // keep the joints that were fitted when others were not
  // A segment whose orientation moved more than this (RMS about its mean) during the pose hold
  // spoils its mounting: the take is refused (pose_calibration.hpp's bound).
  double still_rms_deg = 5.0;
  calibration::StreamedFitSettings fit;
};

struct HoldFigures {
  int segment = -1;
  double moved_rms_deg = 0;  // about the mean over the hold
  double fresh_share = 0;    // of the hold's frames with a fresh sample
};

struct TakeResult {
  bool ok = false;
  std::string refusal;  // why not, for the wearer (empty when ok)
  std::vector<HoldFigures> hold;
  int motion_frames = 0;
  calibration::StreamedFunctionalFit fit;
  std::vector<int> sent;  // segments whose axes the device took
  bool has_record = false;
  std::vector<uint8_t> record_bytes;  // the device's stored record, as reported
  firmware::CalibrationRecord record;
};

struct UploadResult {
  bool ok = false;
  std::string error;
  int mountings = 0, axes = 0;  // commands sent
};

// Restores a stored calibration (suitkf calibrate -o, export --calibration-out) on a device:
// every sensed segment's mounting (kSetMounting) and every hinge's and two-axis joint's axes
// (kSetJointAxis), then checks the record the device reports back against it, bit for bit.
// Leaves the device stopped.
UploadResult upload_calibration(logger::LinkSession& link, const firmware::SuitConfig& suit,
                                const firmware::CalibrationRecord& record);

// `link` is connected to a device that has sent its hello; `suit` is the host's model of it (the
// hello's topology hash checked by the caller). The guide's lines go to `guide`.
TakeResult run_device_take(logger::LinkSession& link, const firmware::SuitConfig& suit,
                           const TakeSettings& settings, std::FILE* guide);

}  // namespace suitkf::cli

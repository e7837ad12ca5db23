#include "device_take.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "suitkf/firmware/mounting_calibration.hpp"

namespace suitkf::cli {
namespace {

using Clock = std::chrono::steady_clock;
using protocol::AckResult;
using protocol::CommandCode;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr uint32_t kAckTimeoutMs = 2000;
constexpr double kHoldS = firmware::kCalibrationHoldS;
constexpr double kReportTimeoutS = 3.0;   // 8 chunks at one per pose frame, and slack
constexpr double kMotionReminderS = 5.0;  // how often the guide tells the time left
constexpr double kMovingMarginS = 0.2;    // StreamedFitSettings::margin_frames, in time

const char* command_name(CommandCode c) {
  switch (c) {
    case CommandCode::kStart:
      return "Start";
    case CommandCode::kStop:
      return "Stop";
    case CommandCode::kSetUncertainty:
      return "SetUncertainty";
    case CommandCode::kSetConstraintWeight:
      return "SetConstraintWeight";
    case CommandCode::kCalibrateMounting:
      return "CalibrateMounting";
    case CommandCode::kRebootToBootloader:
      return "RebootToBootloader";
    case CommandCode::kSetJointAxis:
      return "SetJointAxis";
    case CommandCode::kSetFacing:
      return "SetFacing";
    case CommandCode::kSetMounting:
      return "SetMounting";
  }
  return "?";
}

const char* result_name(AckResult r) {
  switch (r) {
    case AckResult::kOk:
      return "ok";
    case AckResult::kBadArgument:
      return "bad argument";
    case AckResult::kBusy:
      return "busy";
    case AckResult::kUnsupported:
      return "unsupported";
    case AckResult::kFailed:
      return "failed";
  }
  return "?";
}

// Reads the link for `seconds`; false with the reason when it fails.
bool pump_for(logger::LinkSession& link, double seconds, std::string* error) {
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(seconds));
  while (Clock::now() < end) {
    const hal::IoStatus st = link.poll(20);
    if (st != hal::IoStatus::kOk) {
      *error = std::string("the suit link failed: ") + hal::to_string(st);
      return false;
    }
  }
  return true;
}

// Sends `c` and waits for its Ack; false with the reason unless it is kOk.
bool command(logger::LinkSession& link, protocol::Command c, uint32_t timeout_ms,
             std::string* error) {
  uint16_t token = 0;
  hal::IoStatus st = link.send(c, &token);
  AckResult result = AckResult::kOk;
  if (st == hal::IoStatus::kOk) st = link.await_ack(token, timeout_ms, &result);
  if (st == hal::IoStatus::kTimeout) {
    *error = std::string("the device did not answer ") + command_name(c.code) + " within " +
             std::to_string(timeout_ms) + " ms";
    return false;
  }
  if (st != hal::IoStatus::kOk) {
    *error = std::string("the suit link failed: ") + hal::to_string(st);
    return false;
  }
  if (result != AckResult::kOk) {
    *error = std::string("the device answered ") + command_name(c.code) + " with '" +
             result_name(result) + "'";
    return false;
  }
  return true;
}

protocol::Command weight_command(float weight) {
  protocol::Command c;
  c.code = CommandCode::kSetConstraintWeight;
  c.segment = protocol::kAllSegments;
  c.value = weight;
  return c;
}

protocol::Command plain(CommandCode code) {
  protocol::Command c;
  c.code = code;
  return c;
}

std::vector<Eigen::Quaterniond> world_of(const protocol::PoseFrame& p) {
  std::vector<Eigen::Quaterniond> out;
  for (int i = 0; i < p.segment_count; ++i) {
    const int16_t* q = p.segments[i].q_world_segment_q14;
    out.emplace_back(Eigen::Quaterniond(protocol::from_q14(q[0]), protocol::from_q14(q[1]),
                                        protocol::from_q14(q[2]), protocol::from_q14(q[3]))
                         .normalized());
  }
  return out;
}

// How still each sensed segment held over the hold's frames, and how often its sensor spoke.
std::vector<HoldFigures> hold_figures(const std::vector<protocol::PoseFrame>& hold,
                                      const firmware::SuitConfig& suit) {
  std::vector<HoldFigures> out;
  for (int i = 0; i < suit.count; ++i) {
    if (!suit.segments[i].has_sensor) continue;
    HoldFigures h;
    h.segment = i;
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    std::vector<Eigen::Quaterniond> qs;
    int fresh = 0;
    for (const protocol::PoseFrame& p : hold) {
      if (i >= p.segment_count) continue;
      fresh += p.segments[i].status == protocol::SegmentStatus::kFresh;
      Eigen::Quaterniond q = world_of(p)[size_t(i)];
      if (!qs.empty() && q.dot(qs.front()) < 0) q.coeffs() = -q.coeffs();
      qs.push_back(q);
      sum += q.coeffs();
    }
    h.fresh_share = hold.empty() ? 0 : double(fresh) / double(hold.size());
    if (!qs.empty() && sum.norm() > 0) {
      Eigen::Quaterniond mean;
      mean.coeffs() = sum.normalized();
      double sq = 0;
      for (const Eigen::Quaterniond& q : qs) {
        const double a = mean.angularDistance(q);
        sq += a * a;
      }
      h.moved_rms_deg = std::sqrt(sq / double(qs.size())) / kDeg;
    }
    out.push_back(h);
  }
  return out;
}

std::string hold_refusal(const std::vector<HoldFigures>& hold, const firmware::SuitConfig& suit,
                         double still_rms_deg) {
  std::string why;
  for (const HoldFigures& h : hold) {
    const char* name = suit.segments[h.segment].name;
    if (h.fresh_share < 0.5) {
      why += std::string(why.empty() ? "" : "; ") + "the sensor on " + name +
             " was silent (fresh in " + std::to_string(int(h.fresh_share * 100 + 0.5)) +
             " % of the hold)";
    } else if (h.moved_rms_deg > still_rms_deg) {
      char text[160];
      std::snprintf(text, sizeof text, "%s moved %.1f deg RMS during the pose (at most %.1f)", name,
                    h.moved_rms_deg, still_rms_deg);
      why += std::string(why.empty() ? "" : "; ") + text;
    }
  }
  return why;
}

std::string fit_refusal(const calibration::StreamedFunctionalFit& fit,
                        const firmware::SuitConfig& suit) {
  std::string why;
  for (const calibration::StreamedJointFit& j : fit.joints) {
    if (j.fit.outcome == calibration::AxisFitOutcome::kFitted) continue;
    why += std::string(why.empty() ? "" : "; ") + suit.segments[j.segment].name + ": " +
           calibration::to_string(j.fit.outcome) +
           (j.fit.reason.empty() ? std::string() : " (" + j.fit.reason + ")");
  }
  return why;
}

// Ends the take: the device's constraints back on, streaming stopped; best effort, the first
// error kept.
void finish(logger::LinkSession& link, const TakeSettings& s, std::string* error) {
  std::string e;
  if (!command(link, weight_command(s.restore_weight), kAckTimeoutMs, &e) && error->empty())
    *error = e;
  if (!command(link, plain(CommandCode::kStop), kAckTimeoutMs, &e) && error->empty()) *error = e;
}

bool reports_calibration(const protocol::DeviceHello& h) {
  return h.firmware_major > 0 || h.firmware_minor >= 4;
}

enum class Report { kNone, kOk, kBad };

// Reads the link until a whole calibration report newer than the `before`-th arrives (or
// kReportTimeoutS passes), and decodes it for the suit: kNone when none came, kBad with the
// reason in *error when it does not decode.
Report await_report(logger::LinkSession& link, uint32_t before, const firmware::SuitConfig& suit,
                    std::vector<uint8_t>* bytes, firmware::CalibrationRecord* record,
                    std::string* error) {
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(kReportTimeoutS));
  while (link.calibration().records() == before && Clock::now() < end)
    if (link.poll(20) != hal::IoStatus::kOk) break;
  const protocol::CalibrationReassembly& r = link.calibration();
  if (r.records() == before || !r.complete()) return Report::kNone;
  bytes->assign(r.record(), r.record() + r.record_size());
  const firmware::RecordStatus st = firmware::decode_calibration(
      protocol::ConstByteSpan(bytes->data(), bytes->size()), suit.topology_hash, record);
  if (st == firmware::RecordStatus::kOk) return Report::kOk;
  *error = std::string("the device's calibration report: ") + firmware::to_string(st);
  return Report::kBad;
}

}  // namespace

TakeResult run_device_take(logger::LinkSession& link, const firmware::SuitConfig& suit,
                           const TakeSettings& s, std::FILE* guide) {
  TakeResult out;
  std::vector<protocol::PoseFrame> poses;
  bool recording = false;
  link.set_pose_sink([&](const protocol::PoseFrame& p) {
    if (recording) poses.push_back(p);
  });
  // The hold ends with its Ack: the poses after it, even in the same read, carry the new
  // mountings and are not the hold's.
  link.set_ack_sink([&](const protocol::Ack& a) {
    if (a.code == CommandCode::kCalibrateMounting) recording = false;
  });
  std::string error;
  auto refuse = [&](const std::string& why) {
    out.refusal = why;
    std::string finish_error;
    finish(link, s, &finish_error);
    if (!finish_error.empty()) out.refusal += " (and then: " + finish_error + ")";
    link.set_pose_sink(nullptr);
    link.set_ack_sink(nullptr);
    return out;
  };

  // Constraints off: the fit must see the sensors' motion, not the table's.
  if (!command(link, weight_command(0.0f), kAckTimeoutMs, &error) ||
      !command(link, plain(CommandCode::kStart), kAckTimeoutMs, &error))
    return refuse(error);

  const bool t_pose = s.pose == protocol::CalibrationPose::kTPose;
  std::fprintf(guide,
               "Stand in the %s, facing any way you like, and hold still when the count ends.\n",
               t_pose ? "T-pose (arms out to the sides, palms down)"
                      : "N-pose (arms down at your sides, palms in)");
  for (int k = static_cast<int>(std::ceil(s.countdown_s)); k > 0; --k) {
    std::fprintf(guide, "  %d...\n", k);
    std::fflush(guide);
    if (!pump_for(link, std::min(1.0, s.countdown_s), &error)) return refuse(error);
  }
  std::fprintf(guide, "Hold still (%.0f s).\n", kHoldS);
  std::fflush(guide);
  protocol::Command pose = plain(CommandCode::kCalibrateMounting);
  pose.pose = s.pose;
  poses.clear();
  recording = true;
  const bool posed = command(link, pose, static_cast<uint32_t>((kHoldS + 3) * 1000), &error);
  recording = false;
  out.hold = hold_figures(poses, suit);
  if (!posed)
    return refuse(error +
                  " (the pose: a sensor delivered less than half of the hold, or the "
                  "device stopped)");
  const std::string moved = hold_refusal(out.hold, suit, s.still_rms_deg);
  if (!moved.empty())
    return refuse("the pose was not still: " + moved +
                  ". The device's mountings are from that pose: take it again");

  std::fprintf(guide,
               "Now the functional motion, %.0f s: bend and stretch each knee (heel to the "
               "seat) and each elbow, one after the other, three times each; then circle each "
               "ankle and each wrist. Go!\n",
               s.motion_s);
  std::fflush(guide);
  poses.clear();
  recording = true;
  for (double left = s.motion_s; left > 0; left -= kMotionReminderS) {
    if (!pump_for(link, std::min(left, kMotionReminderS), &error)) return refuse(error);
    if (left - kMotionReminderS > 0) {
      std::fprintf(guide, "  %.0f s left\n", left - kMotionReminderS);
      std::fflush(guide);
    }
  }
  recording = false;
  std::fprintf(guide, "Done: relax.\n");
  std::fflush(guide);
  out.motion_frames = static_cast<int>(poses.size());

  calibration::StreamedOrientations world;
  for (const protocol::PoseFrame& p : poses)
    if (p.segment_count == suit.count) world.push_back(world_of(p));
  const float(*reference)[4] = t_pose ? suit.t_pose : suit.n_pose;
  calibration::StreamedFitSettings fit = s.fit;
  fit.margin_frames =
      std::max(1, static_cast<int>(kMovingMarginS * link.stats().hello.frame_rate_hz + 0.5));
  out.fit = calibration::fit_streamed_functional_motion(
      world, 0, static_cast<int>(world.size()), suit.segments, suit.joints, reference,
      calibration::functional_joint_segments(suit.segments, suit.joints, suit.count), fit);
  const std::string unfitted = fit_refusal(out.fit, suit);
  if (out.fit.facing_hinges == 0)
    return refuse("no knee or elbow was bent enough to find the facing: " + unfitted);
  if (!unfitted.empty() && !s.partial)
    return refuse("the motion did not determine every joint: " + unfitted +
                  ". Take it again, or keep the others with --partial");

  protocol::Command facing = plain(CommandCode::kSetFacing);
  facing.value = static_cast<float>(out.fit.facing_rad);
  if (!command(link, facing, kAckTimeoutMs, &error)) return refuse(error);
  for (const calibration::StreamedJointFit& j : out.fit.joints) {
    if (j.fit.outcome != calibration::AxisFitOutcome::kFitted) continue;
    for (int a = 0; a < j.fit.joint.dof; ++a) {
      protocol::Command c = plain(CommandCode::kSetJointAxis);
      c.segment = static_cast<uint8_t>(j.segment);
      c.axis = static_cast<uint8_t>(a);
      for (int k = 0; k < 3; ++k) c.vector[k] = j.fit.joint.axes[a][k];
      if (!command(link, c, kAckTimeoutMs, &error)) return refuse(error);
    }
    out.sent.push_back(j.segment);
  }

  // The record the device stored after the last command, from its report.
  if (reports_calibration(link.stats().hello)) {
    const Report got = await_report(link, link.calibration().records(), suit, &out.record_bytes,
                                    &out.record, &error);
    if (got == Report::kBad) return refuse(error);
    out.has_record = got == Report::kOk;
  }
  std::string finish_error;
  finish(link, s, &finish_error);
  link.set_pose_sink(nullptr);
  link.set_ack_sink(nullptr);
  if (!finish_error.empty()) {
    out.refusal = finish_error;
    return out;
  }
  out.ok = true;
  return out;
}

UploadResult upload_calibration(logger::LinkSession& link, const firmware::SuitConfig& suit,
                                const firmware::CalibrationRecord& record) {
  UploadResult out;
  for (int i = 0; i < suit.count && out.error.empty(); ++i) {
    if (!suit.segments[i].has_sensor) continue;
    protocol::Command c = plain(CommandCode::kSetMounting);
    c.segment = static_cast<uint8_t>(i);
    for (int k = 0; k < 4; ++k) c.quaternion[k] = record.mounting[i][k];
    if (command(link, c, kAckTimeoutMs, &out.error)) ++out.mountings;
  }
  for (int i = 0; i < suit.count && out.error.empty(); ++i) {
    const int dof = suit.joints[i].dof;
    for (int a = 0; a < dof && dof <= 2 && out.error.empty(); ++a) {
      const float* v = record.axes[i][a];
      if (v[0] == 0 && v[1] == 0 && v[2] == 0) continue;  // not recorded
      protocol::Command c = plain(CommandCode::kSetJointAxis);
      c.segment = static_cast<uint8_t>(i);
      c.axis = static_cast<uint8_t>(a);
      for (int k = 0; k < 3; ++k) c.vector[k] = v[k];
      if (command(link, c, kAckTimeoutMs, &out.error)) ++out.axes;
    }
  }
  if (!out.error.empty()) return out;
  if (!reports_calibration(link.stats().hello)) {
    out.error = "the device does not report its calibration (firmware before 0.4): not checked";
    return out;
  }
  // A stream's first chunks report the calibration it runs on.
  const uint32_t before = link.calibration().records();
  if (!command(link, plain(CommandCode::kStart), kAckTimeoutMs, &out.error)) return out;
  firmware::CalibrationRecord held;
  std::vector<uint8_t> bytes;
  const Report got = await_report(link, before, suit, &bytes, &held, &out.error);
  std::string stop_error;
  command(link, plain(CommandCode::kStop), kAckTimeoutMs, &stop_error);
  if (got == Report::kNone) out.error = "the device reported no calibration within 3 s of Start";
  if (got != Report::kOk) return out;
  for (int i = 0; i < suit.count; ++i) {
    if (std::memcmp(held.mounting[i], record.mounting[i], sizeof held.mounting[i]) != 0 ||
        std::memcmp(held.axes[i], record.axes[i], sizeof held.axes[i]) != 0) {
      out.error = std::string("the device holds another calibration for ") + suit.segments[i].name +
                  " than the one sent";
      return out;
    }
  }
  out.ok = stop_error.empty();
  out.error = stop_error;
  return out;
}

}  // namespace suitkf::cli

// suitkf calibrate --device: the wearer's calibration on a live suit, guided on the terminal
// (device_take.hpp): the pose, the functional motion, the axes and the facing sent to the device,
// and the record it stored read back (and written with -o).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <thread>

#include "args.hpp"
#include "commands.hpp"
#include "device_take.hpp"
#include "suitkf/calibration/suit_calibration.hpp"
#include "suitkf/logger/transport.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kUsage =
    "usage: suitkf calibrate --device SPEC [--pose n|t] [--countdown S] [--motion-s S]\n"
    "                        [--weight W] [--partial] [--min-excitation DEG] [-o CAL]\n"
    "       suitkf calibrate --device SPEC --upload CAL\n"
    "  Calibrates the wearer of a live suit, guiding them on the terminal: they stand in the\n"
    "  pose (the device solves every sensor's mounting), then bend each knee and elbow and\n"
    "  circle each ankle and wrist while the device streams with its constraints off; the host\n"
    "  fits every joint's axes and the wearer's facing and sends them; the device stores them\n"
    "  (kept across a reset) and reports the record back.\n"
    "  --device SPEC      tcp:HOST:PORT, usb[:VID:PID[:SERIAL]], hid[:...], acm[:...],\n"
    "                     serial:PATH[@BAUD], or auto (the first controller found on USB)\n"
    "  --pose n|t         N-pose (arms down, palms in; default) or T-pose (arms out)\n"
    "  --countdown S      seconds before the pose hold (default 3)\n"
    "  --motion-s S       seconds of functional motion recorded (default 20)\n"
    "  --weight W         the constraint weight the device gets back afterwards (default 1,\n"
    "                     the boards')\n"
    "  --partial          keep the joints that were fitted when the motion left others\n"
    "                     undetermined (default: refuse the take)\n"
    "  --min-excitation DEG  the least RMS rotation about an axis, over the frames in which\n"
    "                     the joint moved, that determines it (default 5)\n"
    "  -o CAL             also write the device's stored record (for suitkf edit --calibration)\n"
    "  --upload CAL       restore a stored calibration on the device instead (a saved take, a\n"
    "                     replacement controller): every mounting and joint axis, checked against\n"
    "                     what the device reports back\n"
    "The take is refused, with the reason, when a segment moved during the pose, a sensor was\n"
    "silent, or the motion did not determine a joint.\n";

constexpr double kPi = 3.14159265358979323846;
constexpr double kHelloTimeoutS = 5.0;
constexpr int kOpenRetries = 50;  // 5 s

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "suitkf calibrate: %s\n", message.c_str());
  return code;
}

bool wait_for_hello(logger::LinkSession& link, std::string* error) {
  for (int k = 0; k < int(kHelloTimeoutS * 50) && !link.stats().has_hello; ++k) {
    const hal::IoStatus st = link.poll(20);
    if (st != hal::IoStatus::kOk) {
      *error = std::string("the suit link failed: ") + hal::to_string(st);
      return false;
    }
  }
  if (!link.stats().has_hello) *error = "no hello from the device within 5 s";
  return link.stats().has_hello;
}

void print_take(const TakeResult& r, const firmware::SuitConfig& suit) {
  double worst = 0;
  for (const HoldFigures& h : r.hold) worst = std::max(worst, h.moved_rms_deg);
  std::printf("pose: %zu sensed segments, largest motion during the hold %.2f deg RMS\n",
              r.hold.size(), worst);
  std::printf("functional motion: %d frames; facing %.1f deg (from %d hinges)\n", r.motion_frames,
              r.fit.facing_rad * 180 / kPi, r.fit.facing_hinges);
  std::printf("%-14s %3s %-26s %8s %10s %10s  %s\n", "joint", "dof", "axis (parent frame)", "+-deg",
              "excited", "to table", "outcome");
  for (const calibration::StreamedJointFit& j : r.fit.joints) {
    const calibration::AxisFit& f = j.fit;
    char axis[64];
    std::snprintf(axis, sizeof axis, "(%6.3f %6.3f %6.3f)", f.direction.x(), f.direction.y(),
                  f.direction.z());
    std::printf("%-14s %3d %-26s %8.2f %10.1f %10.1f  %s%s\n", suit.segments[j.segment].name,
                f.joint.dof, axis, f.uncertainty_deg, f.excitation_deg, f.angle_to_table_deg,
                calibration::to_string(f.outcome), f.joint.dof == 2 ? " (plane normal)" : "");
  }
}

}  // namespace

int run_calibrate_device(int argc, char** argv) {
  Args args(argc, argv);
  if (args.take_flag("--help") || args.take_flag("-h")) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  std::string error;
  std::optional<std::string> device, pose, countdown, motion, weight, excitation, out_path, upload;
  if (!args.take_value("--device", &device, &error) || !args.take_value("--pose", &pose, &error) ||
      !args.take_value("--upload", &upload, &error) ||
      !args.take_value("--countdown", &countdown, &error) ||
      !args.take_value("--motion-s", &motion, &error) ||
      !args.take_value("--weight", &weight, &error) ||
      !args.take_value("--min-excitation", &excitation, &error) ||
      !args.take_value("-o", &out_path, &error))
    return fail(error, 2);
  TakeSettings settings;
  settings.partial = args.take_flag("--partial");
  std::vector<std::string> positional;
  if (!args.positionals(&positional, &error)) return fail(error, 2);
  if (!positional.empty()) return fail("--device takes no recording", 2);
  if (pose && *pose != "n" && *pose != "t") return fail("--pose takes n or t", 2);
  settings.pose =
      pose && *pose == "t" ? protocol::CalibrationPose::kTPose : protocol::CalibrationPose::kNPose;
  double value = 0;
  if (countdown) {
    if (!Args::to_double_in("--countdown", *countdown, 0, 60, &value, &error))
      return fail(error, 2);
    settings.countdown_s = value;
  }
  if (motion) {
    if (!Args::to_double_in("--motion-s", *motion, 2, 300, &value, &error)) return fail(error, 2);
    settings.motion_s = value;
  }
  if (weight) {
    if (!Args::to_double_in("--weight", *weight, 0, 100, &value, &error)) return fail(error, 2);
    settings.restore_weight = static_cast<float>(value);
  }
  if (excitation) {
    if (!Args::to_double_in("--min-excitation", *excitation, 0, 90, &value, &error))
      return fail(error, 2);
    settings.fit.axes.min_excitation_deg = value;
  }
  std::string spec = *device;
  if (spec == "auto") {
    const std::vector<std::string> found = logger::discover_controllers();
    if (found.empty()) return fail("no controller found on USB (give --device SPEC)", 1);
    spec = found.front();
  }
  std::unique_ptr<logger::Transport> transport = logger::make_transport(spec, &error);
  if (!transport) return fail(error, 2);
  hal::IoStatus opened = transport->open();
  for (int k = 0; k < kOpenRetries && opened != hal::IoStatus::kOk; ++k) {  // a device booting
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    opened = transport->open();
  }
  if (opened != hal::IoStatus::kOk)
    return fail(transport->describe() + ": " + hal::to_string(opened), 1);
  logger::LinkSession link(transport->port(), nullptr, 0);
  if (!wait_for_hello(link, &error)) return fail(transport->describe() + ": " + error, 1);
  const firmware::SuitConfig suit = calibration::boards_suit();
  const protocol::DeviceHello& hello = link.stats().hello;
  if (hello.topology_hash != suit.topology_hash || hello.segment_count != suit.count) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the device's suit (topology %08x, %d segments) is not the boards' suit23 "
                  "(%08x, %d): nothing sent",
                  hello.topology_hash, hello.segment_count, suit.topology_hash, suit.count);
    return fail(text, 1);
  }
  std::fprintf(stderr, "%s: %.16s, firmware %d.%d.%d, %d segments at %d Hz\n",
               transport->describe().c_str(), hello.board_name, hello.firmware_major,
               hello.firmware_minor, hello.firmware_patch, hello.segment_count,
               hello.frame_rate_hz);

  if (upload) {
    firmware::CalibrationRecord record;
    if (!calibration::read_calibration_file(*upload, suit.topology_hash, &record, &error))
      return fail(error, 1);
    const UploadResult up = upload_calibration(link, suit, record);
    if (!up.ok) return fail("upload: " + up.error, 1);
    std::printf("the device holds %s: %d mountings and %d joint axes, as its report shows\n",
                upload->c_str(), up.mountings, up.axes);
    return 0;
  }
  const TakeResult take = run_device_take(link, suit, settings, stderr);
  print_take(take, suit);
  if (!take.ok) return fail("take refused: " + take.refusal, 1);
  std::printf("the device took the facing and the axes of %zu joints\n", take.sent.size());
  if (!take.has_record) {
    std::printf("the device (firmware %d.%d) does not report its calibration\n",
                hello.firmware_major, hello.firmware_minor);
    if (out_path) return fail("-o needs firmware 0.4 or later (the calibration report)", 1);
    return 0;
  }
  std::printf("the device's stored calibration: %zu bytes, topology %08x\n",
              take.record_bytes.size(), take.record.topology_hash);
  if (out_path) {
    if (!calibration::write_calibration_file(*out_path, take.record, &error)) return fail(error, 1);
    std::printf("wrote %s\n", out_path->c_str());
  }
  return 0;
}

}  // namespace suitkf::cli

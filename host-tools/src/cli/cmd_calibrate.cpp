// suitkf calibrate: a wearer's calibration from a recording of any suit: the mountings from a
// still pose, every hinge's axis (knees, elbows) from the functional motion, written as the
// record a suit keeps (docs/recording_format.md).
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "recording_input.hpp"
#include "suitkf/calibration/recording_calibration.hpp"
#include "suitkf/calibration/suit_calibration.hpp"
#include "suitkf/edit/recording_clip.hpp"
#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/io/sensor_map.hpp"
#include "suitkf/io/suit_recording.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/metrics/clip_rotations.hpp"
#include "suitkf/metrics/joint_metrics.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kCalibrateUsage =
    "usage: suitkf calibrate REC.csv [--map MAP] [--pose-frames A:B [--pose n|t]]\n"
    "                        [--functional-frames C:D] [--min-excitation DEG] [-o CAL]\n"
    "       suitkf calibrate REC.csv [--map MAP] --find-pose\n"
    "       suitkf calibrate --device SPEC ... (a live suit, guided: --device SPEC --help)\n"
    "  REC is a suit recording (docs/recording_format.md: time, then per sensor qw..qz and\n"
    "  optionally its gyro and accelerometer)\n"
    "  --map MAP                which segment each sensor sits on, and the recording's up axis\n"
    "                           (default: data/suit's sensor names, Z up)\n"
    "  --pose-frames A:B        rows in which the wearer stood still in the pose (0-based, B\n"
    "                           exclusive): every sensor's mounting; a sensor that moved or\n"
    "                           stayed silent is refused, with the reason\n"
    "  --pose n|t               N-pose (arms down, palms in; default) or T-pose (arms out)\n"
    "  --functional-frames C:D  the rows of the functional motion (bend each knee and elbow;\n"
    "                           default: the whole recording)\n"
    "  --min-excitation DEG     the least circular standard deviation of a hinge's angle that\n"
    "                           determines its axis (default 5)\n"
    "  -o CAL                   write the calibration (the record a suit stores; needs\n"
    "                           --pose-frames) for suitkf edit --calibration\n"
    "  --find-pose              list the runs of rows in which every sensor held still (each\n"
    "                           1 s window within 1 deg RMS of its mean), the candidates for\n"
    "                           --pose-frames in a recording that marks no pose\n"
    "Without --pose-frames: each hinge's axis in the parent's and the child's sensor frame and\n"
    "the hinge constraint error with the table's axis and with the fitted axes. With it: the\n"
    "mountings, the hinges in the segments' frames, and the DOF violation of the raw sensors\n"
    "without and with the calibration.\n";

constexpr double kFindPoseSpreadDeg = 1.0;

int usage_error(const std::string& message) {
  std::fprintf(stderr, "suitkf calibrate: %s\n", message.c_str());
  return 2;
}

// "A:B" with 0 <= A < B, whole numbers.
bool parse_range(const std::string& flag, const std::string& text, int* first, int* end) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) return false;
  double a = 0, b = 0;
  std::string error;
  if (!Args::to_double(flag, text.substr(0, colon), &a, &error) ||
      !Args::to_double(flag, text.substr(colon + 1), &b, &error))
    return false;
  if (!(a >= 0 && b > a && b <= 1e9) || a != double(int(a)) || b != double(int(b))) return false;
  *first = int(a);
  *end = int(b);
  return true;
}

// The raw sensors' DOF violation (RMS forbidden rotation, deg) over the rows, per hinge of the
// suit (-1 where it has no sensor on both sides) and over them all, with `calibration` applied
// (or none) and its axes (or the table's).
std::vector<double> raw_dof_violation_deg(edit::RecordingOnSuit on_suit,
                                          const firmware::CalibrationRecord* calibration) {
  on_suit.calibration = calibration;
  bvh::Clip clip;
  std::string error;
  std::vector<double> out(size_t(topologies::kSuit23Count) + 1, -1.0);
  if (!edit::recording_to_clip(on_suit, &clip, &error)) return out;
  const std::vector<JointSpec> joints =
      edit::calibrated_joints(topologies::kSuit23Joints, topologies::kSuit23Count, calibration);
  const metrics::QuatSeq local = metrics::clip_local_rotations(clip);
  const int n = topologies::kSuit23Count;
  double all = 0;
  int all_count = 0;
  for (int j = 1; j < n; ++j) {
    const int parent = topologies::kSuit23[j].parent;
    if (joints[size_t(j)].dof != 1 || on_suit.sensor_of_segment[size_t(j)] < 0 ||
        on_suit.sensor_of_segment[size_t(parent)] < 0)
      continue;
    double sum = 0;
    for (int f = 0; f < clip.frame_count; ++f) {
      const double off =
          metrics::hinge_angles(local[size_t(f) * n + j], joints[size_t(j)].axes[0]).forbidden_deg;
      sum += off * off;
    }
    out[size_t(j)] = std::sqrt(sum / clip.frame_count);
    all += sum;
    all_count += clip.frame_count;
  }
  out.back() = all_count > 0 ? std::sqrt(all / all_count) : -1.0;
  return out;
}

void print_dof_violations(const std::vector<double>& before, const std::vector<double>& after) {
  std::printf("DOF violation of the raw sensors (RMS forbidden rotation of each hinge, deg):\n");
  for (int j = 0; j < topologies::kSuit23Count; ++j)
    if (before[size_t(j)] >= 0)
      std::printf("  %-14s %8.2f uncalibrated %8.2f calibrated\n", topologies::kSuit23[j].name,
                  before[size_t(j)], after[size_t(j)]);
  std::printf("  %-14s %8.2f uncalibrated %8.2f calibrated\n", "all hinges", before.back(),
              after.back());
}

}  // namespace

int run_calibrate(int argc, char** argv) {
  for (int i = 0; i < argc; ++i)
    if (std::string(argv[i]) == "--device") {
#ifdef SUITKF_HAVE_LOGGER
      return run_calibrate_device(argc, argv);
#else
      return usage_error("--device needs the host link (this build has no logger)");
#endif
    }
  Args args(argc, argv);
  if (args.take_flag("--help") || args.take_flag("-h")) {
    std::fputs(kCalibrateUsage, stdout);
    return 0;
  }
  std::string error;
  std::optional<std::string> frames, min_excitation, map_path, pose_frames, pose, out_path;
  if (!args.take_value("--functional-frames", &frames, &error) ||
      !args.take_value("--min-excitation", &min_excitation, &error) ||
      !args.take_value("--map", &map_path, &error) ||
      !args.take_value("--pose-frames", &pose_frames, &error) ||
      !args.take_value("--pose", &pose, &error) || !args.take_value("-o", &out_path, &error))
    return usage_error(error);
  const bool find_pose = args.take_flag("--find-pose");
  std::vector<std::string> positional;
  if (!args.positionals(&positional, &error)) return usage_error(error);
  if (positional.size() != 1) {
    std::fputs(kCalibrateUsage, stderr);
    return 2;
  }
  calibration::SuitCalibrationRequest request;
  if (min_excitation) {
    double value = 0;
    if (!Args::to_double("--min-excitation", *min_excitation, &value, &error))
      return usage_error(error);
    if (!(value >= 0)) return usage_error("--min-excitation must be >= 0");
    request.axes.min_excitation_deg = value;
  }
  int first = 0, end = 0;
  if (frames && !parse_range("--functional-frames", *frames, &first, &end))
    return usage_error("--functional-frames takes A:B with 0 <= A < B");
  if (pose_frames &&
      !parse_range("--pose-frames", *pose_frames, &request.pose_first, &request.pose_end))
    return usage_error("--pose-frames takes A:B with 0 <= A < B");
  if (pose && *pose != "n" && *pose != "t") return usage_error("--pose takes n or t");
  if (pose && !pose_frames) return usage_error("--pose needs --pose-frames");
  if (out_path && !pose_frames) return usage_error("-o needs --pose-frames (the mountings)");
  request.t_pose = pose && *pose == "t";

  RecordingInput input;
  if (!load_recording_input("calibrate", positional[0], map_path, &input)) return 2;
  const io::SuitRecording& recording = input.recording;
  const edit::RecordingOnSuit& on_suit = input.on_suit;
  if (find_pose) {
    const double rate =
        recording.row_count() > 1 && recording.time_s.back() > recording.time_s[0]
            ? (recording.row_count() - 1) / (recording.time_s.back() - recording.time_s[0])
            : 100.0;
    // Stricter than a take's limit: a wearer standing still keeps every sensor within 1 deg
    // (the shipped recording's still start: 0.04 to 0.58), slow motion does not.
    calibration::PoseSettings still;
    still.max_spread_deg = kFindPoseSpreadDeg;
    const auto runs =
        calibration::find_still_runs(recording, on_suit.sensor_of_segment, int(rate + 0.5), still);
    std::printf(
        "%s: %zu runs of rows in which every sensor held still (1 s windows, each "
        "within %.1f deg RMS of its mean)\n",
        positional[0].c_str(), runs.size(), still.max_spread_deg);
    for (const auto& r : runs)
      std::printf("  --pose-frames %d:%d  (%.2f s, largest spread %.2f deg)\n", r.first_row,
                  r.end_row, (r.end_row - r.first_row) / rate, r.largest_spread_deg);
    return runs.empty() ? 1 : 0;
  }
  for (const auto& [flag, last] :
       {std::pair<const char*, int>{"--functional-frames", frames ? end : 0},
        {"--pose-frames", pose_frames ? request.pose_end : 0}})
    if (last > recording.row_count())
      return usage_error(std::string(flag) + " ends after the recording's " +
                         std::to_string(recording.row_count()) + " rows");
  if (!pose_frames) {
    const auto hinges = calibration::calibrate_recording_hinges(
        recording, on_suit.sensor_of_segment, first, frames ? end - first : 0, request.axes);
    if (hinges.empty()) {
      std::fprintf(
          stderr,
          "suitkf calibrate: %s: no hinge of the suit has a recorded sensor on both sides\n",
          positional[0].c_str());
      return 1;
    }
    std::printf("%s: %d rows, %d hinges between recorded sensors\n", positional[0].c_str(),
                frames ? end - first : recording.row_count(), int(hinges.size()));
    std::fputs(calibration::describe_recorded_hinges(hinges).c_str(), stdout);
    for (const auto& h : hinges)
      if (h.fit.outcome != calibration::AxisFitOutcome::kFitted) return 1;
    return 0;
  }
  request.functional_first = first;
  request.functional_end = frames ? end : 0;
  const calibration::SuitCalibration cal =
      calibration::calibrate_suit(recording, on_suit.sensor_of_segment, calibration::boards_suit(),
                                  on_suit.q_model_recording, request);
  std::printf("%s: pose rows %d:%d (%s-pose), functional rows %d:%d\n", positional[0].c_str(),
              request.pose_first, request.pose_end, request.t_pose ? "T" : "N", first,
              frames ? end : recording.row_count());
  std::fputs(calibration::describe_calibration(cal, calibration::boards_suit()).c_str(), stdout);
  if (!cal.pose.ok()) {
    std::fprintf(stderr, "suitkf calibrate: the pose was refused (see above): nothing written\n");
    return 1;
  }
  print_dof_violations(raw_dof_violation_deg(on_suit, nullptr),
                       raw_dof_violation_deg(on_suit, &cal.record));
  if (out_path) {
    if (!calibration::write_calibration_file(*out_path, cal.record, &error)) {
      std::fprintf(stderr, "suitkf calibrate: %s\n", error.c_str());
      return 1;
    }
    std::printf("wrote %s\n", out_path->c_str());
  }
  return 0;
}

}  // namespace suitkf::cli

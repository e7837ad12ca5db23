// suitkf edit: filter a BVH clip or a suitkf log offline with the same hierarchical filter the
// device runs.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "recording_input.hpp"
#include "suitkf/bvh/bvh.hpp"
#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/calibration/suit_calibration.hpp"
#include "suitkf/edit/clip_axis_fit.hpp"
#include "suitkf/edit/clip_filter.hpp"
#include "suitkf/edit/clip_noise.hpp"
#include "suitkf/edit/clip_splice.hpp"
#include "suitkf/estimator/device_defaults.hpp"
#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/io/joint_file.hpp"
#include "suitkf/log/log_export.hpp"
#include "suitkf/log/log_reader.hpp"
#include "suitkf/metrics/clip_rotations.hpp"
#include "suitkf/metrics/joint_metrics.hpp"
#include "suitkf/metrics/motion_metrics.hpp"

namespace suitkf::cli {
namespace {

constexpr const char* kEditUsage =
    "usage: suitkf edit IN.bvh|IN.skflog|IN.csv -o OUT.bvh [options]\n"
    "  IN is a BVH clip, a suitkf log (its first suit, on the suit's skeleton), or a recording\n"
    "  of any suit (docs/recording_format.md) on the suit's skeleton:\n"
    "  --map MAP           which segment each recorded sensor sits on, and the recording's up\n"
    "                      axis (default: data/suit's sensor names, Z up)\n"
    "  --calibration CAL   the wearer's calibration (suitkf calibrate -o): the mountings, and\n"
    "                      the hinge axes it fitted as the joints (default: the sensors taken\n"
    "                      as aligned with their segments, which no worn suit is); for a log\n"
    "                      or a clip on the suit's skeleton, its axes (suitkf export\n"
    "                      --calibration-out); a log whose device was calibrated replays\n"
    "                      the axes it reported by default\n"
    "  --uncertainty U     measurement uncertainty (variance per quaternion component);\n"
    "                      0 reproduces the input, larger is smoother (default 0.005)\n"
    "  --position-uncertainty V\n"
    "                      root position variance, m^2 (default: uncertainty x 0.01 m^2, so\n"
    "                      that uncertainty 0 reproduces the root path too)\n"
    "  --process-noise Q   angular-velocity process noise, (rad/frame)^2 per frame (default 1e-4)\n"
    "  --sensor-noise D    tune for sensors of D degrees of white noise (their datasheet): the\n"
    "                      uncertainty from that variance, an outlier gate and a process noise\n"
    "                      that grows with joint speed (the setting of suitkf bench accuracy);\n"
    "                      --uncertainty and --process-noise still override it\n"
    "  --joint-noise D     tune for a capture whose joint rotations carry D degrees of noise\n"
    "                      (optical mocap solved onto a skeleton): as --sensor-noise, with\n"
    "                      each joint measured against its parent's sample alone\n"
    "  --noise-deg S       first add seeded Gaussian noise of S degrees to every joint's global\n"
    "                      orientation, as a sensor's (the clean input is then the ground truth)\n"
    "  --seed N            seed of --noise-deg (default 1)\n"
    "  --constraints default|off|FILE\n"
    "                      joint constraints: the shipped defaults (CMU skeleton), none, or a\n"
    "                      joint file (data/constraints/README.md; default: default); a\n"
    "                      file is taken as the subject's own, as --write-joints saves it\n"
    "  --fit-axes on|off   fit the hinge and two-axis joints' axes to the input's own motion\n"
    "                      (default: on with --constraints default; a joint file is used as\n"
    "                      it is); --report lists each joint's fit\n"
    "  --write-joints FILE write the joints the constraints used as a joint file\n"
    "  --constraint-stage output|filter\n"
    "                      where the constraints act: on the published motion, each joint's\n"
    "                      rows adapted to how far the clip's joint is from its table (default),\n"
    "                      or in the filter's state as the paper's pseudo-measurements\n"
    "  --weight W          constraint weight, the length of v (default 1)\n"
    "  --contact auto|off  foot contact from the motion itself (default: auto)\n"
    "  --smoother rts|none offline Rauch-Tung-Striebel smoother, no lag (default: none;\n"
    "                      rts with --transition)\n"
    "  --transition CLIP.bvh --at FRAME [--length N]\n"
    "                      insert CLIP (its first N frames after its T-pose frame, or all) after\n"
    "                      frame FRAME, aligned in heading and position, then filter it all,\n"
    "                      with the uncertainty raised around the joins so the clips blend\n"
    "  --report            print error and smoothness figures\n"
    "  --quiet             no progress bar (it is off anyway when stderr is not a terminal)\n";

constexpr float kPositionVariancePerUncertaintyM2 = 0.01f;
// The options' ranges (issue 22): what the float settings hold and the filter can use.
constexpr double kMaxUncertainty = 100;            // per quaternion component
constexpr double kMaxPositionUncertaintyM2 = 1e6;  // (1 km)^2
constexpr double kMaxWeight = 1e6;
constexpr unsigned long long kMaxFrameNumber = 100000000;  // 9 days at 120 Hz, fits an int

int usage_error(const std::string& message) {
  std::fprintf(stderr, "suitkf edit: %s\n", message.c_str());
  return 2;
}

// Reads a joint file over the clip's default joints; one error line on failure.
bool load_joint_overrides(const std::string& path, const bvh::Clip& clip,
                          const edit::ClipUnits& units, std::vector<JointSpec>* joints) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    std::fprintf(stderr, "suitkf edit: %s: cannot open the joint file\n", path.c_str());
    return false;
  }
  std::stringstream text;
  text << file.rdbuf();
  auto model = std::make_unique<BodyModel<kMaxSegments>>();
  if (edit::body_model_from_clip(clip, units, model.get()) != Status::kOk) {
    std::fprintf(stderr, "suitkf edit: the clip has more joints than the estimator holds\n");
    return false;
  }
  std::vector<std::string> names;
  joints->clear();
  for (int j = 0; j < model->count; ++j) {
    names.push_back(clip.joints[j].name);
    joints->push_back(model->segments[j].joint);
  }
  io::ParseError err;
  if (!io::parse_joint_file(text.str(), names, joints->data(), &err)) {
    std::fprintf(stderr, "suitkf edit: %s:%d: %s\n", path.c_str(), err.line, err.message.c_str());
    return false;
  }
  return true;
}

// The hinges about the clean clip's own axes (fitted to it, the table's where its motion does
// not determine them): the angle about the axis against the truth, and the rotation off it.
void print_hinge_figures(const bvh::Clip& truth, const metrics::QuatSeq& q_truth,
                         const metrics::QuatSeq& q_in, const metrics::QuatSeq& q_out,
                         const edit::ClipUnits& units) {
  const std::vector<JointSpec> reference = edit::fitted_joints(
      edit::fit_clip_joint_axes(truth, edit::default_joint_specs(truth, units)));
  const metrics::HingeFigures in = metrics::hinge_figures(q_in, q_truth, reference),
                              out = metrics::hinge_figures(q_out, q_truth, reference),
                              clean = metrics::hinge_figures(q_truth, q_truth, reference);
  std::printf("%-34s %12.3f %12.3f\n", "hinge angle error (deg)", in.allowed_error_rms_deg,
              out.allowed_error_rms_deg);
  std::printf("%-34s %12.3f %12.3f   (clean clip %.3f)\n", "hinge off-axis rotation (deg)",
              in.off_axis_rms_deg, out.off_axis_rms_deg, clean.off_axis_rms_deg);
}

void print_report(const bvh::Clip& truth, const bvh::Clip& input, const bvh::Clip& output,
                  bool has_truth, double rate_hz, const edit::ClipUnits& units,
                  const std::vector<JointSpec>& joints_used) {
  const int joints = static_cast<int>(truth.joints.size());
  const auto q_truth = metrics::clip_local_rotations(truth),
             q_in = metrics::clip_local_rotations(input),
             q_out = metrics::clip_local_rotations(output);
  std::printf("frames %d, joints %d, %.1f Hz\n", output.frame_count, joints, rate_hz);
  std::printf("%-34s %12s %12s\n", "figure", "input", "filtered");
  if (has_truth) {
    std::printf("%-34s %12.3f %12.3f\n", "RMS joint-angle error (deg)",
                metrics::rms_angle_deg(q_in, q_truth, joints),
                metrics::rms_angle_deg(q_out, q_truth, joints));
    const metrics::QuatSeq g_truth = metrics::clip_global_rotations(truth);
    std::printf("%-34s %12.3f %12.3f\n", "RMS segment orientation error (deg)",
                metrics::rms_angle_deg(metrics::clip_global_rotations(input), g_truth, joints),
                metrics::rms_angle_deg(metrics::clip_global_rotations(output), g_truth, joints));
  }
  std::printf("%-34s %12.0f %12.0f\n", "jitter, RMS ang. accel. (deg/s^2)",
              metrics::rms_angular_acceleration_deg_s2(q_in, joints, rate_hz),
              metrics::rms_angular_acceleration_deg_s2(q_out, joints, rate_hz));
  if (has_truth) {
    std::printf("%-34s %12.0f %12s\n", "clean clip jitter (deg/s^2)",
                metrics::rms_angular_acceleration_deg_s2(q_truth, joints, rate_hz), "");
    print_hinge_figures(truth, q_truth, q_in, q_out, units);
  }
  std::printf("%-34s %12s %12.3f\n", "RMS change from input (deg)", "",
              metrics::rms_angle_deg(q_in, q_out, joints));
  if (int(joints_used.size()) == joints)
    std::printf("%-34s %12.3f %12.3f\n", "DOF violation, hinges (deg)",
                metrics::constraint_figures(q_in, joints_used).dof_violation_rms_deg,
                metrics::constraint_figures(q_out, joints_used).dof_violation_rms_deg);
}

// A clip on the suit's own skeleton (suitkf export of a log) with the wearer's calibration (its
// axes: the poses are already in the segments' frames, the mountings were the device's). false
// after one error line.
bool suit_calibration_joints(const bvh::Clip& clip, const std::string& calibration_path,
                             std::vector<JointSpec>* joints) {
  bool suit = static_cast<int>(clip.joints.size()) == topologies::kSuit23Count;
  for (size_t j = 0; suit && j < clip.joints.size(); ++j)
    suit = clip.joints[j].name == topologies::kSuit23[j].name;
  if (!suit) {
    std::fprintf(stderr,
                 "suitkf edit: --calibration needs a recording or a clip on the suit's skeleton "
                 "(suitkf export of a log)\n");
    return false;
  }
  firmware::CalibrationRecord record;
  std::string error;
  if (!calibration::read_calibration_file(
          calibration_path, calibration::boards_suit().topology_hash, &record, &error)) {
    std::fprintf(stderr, "suitkf edit: %s\n", error.c_str());
    return false;
  }
  *joints = edit::calibrated_joints(topologies::kSuit23Joints, topologies::kSuit23Count, &record);
  return true;
}

// A recording (docs/recording_format.md) as a clip on the suit's skeleton, with the
// calibration's mountings and its fitted hinge axes as the joints (into *joints; empty without
// a calibration). false after one error line.
bool load_recording(const std::string& path, const std::optional<std::string>& map_path,
                    const std::optional<std::string>& calibration_path, bvh::Clip* clip,
                    std::vector<JointSpec>* joints) {
  RecordingInput input;
  if (!load_recording_input("edit", path, map_path, &input)) return false;
  firmware::CalibrationRecord record;
  std::string error;
  if (calibration_path) {
    if (!calibration::read_calibration_file(
            *calibration_path, calibration::boards_suit().topology_hash, &record, &error)) {
      std::fprintf(stderr, "suitkf edit: %s\n", error.c_str());
      return false;
    }
    input.on_suit.calibration = &record;
    *joints = edit::calibrated_joints(topologies::kSuit23Joints, topologies::kSuit23Count, &record);
  }
  if (!edit::recording_to_clip(input.on_suit, clip, &error)) {
    std::fprintf(stderr, "suitkf edit: %s: %s\n", path.c_str(), error.c_str());
    return false;
  }
  return true;
}

bool is_recording_path(const std::string& path) {
  return path.size() > 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
}

// The joints the run uses (overrides, or the clip's defaults) as a joint file.
bool write_joint_file_for(const bvh::Clip& clip, const edit::ClipFilterOptions& options,
                          const std::string& path) {
  const std::vector<JointSpec> joints = options.joint_overrides.empty()
                                            ? edit::default_joint_specs(clip, options.units)
                                            : options.joint_overrides;
  std::vector<std::string> names;
  for (size_t j = 0; j < joints.size(); ++j) names.push_back(clip.joints[j].name);
  std::ofstream file(path, std::ios::binary);
  file << io::write_joint_file(names, joints.data());
  if (!file) {
    std::fprintf(stderr, "suitkf edit: %s: cannot write the joint file\n", path.c_str());
    return false;
  }
  return true;
}

}  // namespace

// The joints of the calibration a log's device reported last, when it measured any axis (a
// device on its table reports the table: nothing to replay); empty otherwise.
std::vector<JointSpec> log_calibration_joints(const log::PoseStream& stream,
                                              const log::KnownTopology& suit) {
  const uint32_t hash = calibration::boards_suit().topology_hash;
  firmware::CalibrationRecord record;
  if (suit.hash != hash || stream.calibrations.empty() ||
      firmware::decode_calibration(protocol::ConstByteSpan(stream.calibrations.back().data(),
                                                           stream.calibrations.back().size()),
                                   hash, &record) != firmware::RecordStatus::kOk)
    return {};
  std::vector<JointSpec> joints =
      edit::calibrated_joints(topologies::kSuit23Joints, topologies::kSuit23Count, &record);
  for (int i = 0; i < topologies::kSuit23Count; ++i)
    for (int a = 0; a < joints[size_t(i)].dof && a < 2; ++a)
      for (int k = 0; k < 3; ++k)
        if (joints[size_t(i)].axes[a][k] != topologies::kSuit23Joints[i].axes[a][k]) return joints;
  return {};
}

// A BVH clip, or a suitkf log (docs/log_format.md) turned into one on the suit's skeleton
// (centimetres, as suitkf export writes it), with the joints of the log's calibration
// (log_calibration_joints) into *log_joints. false after one error line.
bool load_input(const std::string& path, bvh::Clip* clip, edit::ClipUnits* units,
                std::vector<JointSpec>* log_joints) {
  std::ifstream file(path, std::ios::binary);
  char magic[sizeof(log::kFileMagic)] = {};
  file.read(magic, sizeof(magic));
  if (file && std::equal(magic, magic + sizeof(magic), log::kFileMagic)) {
    const log::ReadResult read = log::read_log(path);
    if (!read.ok()) {
      std::fprintf(stderr, "suitkf edit: %s\n", read.error.c_str());
      return false;
    }
    const log::PoseStream stream = log::decode_pose_stream(read.records, 0);
    const log::KnownTopology* suit =
        stream.has_hello ? log::find_topology(stream.hello.topology_hash) : nullptr;
    if (suit == nullptr) suit = log::find_topology("suit23");
    if (stream.poses.size() < 2) {
      std::fprintf(stderr, "suitkf edit: %s: fewer than 2 pose frames in the log\n", path.c_str());
      return false;
    }
    *clip = log::poses_to_bvh(stream, *suit, 0.0).clip;
    units->metres_per_unit = 0.01;
    *log_joints = log_calibration_joints(stream, *suit);
    return true;
  }
  bvh::ParseResult parsed = bvh::read_file(path);
  if (!parsed.ok()) {
    std::fprintf(stderr, "suitkf edit: %s:%d: %s\n", path.c_str(), parsed.error.line,
                 parsed.error.message.c_str());
    return false;
  }
  *clip = std::move(parsed.clip);
  return true;
}

// A progress bar on stderr for long files, redrawn at most every percent.
edit::Progress progress_bar(bool enabled) {
  if (!enabled) return {};
  return [last = -1](int done, int total) mutable {
    const int percent = total > 0 ? done * 100 / total : 100;
    if (percent == last) return;
    last = percent;
    const int width = 40, filled = percent * width / 100;
    std::fprintf(stderr, "\r[%.*s%*s] %3d%% %d/%d frames", filled,
                 "########################################", width - filled, "", percent, done,
                 total);
    if (done >= total) std::fputc('\n', stderr);
  };
}

int run_edit(int argc, char** argv) {
  Args args(argc, argv);
  if (args.take_flag("--help") || args.take_flag("-h")) {
    std::fputs(kEditUsage, stdout);
    return 0;
  }
  std::string error;
  const bool show_progress = !args.take_flag("--quiet") && isatty(STDERR_FILENO);
  std::optional<std::string> out_path, uncertainty, position_uncertainty, process_noise, noise_deg,
      sensor_noise, joint_noise, seed, constraints, fit_axes, write_joints, stage, weight, contact,
      smoother, transition, at, length, map_path, calibration_path;
  if (!args.take_value("-o", &out_path, &error) ||
      !args.take_value("--uncertainty", &uncertainty, &error) ||
      !args.take_value("--position-uncertainty", &position_uncertainty, &error) ||
      !args.take_value("--process-noise", &process_noise, &error) ||
      !args.take_value("--sensor-noise", &sensor_noise, &error) ||
      !args.take_value("--joint-noise", &joint_noise, &error) ||
      !args.take_value("--noise-deg", &noise_deg, &error) ||
      !args.take_value("--seed", &seed, &error) ||
      !args.take_value("--constraints", &constraints, &error) ||
      !args.take_value("--fit-axes", &fit_axes, &error) ||
      !args.take_value("--write-joints", &write_joints, &error) ||
      !args.take_value("--constraint-stage", &stage, &error) ||
      !args.take_value("--weight", &weight, &error) ||
      !args.take_value("--contact", &contact, &error) ||
      !args.take_value("--smoother", &smoother, &error) ||
      !args.take_value("--transition", &transition, &error) ||
      !args.take_value("--at", &at, &error) || !args.take_value("--length", &length, &error) ||
      !args.take_value("--map", &map_path, &error) ||
      !args.take_value("--calibration", &calibration_path, &error))
    return usage_error(error);
  const bool report = args.take_flag("--report");
  std::vector<std::string> positional;
  if (!args.positionals(&positional, &error)) return usage_error(error);
  if (positional.size() != 1 || !out_path) {
    std::fputs(kEditUsage, stderr);
    return 2;
  }

  edit::ClipFilterOptions options;
  double value = 0;
  if (sensor_noise) {
    if (!Args::to_double_in("--sensor-noise", *sensor_noise, 0, 90, &value, &error))
      return usage_error(error);
    options.settings = sensor_noise_settings(float(value), options.settings);
  }
  if (joint_noise) {
    if (sensor_noise) return usage_error("--sensor-noise and --joint-noise exclude each other");
    if (!Args::to_double_in("--joint-noise", *joint_noise, 0, 90, &value, &error))
      return usage_error(error);
    options.settings = joint_noise_settings(float(value), options.settings);
  }
  if (uncertainty) {
    // A quaternion component's variance: beyond 100 the filter holds its first sample.
    if (!Args::to_double_in("--uncertainty", *uncertainty, 0, kMaxUncertainty, &value, &error))
      return usage_error(error);
    options.settings.measurement_uncertainty = float(value);
  }
  // One knob for the whole skeleton by default: 1 unit of uncertainty is (0.1 m)^2 at the root.
  options.settings.position_uncertainty_m2 =
      options.settings.measurement_uncertainty * kPositionVariancePerUncertaintyM2;
  if (position_uncertainty) {
    if (!Args::to_double_in("--position-uncertainty", *position_uncertainty, 0,
                            kMaxPositionUncertaintyM2, &value, &error))
      return usage_error(error);
    options.settings.position_uncertainty_m2 = float(value);
  }
  if (process_noise) {
    // (rad/frame)^2 per frame: the filter clamps a step to 1 rad, so more than 1 means nothing.
    if (!Args::to_double_in("--process-noise", *process_noise, 0, 1, &value, &error))
      return usage_error(error);
    options.settings.process_noise_rate = float(value);
  }
  double sigma_deg = 0;
  unsigned long long seed_value = 1;
  if (noise_deg && !Args::to_double_in("--noise-deg", *noise_deg, 0, 90, &sigma_deg, &error))
    return usage_error(error);
  if (seed && !Args::to_whole("--seed", *seed, ~0ull, &seed_value, &error))
    return usage_error(error);

  const std::string& in_path = positional[0];
  bvh::ParseResult parsed;
  const bool recording = is_recording_path(in_path);
  if (map_path && !recording) return usage_error("--map is for a recording (IN.csv)");
  std::vector<JointSpec> calibrated;
  if (recording) {
    if (!load_recording(in_path, map_path, calibration_path, &parsed.clip, &calibrated)) return 2;
    options.units.metres_per_unit = 0.01;  // the suit's skeleton in centimetres
  } else if (!load_input(in_path, &parsed.clip, &options.units, &calibrated)) {
    return 2;
  } else if (calibration_path) {
    if (!suit_calibration_joints(parsed.clip, *calibration_path, &calibrated)) return 2;
  } else if (!calibrated.empty()) {
    std::fprintf(stderr,
                 "suitkf edit: %s: the joint axes of the wearer's calibration the "
                 "device reported in the log\n",
                 in_path.c_str());
  }
  std::optional<std::pair<int, int>> transition_frames;  // at, length
  if (transition) {
    unsigned long long at_frame = 0, frames = 0;
    if (!at) return usage_error("--transition needs --at FRAME");
    if (!Args::to_whole("--at", *at, kMaxFrameNumber, &at_frame, &error) ||
        (length && !Args::to_whole("--length", *length, kMaxFrameNumber, &frames, &error)))
      return usage_error(error);
    const bvh::ParseResult inserted = bvh::read_file(*transition);
    if (!inserted.ok()) {
      std::fprintf(stderr, "suitkf edit: %s:%d: %s\n", transition->c_str(), inserted.error.line,
                   inserted.error.message.c_str());
      return 2;
    }
    bvh::Clip spliced =
        edit::splice_clip(parsed.clip, inserted.clip, int(at_frame), int(frames), &error);
    if (!error.empty()) return usage_error("--transition: " + error);
    parsed.clip = std::move(spliced);
    transition_frames = {int(at_frame), int(frames > 0 ? frames : inserted.clip.frame_count - 1)};
  }
  const bvh::Clip& truth = parsed.clip;
  if (!(truth.frame_time_s > 0)) return usage_error(in_path + ": Frame Time must be positive");
  options.settings.rate_hz = float(1.0 / truth.frame_time_s);

  if (!(constraints && *constraints == "off")) options.constraints = true;
  // The calibration's axes are the wearer's joints, as a joint file is (a file still wins).
  if (!calibrated.empty() && !(constraints && *constraints != "default"))
    options.joint_overrides = calibrated;
  if (constraints && *constraints != "off" && *constraints != "default") {
    if (!load_joint_overrides(*constraints, truth, options.units, &options.joint_overrides))
      return 2;
  }
  if (fit_axes && *fit_axes != "on" && *fit_axes != "off")
    return usage_error("--fit-axes takes on or off");
  const bool fit =
      options.constraints && options.joint_overrides.empty() && !(fit_axes && *fit_axes == "off");
  if (!stage || *stage == "output") {
    // On the output, adapted to the clip's own joints: a subject whose knees hinge off the
    // table's is not dragged onto it (docs/design.md, "Where they act").
    options.settings.constraint_stage = ConstraintStage::kOnOutput;
    options.constraint_settings = edit::output_stage_constraint_settings();
  } else if (*stage != "filter") {
    return usage_error("--constraint-stage takes output or filter");
  }
  if (weight) {
    if (!Args::to_double_in("--weight", *weight, 0, kMaxWeight, &value, &error))
      return usage_error(error);
    options.constraint_settings.weight = float(value);
  }
  if (contact && *contact != "auto" && *contact != "off")
    return usage_error("--contact takes auto or off");
  // A recording of orientations has no root position for the contacts to hold.
  options.contacts = contact ? *contact == "auto" : !recording;
  if (smoother && *smoother != "rts" && *smoother != "none")
    return usage_error("--smoother takes rts or none");
  // A transition is offline editing: the smoother (no lag) is its default.
  options.smoother = smoother ? *smoother == "rts" : transition.has_value();
  if (transition_frames) {
    options.frame_uncertainty = edit::transition_uncertainty(
        truth.frame_count, transition_frames->first, transition_frames->second,
        options.settings.measurement_uncertainty, edit::kTransitionUncertainty,
        edit::kTransitionWindow);
  }

  bvh::Clip input = truth;
  if (sigma_deg > 0) edit::add_sensor_noise(&input, sigma_deg, uint64_t(seed_value));
  std::vector<calibration::AxisFit> fits;
  if (fit) {
    // From the motion being filtered (noise and all), never from a clean truth.
    const edit::ClipConstraintDefaults d = edit::clip_constraint_defaults(input, options.units);
    fits = d.fits;
    options.joint_overrides = d.joints;
  }
  // Fitted axes, or a joint file (the subject's own model, as --write-joints saves it): the
  // three-sigma gate of a model that is right.
  if (!options.joint_overrides.empty() &&
      options.settings.constraint_stage == ConstraintStage::kOnOutput)
    options.constraint_settings.gate = edit::kFittedModelGate;
  if (write_joints && !write_joint_file_for(input, options, *write_joints)) return 1;
  bvh::Clip output = input;
  // Big enough to be worth a progress bar: over ~2 s of work.
  const bool long_file = output.frame_count * output.joints.size() > 200000;
  const Status st = edit::filter_clip(&output, options, progress_bar(show_progress && long_file));
  if (st != Status::kOk) {
    std::fprintf(stderr, "suitkf edit: %s: %s\n", in_path.c_str(), to_string(st));
    return 2;
  }
  if (!bvh::write_file(output, *out_path, &error)) {
    std::fprintf(stderr, "suitkf edit: %s\n", error.c_str());
    return 1;
  }
  if (report) {
    if (fit)
      std::printf("joint axes fitted to the input's motion:\n%s\n",
                  edit::describe_axis_fits(input, fits).c_str());
    print_report(truth, input, output, sigma_deg > 0, options.settings.rate_hz, options.units,
                 options.joint_overrides.empty() ? edit::default_joint_specs(input, options.units)
                                                 : options.joint_overrides);
  }
  return 0;
}

}  // namespace suitkf::cli

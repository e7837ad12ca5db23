#include "suitkf/simrun/device_bench.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "suitkf/json/json_string.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/simrun/board_runner.hpp"
#include "suitkf/simrun/simulation.hpp"
#include "suitkf/simrun/suit_sensor_model.hpp"

namespace suitkf::simrun {
namespace {

// One `suitkf sim` run; weight < 0 leaves the board's defaults.
bool simulate(const DeviceBenchOptions& o, const std::string& clip, const BoardInfo& board,
              bool gyro, float weight, SimResult* out, std::string* error, bool calibrate = false) {
  sim::SensorModelParams params;
  params.noise_deg = o.noise_deg;
  params.gyro = gyro;
  if (calibrate) params.mounting_deg = o.mounting_deg;
  SimOptions s;
  s.input = clip;
  s.board = board.name;
  s.model = uniform_sensor_model(*log::find_topology("suit23"), params);
  s.seed = o.seed;
  s.constraint_weight = weight;
  s.calibrate = calibrate;
  s.run.elf = default_image_path(o.build_dir, board);
  s.run.work_dir = o.work_dir;
  s.log_path = o.work_dir + "/device-bench.skflog";
  const bool ok = run_simulation(s, out, error);
  std::remove(s.log_path.c_str());
  std::remove((s.log_path + ".calibration").c_str());
  return ok;
}

int missed(const SimResult& r) { return r.board_frames - r.frames_received; }

}  // namespace

bool run_device_bench(const DeviceBenchOptions& o, std::vector<DeviceRow>* rows, std::string* error,
                      void (*progress)(const std::string&)) {
  for (const std::string& board_name : o.boards) {
    const BoardInfo* board = find_board(board_name);
    if (board == nullptr) {
      *error = "unknown board '" + board_name + "'";
      return false;
    }
    for (const std::string& clip : o.clips) {
      for (const bool gyro : {false, true}) {
        DeviceRow row;
        row.clip = clip_name(clip);
        row.board = board_name;
        row.gyro = gyro;
        if (progress != nullptr)
          progress(row.clip + " on " + board_name + (gyro ? ", with the gyro" : ""));
        SimResult defaults, weight0;
        if (!simulate(o, clip, *board, gyro, -1.0f, &defaults, error) ||
            !simulate(o, clip, *board, gyro, 0.0f, &weight0, error))
          return false;
        row.raw_deg = defaults.figures.raw_rms_deg;
        row.defaults_deg = defaults.figures.filtered_rms_deg;
        row.weight0_deg = weight0.figures.filtered_rms_deg;
        for (const JointError& j : defaults.figures.joints) {
          const double ratio = j.raw_deg > 0 ? j.filtered_deg / j.raw_deg : 0;
          if (ratio > row.worst_ratio) {
            row.worst_ratio = ratio;
            row.worst_joint = j.joint;
          }
        }
        row.dof_raw_deg = defaults.figures.raw.suit_hinge_dof_violation_deg;
        row.dof_defaults_deg = defaults.figures.filtered.suit_hinge_dof_violation_deg;
        row.dof_clip_hinges_raw_deg = defaults.figures.raw.dof_violation_deg;
        row.dof_clip_hinges_defaults_deg = defaults.figures.filtered.dof_violation_deg;
        row.frames_missed = missed(defaults) + missed(weight0);
        if (o.calibration) {
          SimResult calibrated;
          if (!simulate(o, clip, *board, gyro, -1.0f, &calibrated, error, true)) return false;
          row.calibrated = true;
          row.calibrated_deg = calibrated.figures.filtered_rms_deg;
          row.dof_calibrated_deg = calibrated.figures.filtered.suit_hinge_dof_violation_deg;
          for (const FunctionalJoint& j : calibrated.functional_joints)
            row.axis_error_max_deg = j.axis_error_deg < 0 || row.axis_error_max_deg < 0
                                         ? -1.0
                                         : std::max(row.axis_error_max_deg, j.axis_error_deg);
          row.frames_missed += missed(calibrated);
        }
        rows->push_back(row);
        if (progress != nullptr) {  // the row's figures as they come: a long run loses none
          char done[200], cal[40] = "";
          if (row.calibrated)
            std::snprintf(cal, sizeof cal, ", calibrated %.2f", row.calibrated_deg);
          std::snprintf(done, sizeof done,
                        "    raw %.2f, weight 0 %.2f, defaults %.2f (worst %s %.2f x raw)%s",
                        row.raw_deg, row.weight0_deg, row.defaults_deg, row.worst_joint.c_str(),
                        row.worst_ratio, cal);
          progress(done);
        }
      }
    }
  }
  return true;
}

DeviceGoals device_goals(const DeviceRow& r) {
  DeviceGoals g;
  g.constraints_pay = r.defaults_deg <= 0.95 * r.weight0_deg;
  g.beats_raw = r.defaults_deg <= (r.gyro ? 0.5 : 0.75) * r.raw_deg;
  g.no_joint_worse = r.worst_ratio <= 1.0;
  g.dof = r.dof_defaults_deg <= 0.2 * r.dof_raw_deg;
  g.calibrated_beats_raw = r.calibrated && r.calibrated_deg <= (r.gyro ? 0.5 : 0.75) * r.raw_deg;
  g.axes = r.calibrated && r.axis_error_max_deg >= 0 && r.axis_error_max_deg <= 3.0;
  return g;
}

std::string device_bench_table(const DeviceBenchOptions& o, const std::vector<DeviceRow>& rows) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line,
                "suitkf bench device: the boards' defaults through suitkf sim, %.1f deg sensor "
                "noise, seed %llu\njoint-angle RMS error (deg) over every sensed joint; 'w0': the "
                "same loop with the constraint weight 0 (goals: defaults <= 0.95 w0, <= 0.75 raw "
                "orientation-only, <= 0.5 raw with the gyro, no joint worse than raw, DOF <= 20 %% "
                "of raw; DOF: the off-axis rotation at the knees and elbows, deg)\n",
                o.noise_deg, static_cast<unsigned long long>(o.seed));
  out += line;
  if (o.calibration) {
    std::snprintf(line, sizeof line,
                  "'cal': sensors mounted %.0f deg off, suitkf sim --calibrate (goals: the raw "
                  "bounds against the perfectly mounted 'raw', every joint axis within 3 deg)\n",
                  o.mounting_deg);
    out += line;
  }
  out += "\n";
  out +=
      "clip     board       gyro   raw    w0  defaults  /w0   /raw  worst joint /raw        "
      "DOF raw -> out  missed    cal  /raw  axes max  DOF cal\n";
  int pay = 0, raw = 0, joint = 0, dof = 0, cal = 0, axes = 0;
  for (const DeviceRow& r : rows) {
    const DeviceGoals g = device_goals(r);
    pay += g.constraints_pay;
    raw += g.beats_raw;
    joint += g.no_joint_worse;
    dof += g.dof;
    cal += g.calibrated_beats_raw;
    axes += g.axes;
    std::snprintf(
        line, sizeof line,
        "%-8s %-11s %-4s %6.2f %5.2f %6.2f   %5.3f%s %5.3f%s %-14s %5.2f%s %6.2f -> %5.2f%s "
        "%3d\n",
        r.clip.c_str(), r.board.c_str(), r.gyro ? "yes" : "no", r.raw_deg, r.weight0_deg,
        r.defaults_deg, r.defaults_deg / r.weight0_deg, g.constraints_pay ? " " : "*",
        r.defaults_deg / r.raw_deg, g.beats_raw ? " " : "*", r.worst_joint.c_str(), r.worst_ratio,
        g.no_joint_worse ? " " : "*", r.dof_raw_deg, r.dof_defaults_deg, g.dof ? " " : "*",
        r.frames_missed);
    out += line;
    if (r.calibrated) {
      out.pop_back();  // the row goes on
      std::snprintf(line, sizeof line, " %6.2f %5.3f%s %6.2f%s  %6.2f\n", r.calibrated_deg,
                    r.calibrated_deg / r.raw_deg, g.calibrated_beats_raw ? " " : "*",
                    r.axis_error_max_deg, g.axes ? " " : "*", r.dof_calibrated_deg);
      out += line;
    }
  }
  const int n = static_cast<int>(rows.size());
  std::snprintf(line, sizeof line,
                "\ngoals met (* marks a miss): constraints pay %d/%d, below raw %d/%d, no joint "
                "worse than raw %d/%d, DOF %d/%d\n",
                pay, n, raw, n, joint, n, dof, n);
  out += line;
  if (o.calibration) {
    std::snprintf(line, sizeof line,
                  "calibrated: below the perfectly mounted raw %d/%d, joint axes within 3 deg "
                  "%d/%d\n",
                  cal, n, axes, n);
    out += line;
  }
  return out;
}

std::string device_bench_json(const DeviceBenchOptions& o, const std::vector<DeviceRow>& rows) {
  std::string out = "{\"noise_deg\": " + std::to_string(o.noise_deg) +
                    ", \"seed\": " + std::to_string(o.seed) + ", \"rows\": [";
  char buf[1024];
  for (size_t i = 0; i < rows.size(); ++i) {
    const DeviceRow& r = rows[i];
    const DeviceGoals g = device_goals(r);
    std::snprintf(buf, sizeof buf,
                  "%s{\"clip\": %s, \"board\": %s, \"gyro\": %s, \"raw_deg\": %.4f, "
                  "\"weight0_deg\": %.4f, \"defaults_deg\": %.4f, \"worst_joint\": %s, "
                  "\"worst_ratio\": %.4f, \"dof_raw_deg\": %.4f, \"dof_defaults_deg\": %.4f, "
                  "\"dof_clip_hinges_raw_deg\": %.4f, \"dof_clip_hinges_defaults_deg\": %.4f, "
                  "\"frames_missed\": %d, \"calibrated\": %s, \"calibrated_deg\": %.4f, "
                  "\"axis_error_max_deg\": %.4f, \"dof_calibrated_deg\": %.4f, \"goals\": "
                  "{\"constraints_pay\": %s, "
                  "\"beats_raw\": %s, \"no_joint_worse\": %s, \"dof\": %s, "
                  "\"calibrated_beats_raw\": %s, \"axes\": %s}}",
                  i ? ", " : "", json::json_string(r.clip).c_str(),
                  json::json_string(r.board).c_str(), r.gyro ? "true" : "false", r.raw_deg,
                  r.weight0_deg, r.defaults_deg, json::json_string(r.worst_joint).c_str(),
                  r.worst_ratio, r.dof_raw_deg, r.dof_defaults_deg, r.dof_clip_hinges_raw_deg,
                  r.dof_clip_hinges_defaults_deg, r.frames_missed, r.calibrated ? "true" : "false",
                  r.calibrated_deg, r.axis_error_max_deg, r.dof_calibrated_deg,
                  g.constraints_pay ? "true" : "false", g.beats_raw ? "true" : "false",
                  g.no_joint_worse ? "true" : "false", g.dof ? "true" : "false",
                  g.calibrated_beats_raw ? "true" : "false", g.axes ? "true" : "false");
    out += buf;
  }
  return out + "]}\n";
}

}  // namespace suitkf::simrun

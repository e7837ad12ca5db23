#include "suitkf/calibration/recording_calibration.hpp"

#include <cmath>
#include <cstdio>

#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"

namespace suitkf::calibration {
namespace {

// The recording's sensor on each suit23 segment, -1 where none.
std::vector<int> sensor_of_segment(const io::SuitRecording& recording) {
  std::vector<int> out(topologies::kSuit23Count, -1);
  for (int s = 0; s < recording.segment_count(); ++s) {
    const int segment = io::suit23_segment_for(recording.segment_names[s]);
    if (segment >= 0) out[segment] = s;
  }
  return out;
}

std::vector<Eigen::Quaterniond> sensor_track(const io::SuitRecording& recording, int sensor,
                                             int first_row, int end_row) {
  std::vector<Eigen::Quaterniond> out;
  for (int r = first_row; r < end_row; ++r) {
    const double* q = recording.at(r, sensor).q_wxyz;
    out.emplace_back(q[0], q[1], q[2], q[3]);
  }
  return out;
}

}  // namespace

std::vector<RecordedHinge> calibrate_recording_hinges(const io::SuitRecording& recording,
                                                      int first_row, int rows,
                                                      const AxisFitSettings& settings) {
  return calibrate_recording_hinges(recording, sensor_of_segment(recording), first_row, rows,
                                    settings);
}

std::vector<RecordedHinge> calibrate_recording_hinges(const io::SuitRecording& recording,
                                                      const std::vector<int>& sensor, int first_row,
                                                      int rows, const AxisFitSettings& settings) {
  std::vector<RecordedHinge> out;
  const int begin = std::max(0, first_row);
  const int end = rows > 0 ? std::min(recording.row_count(), begin + rows) : recording.row_count();
  if (end <= begin || int(sensor.size()) != topologies::kSuit23Count) return out;
  for (int i = 1; i < topologies::kSuit23Count; ++i) {
    const JointSpec& joint = topologies::kSuit23Joints[i];
    const int parent = topologies::kSuit23[i].parent;
    if (joint.dof != 1 || sensor[i] < 0 || parent < 0 || sensor[parent] < 0) continue;
    RecordedHinge h;
    h.segment = topologies::kSuit23[i].name;
    h.parent = topologies::kSuit23[parent].name;
    h.segment_index = i;
    h.parent_index = parent;
    const auto q_parent = sensor_track(recording, sensor[parent], begin, end);
    const auto q_child = sensor_track(recording, sensor[i], begin, end);
    h.fit = fit_hinge_between_sensors(q_parent, q_child, settings);
    const Eigen::Vector3d table(joint.axes[0][0], joint.axes[0][1], joint.axes[0][2]);
    h.uncalibrated_violation_rms_deg = hinge_violation_rms_deg(q_parent, q_child, table, table);
    out.push_back(h);
  }
  return out;
}

std::string describe_recorded_hinges(const std::vector<RecordedHinge>& hinges) {
  std::string out;
  char line[320];
  std::snprintf(line, sizeof(line), "%-14s %-14s %-7s %21s %21s %8s %10s %11s %10s  %s\n", "hinge",
                "parent", "fit", "axis in parent sensor", "axis in child sensor", "+- (deg)",
                "excitation", "error uncal", "error cal", "reason");
  out += line;
  double before = 0, after = 0;
  int fitted = 0;
  for (const RecordedHinge& h : hinges) {
    const SensorHingeFit& f = h.fit;
    const bool ok = f.outcome == AxisFitOutcome::kFitted;
    const Eigen::Vector3d& p = f.axis_in_parent_sensor;
    const Eigen::Vector3d& c = f.axis_in_child_sensor;
    std::snprintf(line, sizeof(line),
                  "%-14s %-14s %-7s %6.3f %6.3f %6.3f  %6.3f %6.3f %6.3f  %8.2f %10.1f %11.2f "
                  "%10.2f  %s\n",
                  h.segment.c_str(), h.parent.c_str(), ok ? "fitted" : "refused", p.x(), p.y(),
                  p.z(), c.x(), c.y(), c.z(), f.uncertainty_deg, f.excitation_deg,
                  h.uncalibrated_violation_rms_deg, f.violation_rms_deg,
                  ok ? "" : (std::string(to_string(f.outcome)) + ": " + f.reason).c_str());
    out += line;
    if (!ok) continue;
    before += h.uncalibrated_violation_rms_deg * h.uncalibrated_violation_rms_deg;
    after += f.violation_rms_deg * f.violation_rms_deg;
    ++fitted;
  }
  if (fitted > 0) {
    std::snprintf(line, sizeof(line),
                  "hinge constraint error over the %d fitted hinges (RMS): %.2f deg "
                  "uncalibrated, %.2f deg calibrated\n",
                  fitted, std::sqrt(before / fitted), std::sqrt(after / fitted));
    out += line;
  }
  return out;
}

}  // namespace suitkf::calibration

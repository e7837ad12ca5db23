#include "suitkf/calibration/suit_calibration.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/calibration/wearer_facing.hpp"

namespace suitkf::calibration {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

Eigen::Quaterniond quat(const float q[4]) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

Eigen::Quaterniond sample_q(const io::SuitRecording& rec, int row, int sensor) {
  const double* q = rec.at(row, sensor).q_wxyz;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

// The joint's parent-relative rotations over the rows with the pose's mountings applied.
std::vector<Eigen::Quaterniond> joint_track(const io::SuitRecording& rec,
                                            const SegmentMounting& parent,
                                            const SegmentMounting& child, int first, int end) {
  constexpr int kMostRows = 4000;  // a median of that many is plenty
  const int step = std::max(1, (end - first) / kMostRows);
  std::vector<Eigen::Quaterniond> out;
  for (int row = first; row < end; row += step)
    out.push_back((sample_q(rec, row, parent.sensor) * parent.q_sensor_segment).conjugate() *
                  (sample_q(rec, row, child.sensor) * child.q_sensor_segment));
  return out;
}

}  // namespace

firmware::SuitConfig boards_suit() {
  firmware::SuitConfig s;
  s.segments = topologies::kSuit23;
  s.joints = topologies::kSuit23Joints;
  s.count = topologies::kSuit23Count;
  s.n_pose = boards::kSuitNPose;
  s.t_pose = boards::kSuitTPose;
  s.topology_hash = firmware::topology_hash(topologies::kSuit23, topologies::kSuit23Count);
  return s;
}

SuitCalibration calibrate_suit(const io::SuitRecording& recording,
                               const std::vector<int>& sensor_of_segment,
                               const firmware::SuitConfig& suit,
                               const Eigen::Quaterniond& q_model_recording,
                               const SuitCalibrationRequest& request) {
  SuitCalibration out;
  const float(*reference)[4] = request.t_pose ? suit.t_pose : suit.n_pose;
  out.pose = calibrate_pose(recording, sensor_of_segment, reference, q_model_recording,
                            request.pose_first, request.pose_end, request.pose);
  std::vector<const SegmentMounting*> mounting(size_t(suit.count), nullptr);
  for (const SegmentMounting& m : out.pose.mountings)
    if (m.ok) mounting[size_t(m.segment)] = &m;
  const int first = request.functional_first;
  const int end = request.functional_end > first ? request.functional_end : recording.row_count();

  // Pass 1, without the heading: each fitted hinge's axis in its parent segment's frame, signed
  // by the flexion, and how far about the vertical it points from the table's axis in the pose.
  std::vector<double> sign_of;  // per hinge: the fit's axis pair times this flexes positive
  std::vector<HingeInPose> in_pose;
  for (RecordedHinge& fit :
       calibrate_recording_hinges(recording, sensor_of_segment, first, end - first, request.axes)) {
    CalibratedHinge h;
    h.fit = fit;
    const SegmentMounting* mp = mounting[size_t(fit.parent_index)];
    const SegmentMounting* mc = mounting[size_t(fit.segment_index)];
    h.used = mp != nullptr && mc != nullptr && fit.fit.outcome == AxisFitOutcome::kFitted;
    const JointSpec& table_joint = suit.joints[fit.segment_index];
    h.axis_in_parent_segment = h.axis_in_child_segment =  // what it keeps unless fitted
        Eigen::Vector3d(table_joint.axes[0][0], table_joint.axes[0][1], table_joint.axes[0][2]);
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    double sign = 1.0;
    if (h.used) {
      const JointSpec& joint = suit.joints[fit.segment_index];
      a = mp->q_sensor_segment.conjugate() * fit.fit.axis_in_parent_sensor;
      sign = flexion_sign(joint_track(recording, *mp, *mc, first, end), a, joint);
      a *= sign;
      in_pose.push_back(
          HingeInPose{a, Eigen::Vector3d(joint.axes[0][0], joint.axes[0][1], joint.axes[0][2]),
                      quat(reference[fit.parent_index])});
    }
    sign_of.push_back(sign);
    out.hinges.push_back(h);
  }
  out.heading_hinges = int(in_pose.size());
  const double heading = wearer_facing_rad(in_pose);
  out.heading_deg = heading * kRadToDeg;
  const Eigen::Quaterniond facing(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitY()));

  // Pass 2: the mountings with the wearer's facing, q_sensor_segment = conj(mean) facing ref.
  firmware::CalibrationRecord& r = out.record;
  r.topology_hash = suit.topology_hash;
  r.count = uint8_t(suit.count);
  for (int i = 0; i < suit.count; ++i) {
    r.mounting[i][0] = 1.0f;  // unsensed segments: identity, as the table has it
    for (int k = 1; k < 4; ++k) r.mounting[i][k] = 0.0f;
  }
  for (SegmentMounting& m : out.pose.mountings) {
    m.q_sensor_segment =
        (m.q_model_sensor_mean.conjugate() * facing * quat(reference[m.segment])).normalized();
    if (m.q_sensor_segment.w() < 0) m.q_sensor_segment.coeffs() *= -1.0;
    if (!m.ok) continue;
    const Eigen::Quaterniond& q = m.q_sensor_segment;
    const double v[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int k = 0; k < 4; ++k) r.mounting[m.segment][k] = float(v[k]);
  }
  for (size_t k = 0; k < out.hinges.size(); ++k) {
    CalibratedHinge& h = out.hinges[k];
    if (!h.used) continue;
    const SegmentMounting& mp = *mounting[size_t(h.fit.parent_index)];
    const SegmentMounting& mc = *mounting[size_t(h.fit.segment_index)];
    const double sign = sign_of[k];
    h.axis_in_parent_segment =
        sign * (mp.q_sensor_segment.conjugate() * h.fit.fit.axis_in_parent_sensor);
    h.axis_in_child_segment =
        sign * (mc.q_sensor_segment.conjugate() * h.fit.fit.axis_in_child_sensor);
    h.frames_disagree_deg = angle_deg(h.axis_in_parent_segment, h.axis_in_child_segment);
    const JointSpec& joint = suit.joints[h.fit.segment_index];
    h.from_table_deg =
        angle_deg(h.axis_in_parent_segment,
                  Eigen::Vector3d(joint.axes[0][0], joint.axes[0][1], joint.axes[0][2]));
    const Eigen::Vector3d a = h.axis_in_parent_segment.normalized();
    for (int j = 0; j < 3; ++j) r.axes[h.fit.segment_index][0][j] = float(a[j]);
  }
  return out;
}

std::string describe_calibration(const SuitCalibration& c, const firmware::SuitConfig& suit) {
  std::string out;
  char line[512];
  std::snprintf(line, sizeof(line), "%-14s %-16s %-30s %10s  %s\n", "segment", "sensor (column)",
                "q_sensor_segment (w x y z)", "spread", "");
  out += line;
  for (const SegmentMounting& m : c.pose.mountings) {
    const Eigen::Quaterniond& q = m.q_sensor_segment;
    std::snprintf(line, sizeof(line), "%-14s %-16d %7.4f %7.4f %7.4f %7.4f %6.2f deg  %s\n",
                  suit.segments[m.segment].name, m.sensor, q.w(), q.x(), q.y(), q.z(), m.spread_deg,
                  m.ok ? "ok" : ("refused: " + m.reason).c_str());
    out += line;
  }
  if (!c.pose.error.empty()) out += "pose refused: " + c.pose.error + "\n";
  if (c.heading_hinges > 0) {
    std::snprintf(line, sizeof(line),
                  "the wearer faced %.1f deg about the vertical from the model's forward (from %d "
                  "fitted hinges)\n",
                  c.heading_deg, c.heading_hinges);
  } else {
    std::snprintf(line, sizeof(line),
                  "no hinge fitted: the wearer is taken as facing the model's forward (the pose "
                  "alone cannot tell the heading)\n");
  }
  out += line;
  if (c.hinges.empty()) return out;
  std::snprintf(line, sizeof(line), "%-14s %-8s %22s %9s %10s %11s %10s  %s\n", "hinge", "fit",
                "axis in parent segment", "+- (deg)", "from table", "parent/child", "excitation",
                "");
  out += line;
  for (const CalibratedHinge& h : c.hinges) {
    const Eigen::Vector3d& a = h.axis_in_parent_segment;
    const bool fitted = h.fit.fit.outcome == AxisFitOutcome::kFitted;
    std::string note = h.used ? "" : "kept the table's axis: ";
    if (!fitted)
      note += std::string(to_string(h.fit.fit.outcome)) + ": " + h.fit.fit.reason;
    else if (!h.used)
      note += "a mounting on either side was refused";
    std::snprintf(line, sizeof(line),
                  "%-14s %-8s %6.3f %6.3f %6.3f   %9.2f %6.1f deg %7.1f deg %6.1f deg  %s\n",
                  h.fit.segment.c_str(), fitted ? "fitted" : "refused", a.x(), a.y(), a.z(),
                  h.fit.fit.uncertainty_deg, h.from_table_deg, h.frames_disagree_deg,
                  h.fit.fit.excitation_deg, note.c_str());
    out += line;
  }
  return out;
}

bool write_calibration_file(const std::string& path, const firmware::CalibrationRecord& record,
                            std::string* error) {
  uint8_t bytes[firmware::kMaxCalibrationRecordSize];
  const size_t n = firmware::encode_calibration(record, protocol::ByteSpan(bytes, sizeof(bytes)));
  if (n == 0) {
    *error = "the calibration does not fit a record";
    return false;
  }
  std::ofstream file(path, std::ios::binary);
  file.write(reinterpret_cast<const char*>(bytes), std::streamsize(n));
  file.close();
  if (!file) {
    *error = path + ": cannot write: " + std::strerror(errno);
    return false;
  }
  return true;
}

bool read_calibration_file(const std::string& path, uint32_t topology_hash,
                           firmware::CalibrationRecord* record, std::string* error) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    *error = path + ": cannot open: " + std::strerror(errno);
    return false;
  }
  // One byte past the largest record, so that a longer file is told apart.
  std::vector<uint8_t> bytes(firmware::kMaxCalibrationRecordSize + 1);
  file.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  bytes.resize(size_t(file.gcount()));
  if (bytes.size() > firmware::kMaxCalibrationRecordSize) {
    *error = path + ": longer than any calibration record";
    return false;
  }
  const firmware::RecordStatus st = firmware::decode_calibration(
      protocol::ConstByteSpan(bytes.data(), bytes.size()), topology_hash, record);
  if (st != firmware::RecordStatus::kOk) {
    *error = path + ": " + firmware::to_string(st);
    return false;
  }
  if (bytes.size() != firmware::calibration_record_size(record->count)) {
    *error = path + ": bytes after the calibration record";
    return false;
  }
  return true;
}

}  // namespace suitkf::calibration

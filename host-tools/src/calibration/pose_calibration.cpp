#include "suitkf/calibration/pose_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace suitkf::calibration {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

Eigen::Quaterniond sample_q(const io::SuitRecording& rec, int row, int sensor) {
  const double* q = rec.at(row, sensor).q_wxyz;
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

bool all_identical(const io::SuitRecording& rec, int sensor, int first, int end) {
  const double* a = rec.at(first, sensor).q_wxyz;
  for (int r = first + 1; r < end; ++r) {
    const double* b = rec.at(r, sensor).q_wxyz;
    for (int k = 0; k < 4; ++k)
      if (a[k] != b[k]) return false;
  }
  return true;
}

}  // namespace

bool PoseCalibration::ok() const {
  if (!error.empty() || mountings.empty()) return false;
  for (const SegmentMounting& m : mountings)
    if (!m.ok) return false;
  return true;
}

Eigen::Quaterniond chordal_mean(const std::vector<Eigen::Quaterniond>& q, double* spread_deg) {
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (const Eigen::Quaterniond& s : q) {
    const Eigen::Vector4d v = s.coeffs();
    sum += (sum.dot(v) < 0 ? -1.0 : 1.0) * v;
  }
  Eigen::Quaterniond mean(sum.normalized());  // coeffs() order (x y z w) both ways
  double sq = 0;
  for (const Eigen::Quaterniond& s : q) {
    const double a = mean.angularDistance(s);
    sq += a * a;
  }
  if (spread_deg != nullptr) *spread_deg = q.empty() ? 0 : std::sqrt(sq / q.size()) * kRadToDeg;
  return mean;
}

std::vector<StillRun> find_still_runs(const io::SuitRecording& recording,
                                      const std::vector<int>& sensor_of_segment, int window_rows,
                                      const PoseSettings& settings) {
  std::vector<StillRun> runs;
  if (window_rows < settings.min_rows) window_rows = settings.min_rows;
  const int step = std::max(1, window_rows / 4);
  std::vector<Eigen::Quaterniond> q;
  for (int first = 0; first + window_rows <= recording.row_count(); first += step) {
    double largest = 0;
    bool still = true;
    for (const int sensor : sensor_of_segment) {
      if (sensor < 0) continue;
      q.clear();
      for (int r = first; r < first + window_rows; ++r) q.push_back(sample_q(recording, r, sensor));
      double spread = 0;
      chordal_mean(q, &spread);
      largest = std::max(largest, spread);
      if (spread > settings.max_spread_deg) {
        still = false;
        break;
      }
    }
    if (!still) continue;
    if (!runs.empty() && first <= runs.back().end_row) {
      runs.back().end_row = first + window_rows;
      runs.back().largest_spread_deg = std::max(runs.back().largest_spread_deg, largest);
    } else {
      runs.push_back(StillRun{first, first + window_rows, largest});
    }
  }
  return runs;
}

PoseCalibration calibrate_pose(const io::SuitRecording& recording,
                               const std::vector<int>& sensor_of_segment,
                               const float (*reference)[4],
                               const Eigen::Quaterniond& q_model_recording, int first_row,
                               int end_row, const PoseSettings& settings) {
  PoseCalibration out;
  if (first_row < 0 || end_row > recording.row_count() || end_row - first_row < settings.min_rows) {
    out.error = "the pose needs at least " + std::to_string(settings.min_rows) +
                " rows inside the recording's " + std::to_string(recording.row_count());
    return out;
  }
  for (size_t seg = 0; seg < sensor_of_segment.size(); ++seg) {
    const int sensor = sensor_of_segment[seg];
    if (sensor < 0) continue;
    SegmentMounting m;
    m.segment = int(seg);
    m.sensor = sensor;
    std::vector<Eigen::Quaterniond> q;
    for (int r = first_row; r < end_row; ++r)
      q.push_back(q_model_recording * sample_q(recording, r, sensor));
    const Eigen::Quaterniond mean = chordal_mean(q, &m.spread_deg);
    const float* ref = reference[seg];
    const Eigen::Quaterniond q_ref(ref[0], ref[1], ref[2], ref[3]);
    m.q_model_sensor_mean = mean;
    m.q_sensor_segment = (mean.conjugate() * q_ref).normalized();
    if (m.q_sensor_segment.w() < 0) m.q_sensor_segment.coeffs() *= -1.0;
    char why[160];
    if (all_identical(recording, sensor, first_row, end_row)) {
      m.reason = "silent: the same sample in every row of the pose";
    } else if (m.spread_deg > settings.max_spread_deg) {
      std::snprintf(why, sizeof(why),
                    "moved during the pose: %.1f deg RMS from its mean (at most %.1f)",
                    m.spread_deg, settings.max_spread_deg);
      m.reason = why;
    } else {
      m.ok = true;
    }
    out.mountings.push_back(m);
  }
  if (out.mountings.empty()) out.error = "no segment of the map has a sensor";
  return out;
}

}  // namespace suitkf::calibration

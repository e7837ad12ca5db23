#include "suitkf/simrun/recording_figures.hpp"

#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/metrics/joint_metrics.hpp"
#include "suitkf/metrics/motion_metrics.hpp"

namespace suitkf::simrun {
namespace {

Quat<double> to_quat(const Eigen::Quaterniond& q) {
  return Quat<double>(q.w(), q.x(), q.y(), q.z());
}

int recorded_ancestor(const log::KnownTopology& suit, const std::vector<bool>& recorded, int s) {
  for (int p = suit.segments[s].parent; p >= 0; p = suit.segments[p].parent) {
    if (recorded[p]) return p;
  }
  return -1;
}

// frames x recorded segments, relative to the nearest recorded ancestor.
metrics::QuatSeq sensed_angles(const OrientationSeq& m, const std::vector<int>& sensed,
                               const std::vector<int>& ancestor) {
  metrics::QuatSeq out;
  for (const std::vector<Eigen::Quaterniond>& f : m) {
    for (size_t i = 0; i < sensed.size(); ++i) {
      const int a = ancestor[i];
      out.push_back(to_quat(a < 0 ? f[sensed[i]] : f[a].conjugate() * f[sensed[i]]));
    }
  }
  return out;
}

metrics::ConstraintFigures joint_figures(const OrientationSeq& m, const log::KnownTopology& suit,
                                         const std::vector<JointSpec>& specs) {
  metrics::QuatSeq local;
  for (const std::vector<Eigen::Quaterniond>& f : m) {
    for (int s = 0; s < suit.count; ++s) {
      const int p = suit.segments[s].parent;
      local.push_back(to_quat(p < 0 ? f[s] : f[p].conjugate() * f[s]));
    }
  }
  return metrics::constraint_figures(local, specs);
}

double pct(const metrics::ConstraintFigures& c) {
  return c.joint_frames > 0 ? 100.0 * c.range_violations / c.joint_frames : 0.0;
}

}  // namespace

bool compute_recording_figures(const OrientationSeq& raw, const OrientationSeq& filtered,
                               const log::KnownTopology& suit, const std::vector<bool>& recorded,
                               double rate_hz, RecordingFigures* out, std::string* error) {
  if (raw.size() != filtered.size() || raw.size() < 3 ||
      recorded.size() != static_cast<size_t>(suit.count)) {
    *error = "the raw and filtered motions do not match, or are too short";
    return false;
  }
  std::vector<int> sensed, ancestor;
  for (int s = 0; s < suit.count; ++s) {
    if (!recorded[s]) continue;
    sensed.push_back(s);
    ancestor.push_back(recorded_ancestor(suit, recorded, s));
  }
  if (sensed.empty()) {
    *error = "no segment has recorded data";
    return false;
  }
  RecordingFigures f;
  f.frames = static_cast<int>(raw.size());
  f.rate_hz = rate_hz;
  const int n = static_cast<int>(sensed.size());
  const metrics::QuatSeq r = sensed_angles(raw, sensed, ancestor);
  const metrics::QuatSeq q = sensed_angles(filtered, sensed, ancestor);
  for (int i = 0; i < n; ++i) {
    RecordedSegmentJitter j;
    j.segment = suit.segments[sensed[i]].name;
    j.relative_to = ancestor[i] < 0 ? "" : suit.segments[ancestor[i]].name;
    j.raw_deg_s2 = metrics::rms_angular_acceleration_deg_s2(r, n, rate_hz, {i});
    j.filtered_deg_s2 = metrics::rms_angular_acceleration_deg_s2(q, n, rate_hz, {i});
    f.segments.push_back(j);
  }
  f.raw_jitter_deg_s2 = metrics::rms_angular_acceleration_deg_s2(r, n, rate_hz);
  f.filtered_jitter_deg_s2 = metrics::rms_angular_acceleration_deg_s2(q, n, rate_hz);
  // The suit's table carries free joints; its constraints are a table of their own.
  const bool suit23 = suit.count == topologies::kSuit23Count;
  std::vector<JointSpec> specs;
  for (int s = 0; s < suit.count; ++s)
    specs.push_back(suit23 ? topologies::kSuit23Joints[s] : suit.segments[s].joint);
  const metrics::ConstraintFigures cr = joint_figures(raw, suit, specs);
  const metrics::ConstraintFigures cf = joint_figures(filtered, suit, specs);
  f.raw_dof_violation_deg = cr.dof_violation_rms_deg;
  f.filtered_dof_violation_deg = cf.dof_violation_rms_deg;
  f.raw_range_violation_pct = pct(cr);
  f.filtered_range_violation_pct = pct(cf);
  *out = std::move(f);
  return true;
}

}  // namespace suitkf::simrun

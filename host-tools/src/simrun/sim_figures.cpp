#include "suitkf/simrun/sim_figures.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/edit/clip_filter.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/evaluation/accuracy_metrics.hpp"
#include "suitkf/metrics/clip_rotations.hpp"
#include "suitkf/metrics/foot_contact.hpp"
#include "suitkf/metrics/joint_metrics.hpp"

namespace suitkf::simrun {
namespace {

constexpr double kDeg = 180.0 / M_PI;

bool is_sensed(const sim::SuitRetarget& map, int joint) {
  return std::find(map.sensor_joints.begin(), map.sensor_joints.end(), joint) !=
         map.sensor_joints.end();
}

int sensed_ancestor(const bvh::Clip& clip, const sim::SuitRetarget& map, int joint) {
  for (int p = clip.joints[joint].parent; p >= 0; p = clip.joints[p].parent) {
    if (is_sensed(map, p)) return p;
  }
  return -1;
}

Quat<double> to_quat(const Eigen::Quaterniond& q) {
  return Quat<double>(q.w(), q.x(), q.y(), q.z());
}

// frames x sensed joints (frame-major), relative to the nearest sensed ancestor.
metrics::QuatSeq sensed_angles(const bvh::Clip& clip, const sim::SuitRetarget& map,
                               int first_frame) {
  metrics::QuatSeq out;
  for (int f = first_frame; f < clip.frame_count; ++f) {
    const std::vector<Eigen::Quaterniond> world = bvh::global_rotations(clip, f);
    for (int j : map.sensor_joints) {
      const int a = sensed_ancestor(clip, map, j);
      out.push_back(to_quat(a < 0 ? world[j] : world[a].conjugate() * world[j]));
    }
  }
  return out;
}

double rms_deg(const metrics::QuatSeq& a, const metrics::QuatSeq& b, int n, int joint) {
  return metrics::rms_angle_deg(a, b, n, {joint});
}

// Per step and joint the rotation vector between consecutive frames; the lag maximising their
// dot product with the truth's, summed (as evaluation::measure does).
double lag_frames(const metrics::QuatSeq& truth, const metrics::QuatSeq& q, int n) {
  const int frames = static_cast<int>(q.size()) / n;
  auto rates = [&](const metrics::QuatSeq& s) {
    std::vector<Vec3<double>> r;
    for (int f = 0; f + 1 < frames; ++f)
      for (int j = 0; j < n; ++j)
        r.push_back(metrics::rotation_vector(
            multiply(conjugate(s[size_t(f) * n + j]), s[size_t(f + 1) * n + j])));
    return r;
  };
  const std::vector<Vec3<double>> a = rates(truth), b = rates(q);
  const long steps = frames - 1;
  std::vector<double> xcov;
  for (int k = evaluation::kMinLag; k <= evaluation::kMaxLag; ++k) {
    double sum = 0;
    for (long t = std::max(0L, long(-k)); t < steps && t + k < steps; ++t)
      for (int j = 0; j < n; ++j) sum += a[size_t(t) * n + j].dot(b[size_t(t + k) * n + j]);
    xcov.push_back(sum);
  }
  return evaluation::peak_lag(xcov);
}

metrics::QuatSeq drop_frames(const metrics::QuatSeq& q, int joints, int first) {
  return metrics::QuatSeq(q.begin() + long(first) * joints, q.end());
}

// The clip's joint specs with every joint that is not a hinge of the suit too (suit23, the
// retarget's topology) made a ball joint: constraint_figures counts hinges alone.
std::vector<JointSpec> suit_hinges_only(std::vector<JointSpec> specs,
                                        const sim::SuitRetarget& map) {
  for (size_t j = 0; j < specs.size(); ++j) {
    const int s = j < map.segment_of_clip_joint.size() ? map.segment_of_clip_joint[j] : -1;
    if (s < 0 || topologies::kSuit23Joints[s].dof != 1) specs[j].dof = 3;
  }
  return specs;
}

MotionFigures motion_figures(const bvh::Clip& clip, const metrics::QuatSeq& angles,
                             const metrics::QuatSeq& truth_angles, int n,
                             const std::vector<JointSpec>& specs,
                             const std::vector<JointSpec>& suit_hinge_specs,
                             const std::vector<metrics::FootContacts>& contacts, int first,
                             bool is_truth) {
  MotionFigures m;
  const double rate = 1.0 / clip.frame_time_s;
  m.jitter_deg_s2 = metrics::rms_angular_acceleration_deg_s2(angles, n, rate);
  m.lag_frames = is_truth ? 0.0 : lag_frames(truth_angles, angles, n);
  const int joints = static_cast<int>(clip.joints.size());
  const metrics::QuatSeq local = drop_frames(metrics::clip_local_rotations(clip), joints, first);
  const metrics::ConstraintFigures c = metrics::constraint_figures(local, specs);
  m.dof_violation_deg = c.dof_violation_rms_deg;
  m.suit_hinge_dof_violation_deg =
      metrics::constraint_figures(local, suit_hinge_specs).dof_violation_rms_deg;
  m.range_violation_pct = c.joint_frames > 0 ? 100.0 * c.range_violations / c.joint_frames : 0;
  m.foot_skate_m_s = metrics::foot_skate(clip, contacts, edit::ClipUnits{}.metres_per_unit);
  return m;
}

}  // namespace

bool compute_figures(const bvh::Clip& truth, const bvh::Clip& raw, const bvh::Clip& filtered,
                     const sim::SuitRetarget& map, int first_frame, SimFigures* out,
                     std::string* error) {
  for (const bvh::Clip* c : {&raw, &filtered}) {
    if (c->frame_count != truth.frame_count || c->joints.size() != truth.joints.size()) {
      *error = "the output does not have the clip's skeleton and frame count";
      return false;
    }
  }
  if (first_frame < 0 || truth.frame_count - first_frame < 3 || map.sensor_joints.empty()) {
    *error = "too few frames or no sensed joints to compare";
    return false;
  }
  auto model = std::make_unique<BodyModel<kMaxSegments>>();
  if (edit::body_model_from_clip(truth, edit::ClipUnits{}, model.get()) != Status::kOk) {
    *error = "the clip is not a skeleton the estimator holds";
    return false;
  }
  const std::vector<JointSpec> specs = evaluation::model_joints(*model);
  const std::vector<JointSpec> suit_hinges = suit_hinges_only(specs, map);
  std::vector<metrics::FootContacts> contacts =
      metrics::detect_contacts(truth, metrics::default_foot_joints(truth));
  for (metrics::FootContacts& c : contacts) {
    for (int f = 0; f < first_frame && f < int(c.in_contact.size()); ++f) c.in_contact[f] = 0;
  }
  SimFigures s;
  s.first_frame = first_frame;
  s.frames = truth.frame_count - first_frame;
  s.rate_hz = 1.0 / truth.frame_time_s;
  const int n = static_cast<int>(map.sensor_joints.size());
  const metrics::QuatSeq t = sensed_angles(truth, map, first_frame);
  const metrics::QuatSeq r = sensed_angles(raw, map, first_frame);
  const metrics::QuatSeq f = sensed_angles(filtered, map, first_frame);
  for (int i = 0; i < n; ++i) {
    JointError e;
    const int j = map.sensor_joints[i];
    e.joint = truth.joints[j].name;
    const int a = sensed_ancestor(truth, map, j);
    e.relative_to = a < 0 ? "" : truth.joints[a].name;
    e.raw_deg = rms_deg(r, t, n, i);
    e.filtered_deg = rms_deg(f, t, n, i);
    s.joints.push_back(e);
  }
  s.raw_rms_deg = metrics::rms_angle_deg(r, t, n);
  s.filtered_rms_deg = metrics::rms_angle_deg(f, t, n);
  s.truth = motion_figures(truth, t, t, n, specs, suit_hinges, contacts, first_frame, true);
  s.raw = motion_figures(raw, r, t, n, specs, suit_hinges, contacts, first_frame, false);
  s.filtered = motion_figures(filtered, f, t, n, specs, suit_hinges, contacts, first_frame, false);
  *out = std::move(s);
  return true;
}

std::vector<std::vector<double>> joint_error_series_deg(const bvh::Clip& truth,
                                                        const bvh::Clip& other,
                                                        const sim::SuitRetarget& map,
                                                        int first_frame) {
  std::vector<std::vector<double>> out;
  if (other.frame_count != truth.frame_count || other.joints.size() != truth.joints.size())
    return out;
  const size_t n = map.sensor_joints.size();
  const metrics::QuatSeq t = sensed_angles(truth, map, first_frame);
  const metrics::QuatSeq o = sensed_angles(other, map, first_frame);
  out.assign(n, {});
  for (size_t k = 0; k < t.size(); ++k) {
    const double dot = std::fabs(t[k].dot(o[k]));  // unit quaternions: cos(angle / 2)
    out[k % n].push_back(2.0 * std::acos(std::min(1.0, dot)) * kDeg);
  }
  return out;
}

std::vector<double> joint_angle_deg(const bvh::Clip& clip, const sim::SuitRetarget& map,
                                    const std::string& joint, int first_frame) {
  std::vector<double> out;
  const int n = static_cast<int>(map.sensor_joints.size());
  int index = -1;
  for (int i = 0; i < n; ++i) {
    if (clip.joints[map.sensor_joints[i]].name == joint) index = i;
  }
  if (index < 0) return out;
  const metrics::QuatSeq q = sensed_angles(clip, map, first_frame);
  for (size_t f = 0; f * n + index < q.size(); ++f) {
    out.push_back(2.0 * std::acos(std::min(1.0, std::fabs(q[f * n + index][0]))) * kDeg);
  }
  return out;
}

}  // namespace suitkf::simrun

#include "suitkf/evaluation/accuracy_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "suitkf/metrics/joint_metrics.hpp"

namespace suitkf::evaluation {
namespace {

constexpr double kDeg = 180.0 / M_PI;

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

// Per joint, the angular velocity between consecutive frames (rad per frame), frame-major.
std::vector<Vec3<double>> joint_rates(const metrics::QuatSeq& q, int joints) {
  const int frames = int(q.size()) / joints;
  std::vector<Vec3<double>> out;
  for (int f = 0; f + 1 < frames; ++f)
    for (int j = 0; j < joints; ++j)
      out.push_back(metrics::rotation_vector(
          multiply(conjugate(q[size_t(f) * joints + j]), q[size_t(f + 1) * joints + j])));
  return out;
}

}  // namespace

const char* group_name(int g) {
  switch (g) {
    case kLegs:
      return "legs";
    case kArms:
      return "arms";
    case kSpineHead:
      return "spine/head";
    default:
      return "all";
  }
}

Group joint_group(const std::string& n) {
  for (const char* leg : {"Hip", "Leg", "Foot", "Toe"})
    if (contains(n, leg) && n != "Hips") return kLegs;
  for (const char* arm : {"Shoulder", "Arm", "Hand", "Finger", "Thumb"})
    if (contains(n, arm)) return kArms;
  return kSpineHead;
}

void AccuracySums::add(const AccuracySums& o) {
  for (int g = 0; g < kGroupCount; ++g) {
    sq_error[g] += o.sq_error[g];
    n_error[g] += o.n_error[g];
  }
  sq_accel += o.sq_accel, n_accel += o.n_accel;
  sq_dof += o.sq_dof, n_dof += o.n_dof;
  range_violations += o.range_violations, joint_frames += o.joint_frames;
  skate_sum += o.skate_sum, skate_clips += o.skate_clips;
  for (size_t k = 0; k < xcov.size() && k < o.xcov.size(); ++k) xcov[k] += o.xcov[k];
  if (sq_joint.size() < o.sq_joint.size()) {
    sq_joint.resize(o.sq_joint.size(), 0.0);
    n_joint.resize(o.sq_joint.size(), 0.0);
  }
  for (size_t j = 0; j < o.sq_joint.size(); ++j)
    sq_joint[j] += o.sq_joint[j], n_joint[j] += o.n_joint[j];
  if (o.has_input) {
    worst_where_input_ok_rad = std::max(worst_where_input_ok_rad, o.worst_where_input_ok_rad);
    start_recovery_frames = std::max(start_recovery_frames, o.start_recovery_frames);
    has_input = true;
  }
}

int recovery_frame(const std::vector<double>& e, double bound) {
  const int frames = int(e.size());
  int run = 0;  // frames in a row within the bound, ending at f
  for (int f = 0; f < frames; ++f) {
    run = e[size_t(f)] <= bound ? run + 1 : 0;
    if (run == kRecoveryWindow) return f - kRecoveryWindow + 1;
  }
  return frames;
}

AccuracySums measure(const metrics::QuatSeq& local, const metrics::QuatSeq* truth,
                     const std::vector<std::string>& names, const std::vector<JointSpec>& joints,
                     double rate_hz, const bvh::Clip* out_clip,
                     const std::vector<metrics::FootContacts>* contacts,
                     const metrics::QuatSeq* input, const std::vector<uint8_t>* skip) {
  AccuracySums s;
  const int n = int(names.size());
  if (n == 0) return s;
  const size_t frames = local.size() / size_t(n);
  if (truth != nullptr && truth->size() == local.size()) {
    s.sq_joint.assign(size_t(n), 0.0);
    s.n_joint.assign(size_t(n), 0.0);
    const bool with_input = input != nullptr && input->size() == local.size();
    const bool with_skip = skip != nullptr && skip->size() == local.size();
    std::vector<double> frame_sq(frames, 0.0), frame_n(frames, 0.0);
    double input_sq = 0, input_n = 0;
    for (size_t f = 0; f < frames; ++f)
      for (int j = 0; j < n; ++j) {
        if (with_skip && (*skip)[f * n + j]) continue;
        const double e = angle_between_rad(local[f * n + j], (*truth)[f * n + j]);
        for (int g : {int(kAll), int(joint_group(names[j]))}) {
          s.sq_error[g] += e * e;
          s.n_error[g] += 1;
        }
        s.sq_joint[size_t(j)] += e * e;
        s.n_joint[size_t(j)] += 1;
        frame_sq[f] += e * e;
        frame_n[f] += 1;
        if (!with_input) continue;
        const double e_in = angle_between_rad((*input)[f * n + j], (*truth)[f * n + j]);
        input_sq += e_in * e_in;
        input_n += 1;
        if (e_in * kDeg < kInputOkDeg)
          s.worst_where_input_ok_rad = std::max(s.worst_where_input_ok_rad, e);
      }
    if (with_input && frames > 0) {
      std::vector<double> frame_rms(frames);
      for (size_t f = 0; f < frames; ++f)
        frame_rms[f] = frame_n[f] > 0 ? std::sqrt(frame_sq[f] / frame_n[f]) : 0.0;
      const double noise = input_n > 0 ? std::sqrt(input_sq / input_n) : 0.0;
      s.start_recovery_frames = recovery_frame(frame_rms, kRecoveryFactor * noise);
      s.has_input = true;
    }
    const std::vector<Vec3<double>> a = joint_rates(*truth, n), b = joint_rates(local, n);
    const long steps = long(frames) - 1;
    for (int k = kMinLag; k <= kMaxLag; ++k) {
      double sum = 0;
      for (long t = std::max(0L, long(-k)); t < steps && t + k < steps; ++t)
        for (int j = 0; j < n; ++j) sum += a[size_t(t) * n + j].dot(b[size_t(t + k) * n + j]);
      s.xcov[size_t(k - kMinLag)] = sum;
    }
  }
  const double jitter = metrics::rms_angular_acceleration_deg_s2(local, n, rate_hz);
  s.n_accel = frames > 2 ? double(frames - 2) * n : 0;
  s.sq_accel = jitter * jitter * s.n_accel;
  const metrics::ConstraintFigures c = metrics::constraint_figures(local, joints);
  int hinges = 0;
  for (const JointSpec& spec : joints) hinges += spec.dof == 1 ? 1 : 0;
  s.n_dof = double(frames) * hinges;
  s.sq_dof = c.dof_violation_rms_deg * c.dof_violation_rms_deg * s.n_dof;
  s.range_violations = c.range_violations;
  s.joint_frames = c.joint_frames;
  if (out_clip != nullptr && contacts != nullptr) {
    const double skate =
        metrics::foot_skate(*out_clip, *contacts, edit::ClipUnits{}.metres_per_unit);
    if (std::isfinite(skate)) s.skate_sum = skate, s.skate_clips = 1;
  }
  return s;
}

double peak_lag(const std::vector<double>& xcov) {
  if (xcov.empty()) return std::numeric_limits<double>::quiet_NaN();
  size_t best = 0;
  for (size_t k = 1; k < xcov.size(); ++k)
    if (xcov[k] > xcov[best]) best = k;
  double offset = 0;
  if (best > 0 && best + 1 < xcov.size()) {
    const double l = xcov[best - 1], c = xcov[best], r = xcov[best + 1];
    const double d = l - 2 * c + r;
    if (d < 0) offset = 0.5 * (l - r) / d;
  }
  return double(best) + offset + kMinLag;
}

AccuracyFigures summarize(const AccuracySums& s) {
  AccuracyFigures f;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int g = 0; g < kGroupCount; ++g)
    f.error_deg[g] = s.n_error[g] > 0 ? std::sqrt(s.sq_error[g] / s.n_error[g]) * kDeg : nan;
  f.jitter_deg_s2 = s.n_accel > 0 ? std::sqrt(s.sq_accel / s.n_accel) : nan;
  f.lag_frames = s.n_error[kAll] > 0 ? peak_lag(s.xcov) : nan;
  f.dof_deg = s.n_dof > 0 ? std::sqrt(s.sq_dof / s.n_dof) : nan;
  f.range_violation_pct = s.joint_frames > 0 ? 100.0 * s.range_violations / s.joint_frames : nan;
  f.skate_m_s = s.skate_clips > 0 ? s.skate_sum / s.skate_clips : nan;
  for (size_t j = 0; j < s.sq_joint.size(); ++j) {
    if (!(s.n_joint[j] > 0)) continue;
    const double e = std::sqrt(s.sq_joint[j] / s.n_joint[j]) * kDeg;
    if (f.worst_joint < 0 || e > f.worst_joint_deg) f.worst_joint = int(j), f.worst_joint_deg = e;
  }
  f.worst_where_input_ok_deg = s.has_input ? s.worst_where_input_ok_rad * kDeg : nan;
  f.start_recovery_frames = s.has_input ? s.start_recovery_frames : nan;
  return f;
}

std::vector<JointSpec> model_joints(const BodyModel<kMaxSegments>& m) {
  std::vector<JointSpec> out;
  for (int i = 0; i < m.count; ++i) out.push_back(m.segments[i].joint);
  return out;
}

}  // namespace suitkf::evaluation

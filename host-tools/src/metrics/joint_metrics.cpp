#include "suitkf/metrics/joint_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace suitkf::metrics {
namespace {
constexpr double kDeg = 180.0 / 3.14159265358979323846;
}  // namespace

HingeAngles hinge_angles(const Quat<double>& q, const float axis[3]) {
  const Vec3<double> n(axis[0], axis[1], axis[2]);
  const Vec3<double> w = rotation_vector(q);
  const double along = w.dot(n);
  return HingeAngles{along * kDeg, (w - along * n).norm() * kDeg};
}

ConstraintFigures constraint_figures(const QuatSeq& local, const std::vector<JointSpec>& joints) {
  ConstraintFigures out;
  const int n = static_cast<int>(joints.size());
  if (n == 0) return out;
  const size_t frames = local.size() / size_t(n);
  double sum = 0;
  size_t hinge_samples = 0;
  for (size_t f = 0; f < frames; ++f) {
    for (int j = 0; j < n; ++j) {
      const JointSpec& spec = joints[j];
      const Quat<double>& q = local[f * n + j];
      if (spec.dof == 1) {
        const HingeAngles h = hinge_angles(q, spec.axes[0]);
        sum += h.forbidden_deg * h.forbidden_deg;
        ++hinge_samples;
      }
      const Vec3<double> w = rotation_vector(q);
      bool outside = false;
      for (int a = 0; a < spec.dof; ++a) {
        const double angle = w.dot(Vec3<double>(spec.axes[a][0], spec.axes[a][1], spec.axes[a][2]));
        if (angle < spec.min_angle_rad[a] - 1.0 / kDeg ||
            angle > spec.max_angle_rad[a] + 1.0 / kDeg)
          outside = true;
      }
      out.range_violations += outside ? 1 : 0;
      ++out.joint_frames;
    }
  }
  out.dof_violation_rms_deg = hinge_samples ? std::sqrt(sum / double(hinge_samples)) : 0.0;
  return out;
}

HingeFigures hinge_figures(const QuatSeq& local, const QuatSeq& truth,
                           const std::vector<JointSpec>& reference) {
  HingeFigures out;
  const int n = static_cast<int>(reference.size());
  if (n == 0) return out;
  const size_t frames = std::min(local.size(), truth.size()) / size_t(n);
  double allowed = 0, off = 0;
  size_t count = 0;
  for (size_t f = 0; f < frames; ++f) {
    for (int j = 0; j < n; ++j) {
      if (reference[j].dof != 1) continue;
      const HingeAngles h = hinge_angles(local[f * n + j], reference[j].axes[0]);
      const HingeAngles t = hinge_angles(truth[f * n + j], reference[j].axes[0]);
      allowed += (h.allowed_deg - t.allowed_deg) * (h.allowed_deg - t.allowed_deg);
      off += h.forbidden_deg * h.forbidden_deg;
      ++count;
    }
  }
  if (count == 0) return out;
  out.allowed_error_rms_deg = std::sqrt(allowed / double(count));
  out.off_axis_rms_deg = std::sqrt(off / double(count));
  return out;
}

double allowed_change_fraction(const QuatSeq& a, const QuatSeq& b,
                               const std::vector<JointSpec>& joints) {
  const int n = static_cast<int>(joints.size());
  if (n == 0) return 0;
  const size_t frames = a.size() / size_t(n);
  double sum = 0;
  size_t count = 0;
  for (size_t f = 0; f < frames; ++f) {
    for (int j = 0; j < n; ++j) {
      const JointSpec& spec = joints[j];
      if (spec.dof != 1) continue;
      const double range_deg = (spec.max_angle_rad[0] - spec.min_angle_rad[0]) * kDeg;
      const double change = hinge_angles(a[f * n + j], spec.axes[0]).allowed_deg -
                            hinge_angles(b[f * n + j], spec.axes[0]).allowed_deg;
      sum += (change / range_deg) * (change / range_deg);
      ++count;
    }
  }
  return count ? std::sqrt(sum / double(count)) : 0.0;
}

double largest_step_deg(const QuatSeq& local, int joint_count, int first, int last) {
  double worst = 0;
  const int frames = static_cast<int>(local.size()) / joint_count;
  for (int f = std::max(first, 1); f <= last && f < frames; ++f)
    for (int j = 0; j < joint_count; ++j)
      worst = std::max(worst, angle_between_rad(local[size_t(f - 1) * joint_count + j],
                                                local[size_t(f) * joint_count + j]) *
                                  kDeg);
  return worst;
}

}  // namespace suitkf::metrics

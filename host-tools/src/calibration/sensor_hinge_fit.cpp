#include "suitkf/calibration/sensor_hinge_fit.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "suitkf/calibration/block_jackknife.hpp"

namespace suitkf::calibration {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct AxisPair {
  Eigen::Vector3d parent, child;
  double r = 1;  // second singular value over the first
};

// The first singular pair of a mean rotation, signed so that `child` agrees with `reference`.
AxisPair first_singular_pair(const Eigen::Matrix3d& mean, const Eigen::Vector3d& reference) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(mean, Eigen::ComputeFullU | Eigen::ComputeFullV);
  AxisPair p{svd.matrixU().col(0), svd.matrixV().col(0), 1.0};
  const Eigen::Vector3d s = svd.singularValues();
  p.r = s[0] > 0 ? s[1] / s[0] : 1.0;
  if (p.child.dot(reference) < 0) {
    p.parent = -p.parent;
    p.child = -p.child;
  }
  return p;
}

SensorHingeFit refused(AxisFitOutcome outcome, std::string reason) {
  SensorHingeFit fit;
  fit.outcome = outcome;
  fit.reason = std::move(reason);
  return fit;
}

}  // namespace

double hinge_violation_rms_deg(const std::vector<Eigen::Quaterniond>& q_parent,
                               const std::vector<Eigen::Quaterniond>& q_child,
                               const Eigen::Vector3d& j_parent, const Eigen::Vector3d& j_child) {
  const size_t n = std::min(q_parent.size(), q_child.size());
  if (n == 0) return 0;
  double sum = 0;
  for (size_t t = 0; t < n; ++t) {
    const Eigen::Vector3d carried =
        q_parent[t].normalized().conjugate() * (q_child[t].normalized() * j_child);
    const double a = std::acos(std::clamp(carried.normalized().dot(j_parent), -1.0, 1.0));
    sum += a * a;
  }
  return std::sqrt(sum / double(n)) * kDeg;
}

SensorHingeFit fit_hinge_between_sensors(const std::vector<Eigen::Quaterniond>& q_parent,
                                         const std::vector<Eigen::Quaterniond>& q_child,
                                         const AxisFitSettings& settings) {
  const int n = static_cast<int>(std::min(q_parent.size(), q_child.size()));
  if (q_parent.size() != q_child.size())
    return refused(AxisFitOutcome::kTooFewFrames, "the two sensors have different frame counts");
  if (n < kMinFitFrames) {
    return refused(AxisFitOutcome::kTooFewFrames,
                   std::to_string(n) + " frames, at least " + std::to_string(kMinFitFrames));
  }
  BlockMeans rotations(n);
  for (int t = 0; t < n; ++t) {
    rotations.add(
        t, (q_parent[t].normalized().conjugate() * q_child[t].normalized()).toRotationMatrix());
  }
  const AxisPair best = first_singular_pair(rotations.mean(), Eigen::Vector3d::UnitX());
  SensorHingeFit fit;
  fit.axis_in_parent_sensor = best.parent;
  fit.axis_in_child_sensor = best.child;
  fit.excitation_deg =
      std::sqrt(std::max(0.0, -2.0 * std::log(std::clamp(best.r, 1e-12, 1.0)))) * kDeg;
  fit.violation_rms_deg = hinge_violation_rms_deg(q_parent, q_child, best.parent, best.child);

  LeaveOneOut parent, child;
  for (int b = 0; b < kJackknifeBlocks; ++b) {
    const AxisPair p = first_singular_pair(rotations.mean_without(b), best.child);
    parent[b] = p.parent;
    child[b] = p.child;
  }
  fit.uncertainty_deg = std::max(jackknife_error_deg(parent), jackknife_error_deg(child));

  char text[160];
  if (fit.excitation_deg < settings.min_excitation_deg) {
    std::snprintf(text, sizeof(text), "excitation %.1f deg, needs %.1f deg", fit.excitation_deg,
                  settings.min_excitation_deg);
    fit.outcome = AxisFitOutcome::kNotExcited;
    fit.reason = text;
    return fit;
  }
  if (!(fit.uncertainty_deg <= settings.max_uncertainty_deg)) {
    std::snprintf(text, sizeof(text), "uncertainty %.1f deg, at most %.1f deg", fit.uncertainty_deg,
                  settings.max_uncertainty_deg);
    fit.outcome = AxisFitOutcome::kUncertain;
    fit.reason = text;
    return fit;
  }
  fit.outcome = AxisFitOutcome::kFitted;
  return fit;
}

}  // namespace suitkf::calibration

#include "suitkf/calibration/axis_fit.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "suitkf/calibration/block_jackknife.hpp"

namespace suitkf::calibration {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  if (s < 1e-12) return 2.0 * q.vec();
  return q.vec() * (2.0 * std::atan2(s, q.w()) / s);
}

struct Eigen3 {
  Eigen::Vector3d values;   // descending
  Eigen::Matrix3d vectors;  // columns, in the order of `values`
};

Eigen3 eigen_descending(const Eigen::Matrix3d& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m);
  Eigen3 out;
  for (int i = 0; i < 3; ++i) {
    out.values[i] = solver.eigenvalues()[2 - i];
    out.vectors.col(i) = solver.eigenvectors().col(2 - i);
  }
  return out;
}

// The fitted direction of a second moment: a hinge's axis (largest eigenvalue) or a two-axis
// joint's normal (smallest), signed to agree with the table's.
Eigen::Vector3d fitted_direction(const Eigen3& e, int dof, const Eigen::Vector3d& table) {
  Eigen::Vector3d d = dof == 1 ? e.vectors.col(0) : e.vectors.col(2);
  return d.dot(table) < 0 ? Eigen::Vector3d(-d) : d;
}

Eigen::Vector3d axis_of(const JointSpec& spec, int a) {
  return Eigen::Vector3d(spec.axes[a][0], spec.axes[a][1], spec.axes[a][2]);
}

// The direction the fit estimates, as the table has it.
Eigen::Vector3d table_direction(const JointSpec& spec) {
  if (spec.dof == 1) return axis_of(spec, 0).normalized();
  return axis_of(spec, 0).cross(axis_of(spec, 1)).normalized();
}

AxisFit refused(const JointSpec& table, AxisFitOutcome outcome, std::string reason) {
  AxisFit fit;
  fit.outcome = outcome;
  fit.joint = table;
  fit.reason = std::move(reason);
  return fit;
}

std::string format_deg(const char* what, double value, const char* limit, double bound) {
  char text[160];
  std::snprintf(text, sizeof(text), "%s %.1f deg, %s %.1f deg", what, value, limit, bound);
  return text;
}

}  // namespace

const char* to_string(AxisFitOutcome outcome) {
  switch (outcome) {
    case AxisFitOutcome::kFitted:
      return "fitted";
    case AxisFitOutcome::kNotFitted:
      return "not fitted (ball or rigid joint)";
    case AxisFitOutcome::kTooFewFrames:
      return "too few frames";
    case AxisFitOutcome::kNotExcited:
      return "axis not excited by the motion";
    case AxisFitOutcome::kUncertain:
      return "axis uncertain";
  }
  return "?";
}

AxisFit fit_joint_axes(const std::vector<Eigen::Quaterniond>& q_parent_joint,
                       const JointSpec& table, const AxisFitSettings& settings) {
  if (table.dof != 1 && table.dof != 2) return refused(table, AxisFitOutcome::kNotFitted, "");
  const int n = static_cast<int>(q_parent_joint.size());
  if (n < kMinFitFrames) {
    return refused(table, AxisFitOutcome::kTooFewFrames,
                   std::to_string(n) + " frames, at least " + std::to_string(kMinFitFrames));
  }
  // Second moments per block, for the fit and for its jackknife.
  BlockMeans moments(n);
  for (int f = 0; f < n; ++f) {
    const Eigen::Vector3d w = rotation_vector(q_parent_joint[f]);
    moments.add(f, w * w.transpose());
  }
  const Eigen3 e = eigen_descending(moments.mean());
  const Eigen::Vector3d table_dir = table_direction(table);
  AxisFit fit;
  fit.joint = table;
  fit.direction = fitted_direction(e, table.dof, table_dir);
  const Eigen::Vector3d& l = e.values;
  const double excitation2 = table.dof == 1 ? l[0] - l[1] : l[1] - l[2];
  fit.excitation_deg = std::sqrt(std::max(0.0, excitation2)) * kDeg;
  fit.off_model_deg = std::sqrt(std::max(0.0, table.dof == 1 ? l[1] + l[2] : l[2])) * kDeg;
  fit.angle_to_table_deg = std::acos(std::clamp(fit.direction.dot(table_dir), -1.0, 1.0)) * kDeg;

  LeaveOneOut leave_out;
  for (int b = 0; b < kJackknifeBlocks; ++b)
    leave_out[b] =
        fitted_direction(eigen_descending(moments.mean_without(b)), table.dof, fit.direction);
  fit.uncertainty_deg = jackknife_error_deg(leave_out);

  if (fit.excitation_deg < settings.min_excitation_deg) {
    fit.outcome = AxisFitOutcome::kNotExcited;
    fit.reason = format_deg("excitation", fit.excitation_deg, "needs", settings.min_excitation_deg);
    return fit;
  }
  if (!(fit.uncertainty_deg <= settings.max_uncertainty_deg)) {
    fit.outcome = AxisFitOutcome::kUncertain;
    fit.reason =
        format_deg("uncertainty", fit.uncertainty_deg, "at most", settings.max_uncertainty_deg);
    return fit;
  }
  // The table's axes turned rigidly onto the fit: ranges keep their sense.
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(table_dir, fit.direction);
  for (int a = 0; a < table.dof; ++a) {
    const Eigen::Vector3d axis = (turn * axis_of(table, a)).normalized();
    for (int k = 0; k < 3; ++k) fit.joint.axes[a][k] = float(axis[k]);
  }
  fit.outcome = AxisFitOutcome::kFitted;
  return fit;
}

}  // namespace suitkf::calibration

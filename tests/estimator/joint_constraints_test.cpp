// The constraints as pseudo-measurements (joint_constraints.hpp): every analytic Jacobian against
// central finite differences of its error function, on both sides of each range limit and at the
// switch points of the a-vector; the rotation vector against its definition; and the effect of
// each constraint on a filter.
#include "suitkf/estimator/joint_constraints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "suitkf/estimator/fixed_point.hpp"
#include "suitkf/estimator/rotation_filter.hpp"
#include "suitkf/estimator/rotation_model.hpp"

namespace suitkf {
namespace {

constexpr double kStep = 1e-7;

Quat<double> axis_angle(const Vec3<double>& axis, double angle) {
  return rotation_increment<double>(axis.normalized() * angle);
}

double relative_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-12);
}

TEST(RotationVector, EqualsAxisTimesAngle) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  for (double angle : {0.0, 1e-9, 1e-4, 0.999e-3, 1.001e-3, 0.3, 1.5, 3.0}) {
    const Vec3<double> axis = Vec3<double>(g(rng), g(rng), g(rng)).normalized();
    const Vec3<double> w = rotation_vector_with_jacobian(axis_angle(axis, angle)).w;
    EXPECT_LT((w - axis * angle).norm(), 1e-12 + 1e-12 * angle) << angle;
    const Vec3<double> w_neg = rotation_vector_with_jacobian<double>(-axis_angle(axis, angle)).w;
    EXPECT_LT((w_neg - axis * angle).norm(), 1e-12 + 1e-12 * angle) << "sign of q, " << angle;
  }
}

TEST(RotationVector, JacobianMatchesFiniteDifferencesThroughTheSeriesSwitch) {
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  for (double angle : {0.0, 1e-5, 1e-3, 1.9e-3, 2.1e-3, 0.1, 1.0, 2.5}) {
    for (int trial = 0; trial < 4; ++trial) {
      const Vec3<double> axis = Vec3<double>(g(rng), g(rng), g(rng));
      // Off the unit sphere too: the filter's state is not renormalised between constraints.
      const Quat<double> q = axis_angle(axis, angle) * (1.0 + 0.01 * trial);
      const Mat34<double> analytic = rotation_vector_with_jacobian(q).dw_dq;
      Eigen::Matrix<double, 3, 4> numeric;
      for (int k = 0; k < 4; ++k) {
        Quat<double> hi = q, lo = q;
        hi[k] += kStep;
        lo[k] -= kStep;
        numeric.col(k) =
            (rotation_vector_with_jacobian(hi).w - rotation_vector_with_jacobian(lo).w) /
            (2 * kStep);
      }
      EXPECT_LT(relative_error(analytic, numeric), 1e-6) << "angle " << angle;
    }
  }
}

// Central differences of a row's error with respect to [q; Omega].
template <class ErrorFn>
Vec7<double> numeric_row(const Vec7<double>& s, ErrorFn error) {
  Vec7<double> d;
  for (int k = 0; k < 7; ++k) {
    Vec7<double> hi = s, lo = s;
    hi[k] += kStep;
    lo[k] -= kStep;
    d[k] = (error(hi) - error(lo)) / (2 * kStep);
  }
  return d;
}

TEST(JointConstraints, DofJacobianMatchesFiniteDifferences) {
  const Vec3<double> v = Vec3<double>(0.2, -0.7, 0.4).normalized();
  for (double weight : {0.1, 1.0, 2.0}) {
    for (double angle : {1e-4, 0.2, 1.2}) {
      const Quat<double> q = axis_angle(Vec3<double>(0.3, 0.5, 0.8), angle);
      Vec7<double> s;
      s << q, 0.1, 0.2, 0.3;
      auto error = [&](const Vec7<double>& x) {
        return dof_constraint<double>(x.head<4>(), v, weight).error;
      };
      const ConstraintRow<double> row = dof_constraint(q, v, weight);
      EXPECT_LT(relative_error(row.jacobian, numeric_row(s, error)), 1e-6);
    }
  }
}

TEST(JointConstraints, RangeIsZeroInsideAndJacobianMatchesOnBothSidesOfEachLimit) {
  const Vec3<double> n(0, 1, 0);
  const double lo = -0.2, hi = 1.5;
  for (double angle : {-0.6, lo - 1e-3, lo + 1e-3, 0.5, hi - 1e-3, hi + 1e-3, 2.0}) {
    const Quat<double> q = axis_angle(Vec3<double>(0.05, 1, 0.02), angle);
    const ConstraintRow<double> row = range_constraint(q, n, lo, hi, 1.0);
    const double along = rotation_vector_with_jacobian(q).w.dot(n);
    const bool inside = along >= lo && along <= hi;
    EXPECT_EQ(row.error == 0.0, inside) << angle;
    EXPECT_GE(row.error, 0.0);
    Vec7<double> s;
    s << q, 0, 0, 0;
    auto error = [&](const Vec7<double>& x) {
      return range_constraint<double>(x.head<4>(), n, lo, hi, 1.0).error;
    };
    const Vec7<double> numeric = numeric_row(s, error);
    if (inside) {
      EXPECT_EQ(row.jacobian.norm(), 0.0);  // a = 0 inside the range
      EXPECT_LT(numeric.norm(), 1e-9);
    } else {
      EXPECT_LT(relative_error(row.jacobian, numeric), 1e-6) << angle;
    }
  }
}

TEST(JointConstraints, TwoAxisDofJacobianMatchesFiniteDifferencesOutsideItsBand) {
  const Vec3<double> n1(1, 0, 0), n2(0, 1, 0), v(0, 0, 1);
  for (double off : {-0.3, -0.05, 0.05, 0.3}) {
    const Quat<double> q = rotation_increment<double>(Vec3<double>(0.4, -0.2, off));
    const ConstraintRow<double> row = two_axis_dof_constraint(q, n1, n2, v, 1.5);
    ASSERT_NE(row.error, 0.0) << off;  // |w.v| beyond |ab|/2 = 0.04
    Vec7<double> s;
    s << q, 0, 0, 0;
    auto error = [&](const Vec7<double>& x) {
      return two_axis_dof_constraint<double>(x.head<4>(), n1, n2, v, 1.5).error;
    };
    EXPECT_LT(relative_error(row.jacobian, numeric_row(s, error)), 1e-6) << off;
  }
  // A two-axis rotation's own off-plane term (0.04 here) is inside the band up to 3rd order.
  const Quat<double> inside = multiply(rotation_increment<double>(Vec3<double>(0.4, 0, 0)),
                                       rotation_increment<double>(Vec3<double>(0, -0.2, 0)));
  EXPECT_LT(std::abs(two_axis_dof_constraint(inside, n1, n2, v, 1.0).error), 1e-3);
}

TEST(JointConstraints, UnitNormJacobianMatchesFiniteDifferences) {
  const Quat<double> q(0.9, 0.2, -0.3, 0.1);
  Vec7<double> s;
  s << q, 0, 0, 0;
  auto error = [](const Vec7<double>& x) {
    return unit_norm_constraint<double>(x.head<4>()).error;
  };
  EXPECT_LT(relative_error(unit_norm_constraint(q).jacobian, numeric_row(s, error)), 1e-6);
}

TEST(JointConstraints, HingeForbiddenDirectionsArePerpendicularUnitVectors) {
  JointSpec hinge;
  hinge.dof = 1;
  const float axis[3] = {0.6f, 0.0f, 0.8f};
  for (int k = 0; k < 3; ++k) hinge.axes[0][k] = axis[k];
  const JointAxes<double> j = joint_axes<double>(hinge);
  ASSERT_EQ(j.forbidden_count, 2);
  const Vec3<double> n(0.6, 0.0, 0.8);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(j.forbidden[k].norm(), 1.0, 1e-6);
    EXPECT_NEAR(j.forbidden[k].dot(n), 0.0, 1e-6);
  }
  EXPECT_NEAR(j.forbidden[0].dot(j.forbidden[1]), 0.0, 1e-6);
}

// A hinge about y measured with a twist about x: the constraint removes the forbidden component
// and leaves the allowed one; the weight sets how much (paper fig. 5).
TEST(JointConstraints, ForbiddenComponentShrinksWithTheWeightWhileTheAllowedOneStays) {
  JointSpec hinge;
  hinge.dof = 1;
  hinge.axes[0][0] = 0;
  hinge.axes[0][1] = 1;
  hinge.axes[0][2] = 0;
  const JointAxes<double> axes = joint_axes<double>(hinge);
  const Quat<double> z =
      multiply(axis_angle(Vec3<double>(0, 1, 0), 0.8), axis_angle(Vec3<double>(1, 0, 0), 0.15));
  double previous_forbidden = 1e9;
  for (double weight : {0.1, 0.5, 1.0, 2.0}) {
    RotationFilter<double> f;
    f.reset(z, 0.1, 1.0);
    ConstraintWeights<double> c;
    c.weight = weight;
    c.uncertainty = 0.1;
    c.rate_uncertainty = 0.1;
    c.unit_norm_uncertainty = 1e-6;
    const RotationNoise<double> noise{1e-6, 1e-4, 0.1, 0};
    for (int k = 0; k < 60; ++k) {
      f.predict(noise, 1.0);
      f.update_quaternion(z, 0.1);
      apply_joint_constraints(f, axes, c);
      f.renormalise();
    }
    const Vec3<double> w = rotation_vector_with_jacobian(f.quaternion()).w;
    const double forbidden = std::hypot(w.x(), w.z());
    EXPECT_LT(forbidden, previous_forbidden) << "weight " << weight;
    EXPECT_NEAR(w.y(), 0.8, 0.02) << "weight " << weight;
    previous_forbidden = forbidden;
  }
  EXPECT_LT(previous_forbidden, 0.15 * 0.1);
}

// rotation_vector (no Jacobian, what the constraint stage checks ranges with) is the w of
// rotation_vector_with_jacobian, through the series switch and for either sign of q.
TEST(RotationVector, AloneEqualsTheWOfTheJacobianVersion) {
  std::mt19937 rng(4);
  std::normal_distribution<double> g;
  for (double angle : {0.0, 1e-5, 1e-3, 2.9e-2, 3.1e-2, 0.1, 0.5, 1.5, 3.0}) {
    for (double sign : {1.0, -1.0}) {
      const Vec3<double> axis(g(rng), g(rng), g(rng));
      const Quat<double> q = sign * axis_angle(axis, angle) * 1.01;
      EXPECT_EQ(rotation_vector(q), rotation_vector_with_jacobian(q).w) << angle;
      const Quat<float> qf = q.cast<float>();
      EXPECT_LT((rotation_vector(qf) - rotation_vector_with_jacobian(qf).w).norm(), 1e-6f);
      const Quat<Fixed32> qx = q.cast<Fixed32>();
      const Vec3<Fixed32> a = rotation_vector(qx), b = rotation_vector_with_jacobian(qx).w;
      for (int k = 0; k < 3; ++k) EXPECT_EQ(a[k].raw(), b[k].raw()) << angle;
    }
  }
}

// The definition apply_joint_constraints implements (METHOD.md 2.4, as it was written before the
// range checks went through one rotation vector): every enabled row evaluated with its row
// function at the state the previous one left, applied when active.
template <class S>
void reference_joint_constraints(RotationFilter<S>& f, const JointAxes<S>& j,
                                 const ConstraintWeights<S>& c) {
  if (c.dof && j.allowed_count == 2) {
    const ConstraintRow<S> row = two_axis_dof_constraint(f.quaternion(), j.allowed[0], j.allowed[1],
                                                         j.forbidden[0], c.weight);
    if (row.error != S(0)) f.constrain(row, c.uncertainty);
  } else if (c.dof) {
    for (int k = 0; k < j.forbidden_count; ++k)
      f.constrain(dof_constraint(f.quaternion(), j.forbidden[k], c.weight), c.uncertainty);
  }
  if (c.range && (j.allowed_count < 3 || c.ball_joint_ranges)) {
    for (int a = 0; a < j.allowed_count; ++a) {
      const ConstraintRow<S> row =
          range_constraint(f.quaternion(), j.allowed[a], j.min_angle[a], j.max_angle[a], c.weight);
      if (row.error > S(0)) f.constrain(row, c.uncertainty);
    }
  }
  if (c.unit_norm) f.constrain(unit_norm_constraint(f.quaternion()), c.unit_norm_uncertainty);
}

TEST(JointConstraints, ApplyEqualsEvaluatingEveryRowInTurn) {
  JointSpec hinge;
  hinge.dof = 1;
  hinge.axes[0][0] = 1, hinge.axes[0][1] = 0, hinge.axes[0][2] = 0;
  hinge.min_angle_rad[0] = 0.0f, hinge.max_angle_rad[0] = 2.4f;
  JointSpec two_axis;
  two_axis.dof = 2;
  two_axis.axes[0][0] = 1, two_axis.axes[0][1] = 0, two_axis.axes[0][2] = 0;
  two_axis.axes[1][0] = 0, two_axis.axes[1][1] = 0, two_axis.axes[1][2] = 1;
  two_axis.min_angle_rad[0] = -0.3f, two_axis.max_angle_rad[0] = 0.4f;
  two_axis.min_angle_rad[1] = -0.2f, two_axis.max_angle_rad[1] = 0.2f;
  JointSpec ball;
  ball.dof = 3;
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < 3; ++k) ball.axes[a][k] = a == k ? 1.0f : 0.0f;
    ball.min_angle_rad[a] = -0.15f;
    ball.max_angle_rad[a] = 0.3f;
  }
  std::mt19937 rng(6);
  std::normal_distribution<double> g;
  int active = 0, inactive = 0;
  for (const JointSpec& spec : {hinge, two_axis, ball}) {
    const JointAxes<double> axes = joint_axes<double>(spec);
    ConstraintWeights<double> c;
    c.ball_joint_ranges = true;
    c.rate = false;
    c.uncertainty = 1e-5;
    c.unit_norm_uncertainty = 1e-2;
    for (int trial = 0; trial < 200; ++trial) {
      const Vec3<double> w(0.3 * g(rng), 0.3 * g(rng), 0.3 * g(rng));
      RotationFilter<double> a, b;
      a.reset(rotation_increment<double>(w) * (1.0 + 0.01 * g(rng)), 1e-3, 1.0);
      const RotationNoise<double> noise{1e-7, 1e-2, 0, 0};
      a.predict(noise, 0.01);  // correlations between q and Omega
      b = a;
      const Vec3<double> w0 = rotation_vector(a.quaternion());
      bool outside = false;
      for (int k = 0; k < axes.allowed_count; ++k) {
        const double along = w0.dot(axes.allowed[k]);
        outside |= along > axes.max_angle[k] || along < axes.min_angle[k];
      }
      (outside ? active : inactive) += 1;
      apply_joint_constraints(a, axes, c);
      reference_joint_constraints(b, axes, c);
      EXPECT_LT((a.state() - b.state()).norm(), 1e-12) << "trial " << trial;
      EXPECT_LT((a.covariance() - b.covariance()).norm(), 1e-12 * b.covariance().norm());
    }
  }
  // Both cases were seen: a range active at the start, and every range satisfied.
  EXPECT_GT(active, 50);
  EXPECT_GT(inactive, 50);
}
}  // namespace
}  // namespace suitkf

// The rotation model and its analytic Jacobians (rotation_model.hpp) against their definitions:
// central finite differences in double, relative error below 1e-6, including near zero rate.
#include "suitkf/estimator/rotation_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "suitkf/estimator/fixed_point.hpp"

namespace suitkf {
namespace {

constexpr double kStep = 1e-6;

double relative_error(const Eigen::MatrixXd& analytic, const Eigen::MatrixXd& numeric) {
  return (analytic - numeric).norm() / std::max(numeric.norm(), 1e-12);
}

Eigen::MatrixXd numeric_increment_jacobian(const Vec3<double>& omega) {
  Eigen::MatrixXd j(4, 3);
  for (int k = 0; k < 3; ++k) {
    Vec3<double> hi = omega, lo = omega;
    hi[k] += kStep;
    lo[k] -= kStep;
    j.col(k) = (rotation_increment(hi) - rotation_increment(lo)) / (2 * kStep);
  }
  return j;
}

Eigen::MatrixXd numeric_transition_jacobian(const Quat<double>& q, const Vec3<double>& omega,
                                            double dt) {
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(7, 7);
  for (int k = 0; k < 7; ++k) {
    Vec7<double> s, hi, lo;
    s << q, omega;
    hi = s;
    lo = s;
    hi[k] += kStep;
    lo[k] -= kStep;
    Quat<double> qh, ql;
    rotation_transition<double>(hi.head<4>(), hi.tail<3>(), dt, &qh);
    rotation_transition<double>(lo.head<4>(), lo.tail<3>(), dt, &ql);
    j.block<4, 1>(0, k) = (qh - ql) / (2 * kStep);
    j.block<3, 1>(4, k) = (hi.tail<3>() - lo.tail<3>()) / (2 * kStep);
  }
  return j;
}

// Rates from zero through the series/closed-form switch (1e-3 rad per step in double) to the
// model's bound of 1 rad per step.
std::vector<Vec3<double>> test_rates() {
  std::vector<Vec3<double>> rates = {Vec3<double>::Zero()};
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (double magnitude : {1e-7, 1e-5, 1e-4, 9.9e-4, 1e-3, 1.01e-3, 0.01, 0.1, 0.5, 0.99}) {
    for (int i = 0; i < 5; ++i) {
      Vec3<double> d(g(rng), g(rng), g(rng));
      rates.push_back(d.normalized() * magnitude);
    }
  }
  return rates;
}

TEST(RotationModel, IncrementJacobianMatchesFiniteDifferences) {
  for (const Vec3<double>& omega : test_rates()) {
    const double e =
        relative_error(rotation_increment_jacobian(omega), numeric_increment_jacobian(omega));
    EXPECT_LT(e, 1e-6) << "|omega| = " << omega.norm();
  }
}

TEST(RotationModel, TransitionJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  // dt = 1: the paper's per-frame form; dt = 0.01: rad/s states of a 100 Hz suit.
  for (double dt : {1.0, 0.01}) {
    for (const Vec3<double>& step : test_rates()) {
      const Vec3<double> omega = step / dt;
      const Quat<double> q = Quat<double>(g(rng), g(rng), g(rng), g(rng)).normalized();
      const double e = relative_error(rotation_transition_jacobian(q, omega, dt),
                                      numeric_transition_jacobian(q, omega, dt));
      EXPECT_LT(e, 1e-6) << "|omega dt| = " << step.norm() << ", dt = " << dt;
    }
  }
}

TEST(RotationModel, SeriesAndClosedFormAgreeAtTheSwitch) {
  const Vec3<double> axis = Vec3<double>(1, 2, -0.5).normalized();
  const double t = math::series_below_rad<double>();
  const auto below = increment_coefficients<double>(axis * (t * (1 - 1e-9)));
  const auto above = increment_coefficients<double>(axis * (t * (1 + 1e-9)));
  EXPECT_NEAR(below.half_cos, above.half_cos, 1e-12);
  EXPECT_NEAR(below.s, above.s, 1e-12);
  EXPECT_NEAR(below.d, above.d, 1e-9);
}

TEST(RotationModel, IncrementIsUnitAndRotatesByTheRateNorm) {
  for (const Vec3<double>& omega : test_rates()) {
    const Quat<double> w = rotation_increment(omega);
    EXPECT_NEAR(w.norm(), 1.0, 1e-14);
    EXPECT_NEAR(angle_between_rad(w, quat_identity<double>()), omega.norm(), 1e-7);
  }
}

// The convention: Omega is the angular velocity in the segment (child) frame, so the world sees
// R(q) Omega. R(q)^T dR/dt must equal skew(Omega).
TEST(RotationModel, RateIsExpressedInTheSegmentFrame) {
  const Quat<double> q = Quat<double>(0.8, 0.3, -0.4, 0.33).normalized();
  const Vec3<double> omega(1e-4, -2e-4, 3e-4);
  Quat<double> q_next;
  rotation_transition(q, omega, 1.0, &q_next);
  const Mat3<double> body =
      rotation_matrix(q).transpose() * (rotation_matrix(q_next) - rotation_matrix(q));
  Mat3<double> skew;
  skew << 0, -omega.z(), omega.y(), omega.z(), 0, -omega.x(), -omega.y(), omega.x(), 0;
  EXPECT_LT((body - skew).norm(), 1e-7);
}

TEST(RotationModel, ConstantRateComposesAdditively) {
  const Quat<double> q0 = Quat<double>(0.5, 0.5, -0.5, 0.5);
  const Vec3<double> omega(0.02, -0.01, 0.03);
  Quat<double> q = q0;
  for (int i = 0; i < 50; ++i) rotation_transition(Quat<double>(q), omega, 1.0, &q);
  const Quat<double> expected = multiply(q0, rotation_increment<double>(omega * 50));
  EXPECT_LT(angle_between_rad(q, expected), 1e-12);
}

}  // namespace
}  // namespace suitkf

namespace suitkf {
namespace {

struct ClosedForm {
  double half_cos, s, d;
};
ClosedForm closed_form(double t) {
  return {std::cos(t / 2), std::sin(t / 2) / t,
          (t * std::cos(t / 2) / 2 - std::sin(t / 2)) / (t * t * t)};
}

// The series against the closed form where each build uses it: float below its switch (0.1 rad;
// double's, 1e-3, is inside it), fixed point (the wide series) up to the model's 1 rad per step.
TEST(RotationModel, TheSeriesMatchTheClosedFormWhereTheyAreUsed) {
  double narrow = 0, wide = 0;
  for (int i = 1; i <= 1000; ++i) {
    const double t = kMaxRotationPerStepRad * i / 1000.0;
    const ClosedForm c = closed_form(t);
    const IncrementCoefficients<double> w = increment_series<double, true>(t * t);
    wide = std::max(
        {wide, std::abs(w.half_cos - c.half_cos), std::abs(w.s - c.s), std::abs(w.d - c.d)});
    // From 0.02 rad: below it the closed form's own cancellation (d's) exceeds the truncation.
    if (t >= 0.02 && t <= math::series_below_rad<float>()) {
      const IncrementCoefficients<double> n = increment_series<double, false>(t * t);
      narrow = std::max({narrow, std::abs(n.half_cos - c.half_cos) / c.half_cos,
                         std::abs(n.s - c.s) / c.s, std::abs(n.d - c.d) / std::abs(c.d)});
    }
  }
  RecordProperty("wide_max_abs", std::to_string(wide * 1e9) + "e-9");
  EXPECT_LT(wide, 2e-8);     // a third of Q7.24's step
  EXPECT_LT(narrow, 1e-10);  // float's: far below its 6e-8 relative step
  // The closed form's d at 1 rad, against the old t^4 coefficient (1/53760) an error of 1.9e-5.
  const ClosedForm one = closed_form(1.0);
  const double d_at_one = increment_series<double, true>(1.0).d;
  EXPECT_NEAR(d_at_one, one.d, 2e-8);
}

// Fixed point's coefficients (the wide series, always) against the closed form in double up to
// 1 rad: within a few Q7.24 steps.
TEST(RotationModel, FixedPointCoefficientsFollowTheClosedFormUpToOneRadian) {
  double worst = 0;
  for (int i = 1; i <= 100; ++i) {
    const double t = kMaxRotationPerStepRad * i / 100.0;
    const Vec3<Fixed32> omega(Fixed32(t * 0.6), Fixed32(t * 0.8), Fixed32(0.0));
    const IncrementCoefficients<Fixed32> k = increment_coefficients(omega);
    const double tt = std::sqrt(math::to_double(omega.squaredNorm()));
    const ClosedForm c = closed_form(tt);
    worst = std::max({worst, std::abs(math::to_double(k.half_cos) - c.half_cos),
                      std::abs(math::to_double(k.s) - c.s), std::abs(math::to_double(k.d) - c.d)});
  }
  RecordProperty("worst_abs", std::to_string(worst * 1e6) + "e-6");
  EXPECT_LT(worst, 1e-6);  // about 17 steps of 6e-8
}

}  // namespace
}  // namespace suitkf

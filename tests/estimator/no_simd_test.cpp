// The rotation filter as a core without SIMD builds it (the Cortex-M4F, the M3): this file is
// compiled with EIGEN_DONT_VECTORIZE (tests/estimator/CMakeLists.txt), so float and double take
// the paths of those builds: 7 lanes, the covariance held as its upper triangle, the predict entry
// by entry and the unrolled updates. Each is checked against its textbook definition, in double:
// P(-) = F P F^T + Q with the dense F_R, the batch Kalman update K = P H^T (H P H^T + R)^-1, and
// the scalar pseudo-measurement update with a general row.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "suitkf/estimator/joint_constraints.hpp"
#include "suitkf/estimator/rotation_filter.hpp"
#include "suitkf/estimator/rotation_model.hpp"

namespace suitkf {
namespace {

static_assert(!kEigenVectorizes, "this test must be built with EIGEN_DONT_VECTORIZE");
static_assert(RotationFilter<double>::kLanes == 7 && RotationFilter<double>::kUpperStorage);
static_assert(RotationFilter<float>::kLanes == 7 && RotationFilter<float>::kUpperStorage);

using Mat7d = Eigen::Matrix<double, 7, 7>;
using Vec7d = Eigen::Matrix<double, 7, 1>;

const RotationNoise<double> kNoise{1e-7, 1e-2, 1e-3, 1e-2};
constexpr double kDt = 0.01;

// A filter with a correlated covariance and a moving state: a few predicts and updates from a
// random start.
RotationFilter<double> random_filter(std::mt19937& rng) {
  std::normal_distribution<double> g;
  RotationFilter<double> f;
  const Quat<double> q0 = rotation_increment<double>(Vec3<double>(g(rng), g(rng), g(rng)));
  f.reset(q0, 1e-2, 1.0);
  for (int k = 0; k < 5; ++k) {
    f.predict(kNoise, kDt);
    const Quat<double> z = multiply(
        f.quaternion(), rotation_increment<double>(Vec3<double>(0.02 * g(rng), 0.02 * g(rng), 0)));
    f.update_quaternion_and_rate(z, 1e-3, Vec3<double>(g(rng), g(rng), g(rng)), 1e-2);
  }
  return f;
}

TEST(RotationFilterWithoutSimd, PredictEqualsTheDenseTripleProduct) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 50; ++trial) {
    RotationFilter<double> f = random_filter(rng);
    const Vec7d x = f.state();
    const Mat7d p = f.covariance();
    const Mat7d fr = rotation_transition_jacobian<double>(x.head<4>(), x.tail<3>(), kDt);
    Mat7d expected = fr * p * fr.transpose();
    for (int i = 0; i < 4; ++i) expected(i, i) += kNoise.process_quat;
    for (int i = 4; i < 7; ++i) expected(i, i) += kNoise.process_rate;
    Quat<double> q_next;
    rotation_transition<double>(x.head<4>(), x.tail<3>(), kDt, &q_next);
    f.predict(kNoise, kDt);
    EXPECT_LT((f.covariance() - expected).norm(), 1e-12 * expected.norm()) << "trial " << trial;
    EXPECT_LT((f.quaternion() - q_next).norm(), 1e-15);
    EXPECT_EQ(f.covariance(), f.covariance().transpose());
  }
}

TEST(RotationFilterWithoutSimd, QuaternionAndRateUpdateEqualsTheBatchUpdate) {
  std::mt19937 rng(22);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    RotationFilter<double> f = random_filter(rng);
    f.predict(kNoise, kDt);
    const Vec7d x = f.state();
    const Mat7d p = f.covariance();
    Vec7d z;
    z.head<4>() =
        normalized<double>(x.head<4>() + 0.01 * Quat<double>(g(rng), g(rng), g(rng), g(rng)));
    z.tail<3>() = x.tail<3>() + Vec3<double>(g(rng), g(rng), g(rng));
    const double r = 1e-3, r_rate = 1e-2;
    // H = I7, R = diag(r I4, r_rate I3).
    Mat7d rr = Mat7d::Zero();
    rr.diagonal() << r, r, r, r, r_rate, r_rate, r_rate;
    const Mat7d k = p * (p + rr).inverse();
    Vec7d x_batch = x + k * (z - x);
    const Mat7d p_batch = (Mat7d::Identity() - k) * p;
    x_batch.head<4>() = normalized<double>(x_batch.head<4>());
    f.update_quaternion_and_rate(z.head<4>(), r, z.tail<3>(), r_rate);
    EXPECT_LT((f.state() - x_batch).norm(), 1e-10) << "trial " << trial;
    EXPECT_LT((f.covariance() - p_batch).norm(), 1e-10 * p.norm()) << "trial " << trial;
    EXPECT_EQ(f.covariance(), f.covariance().transpose());
  }
}

// The scalar pseudo-measurement update: k = P h^T / s, s = h P h^T + r, x += k (0 - E),
// P -= k h P (the Joseph form equals it for this gain), for a quaternion-only row (the
// upper-storage head-row path) and a row with a rate part (the general path, which mirrors first).
TEST(RotationFilterWithoutSimd, ConstraintRowsEqualTheScalarUpdateDefinition) {
  std::mt19937 rng(23);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    for (bool with_rate : {false, true}) {
      RotationFilter<double> f = random_filter(rng);
      const Vec7d x = f.state();
      const Mat7d p = f.covariance();
      ConstraintRow<double> row;
      row.error = 0.05 * g(rng);
      row.jacobian = Vec7d::NullaryExpr([&](Eigen::Index) { return g(rng); });
      if (!with_rate) row.jacobian.tail<3>().setZero();
      const double r = 1e-5;
      const Vec7d h = row.jacobian;
      const double s = h.dot(p * h) + r;
      const Vec7d k = p * h / s;
      const Vec7d x_expected = x - k * row.error;
      const Mat7d p_expected = p - k * (h.transpose() * p);
      f.constrain(row, r);
      EXPECT_LT((f.state() - x_expected).norm(), 1e-12) << "trial " << trial;
      EXPECT_LT((f.covariance() - p_expected).norm(), 1e-10 * p.norm()) << "trial " << trial;
      EXPECT_EQ(f.covariance(), f.covariance().transpose());
    }
  }
}

TEST(RotationFilterWithoutSimd, CovarianceStaysSymmetricPositiveDefiniteWithConstraints) {
  std::mt19937 rng(24);
  std::normal_distribution<double> g(0, 0.2);
  JointSpec hinge;
  hinge.dof = 1;
  hinge.axes[0][0] = 0, hinge.axes[0][1] = 1, hinge.axes[0][2] = 0;
  hinge.min_angle_rad[0] = 0.0f, hinge.max_angle_rad[0] = 2.0f;
  const JointAxes<double> axes = joint_axes<double>(hinge);
  ConstraintWeights<double> c;
  c.uncertainty = 1e-5;
  c.unit_norm_uncertainty = 1e-2;
  c.rate = true;
  c.rate_uncertainty = 1e-2;
  RotationFilter<double> f;
  f.reset(quat_identity<double>(), 1.0, 1.0);
  for (int k = 0; k < 3000; ++k) {
    f.predict(kNoise, kDt);
    f.update_quaternion_and_rate(rotation_increment<double>(Vec3<double>(g(rng), g(rng), g(rng))),
                                 1e-3, Vec3<double>(g(rng), g(rng), g(rng)), 1e-2);
    apply_joint_constraints(f, axes, c);
    f.renormalise();
    const Mat7d p = f.covariance();
    ASSERT_EQ(p, p.transpose()) << "step " << k;
    ASSERT_EQ(Eigen::LLT<Mat7d>(p).info(), Eigen::Success) << "step " << k;
  }
}

// Float takes the same paths: it stays within rounding of double over a long run.
TEST(RotationFilterWithoutSimd, FloatFollowsDouble) {
  std::mt19937 rng(25);
  std::normal_distribution<double> g(0, 0.05);
  RotationFilter<double> d;
  RotationFilter<float> f;
  const Quat<double> q0 = rotation_increment<double>(Vec3<double>(0.3, -0.2, 0.5));
  d.reset(q0, 1e-2, 1.0);
  f.reset(q0.cast<float>(), 1e-2f, 1.0f);
  const RotationNoise<float> noise_f{1e-7f, 1e-2f, 1e-3f, 1e-2f};
  Quat<double> truth = q0;
  const Vec3<double> omega(0.8, -0.4, 0.3);
  double max_angle = 0;
  for (int k = 0; k < 2000; ++k) {
    truth = multiply(truth, rotation_increment<double>(omega * kDt));
    const Quat<double> z = normalized<double>(truth + Quat<double>(g(rng), g(rng), g(rng), g(rng)));
    const Vec3<double> zr = omega + Vec3<double>(g(rng), g(rng), g(rng));
    d.predict(kNoise, kDt);
    f.predict(noise_f, float(kDt));
    d.update_quaternion_and_rate(z, 5e-3, zr, 1e-2);
    f.update_quaternion_and_rate(z.cast<float>(), 5e-3f, zr.cast<float>(), 1e-2f);
    max_angle = std::max(max_angle, angle_between_rad(d.quaternion(), f.quaternion()));
  }
  EXPECT_LT(max_angle, 1e-5);
}

}  // namespace
}  // namespace suitkf

// Sequential scalar updates (scalar_update.hpp) against the batch Kalman update of the textbook
// definition, K = P H^T (H P H^T + R)^-1, and the Joseph form's guarantees.
#include "suitkf/estimator/scalar_update.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <limits>
#include <random>

namespace suitkf {
namespace {

using Mat7d = Eigen::Matrix<double, 7, 7>;
using Vec7d = Eigen::Matrix<double, 7, 1>;

Mat7d random_spd(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Mat7d a;
  for (int i = 0; i < 49; ++i) a.data()[i] = g(rng);
  const Mat7d p = a * a.transpose() + 0.1 * Mat7d::Identity();
  return (p + p.transpose()) / 2;  // exactly symmetric: a product kernel need not be
}

TEST(ScalarUpdate, SequentialEqualsBatchUpdateWithDiagonalR) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20; ++trial) {
    Mat7d p = random_spd(rng);
    Vec7d x = Vec7d::NullaryExpr([&](Eigen::Index) { return g(rng); });
    Eigen::Vector4d z(g(rng), g(rng), g(rng), g(rng));
    const double r = 0.05 + 0.1 * trial;

    Eigen::Matrix<double, 4, 7> h = Eigen::Matrix<double, 4, 7>::Zero();
    h.leftCols<4>().setIdentity();
    const Eigen::Matrix4d s = h * p * h.transpose() + r * Eigen::Matrix4d::Identity();
    const Eigen::Matrix<double, 7, 4> k = p * h.transpose() * s.inverse();
    const Vec7d x_batch = x + k * (z - h * x);
    const Mat7d p_batch = (Mat7d::Identity() - k * h) * p;

    for (int i = 0; i < 4; ++i) scalar_update(x, p, i, z[i], r);
    EXPECT_LT((x - x_batch).norm(), 1e-10);
    EXPECT_LT((p - p_batch).norm(), 1e-10);
  }
}

TEST(ScalarUpdate, JosephFormKeepsCovarianceSymmetricPositiveDefinite) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  Mat7d p = random_spd(rng);
  Vec7d x = Vec7d::Zero();
  for (int step = 0; step < 1000; ++step) {
    scalar_update(x, p, step % 7, g(rng), 1e-3);
    p += 1e-6 * Mat7d::Identity();
    ASSERT_EQ(p, p.transpose());
    ASSERT_EQ(Eigen::LLT<Mat7d>(p).info(), Eigen::Success) << "step " << step;
  }
}

TEST(ScalarUpdate, ZeroVarianceTakesTheMeasurementExactly) {
  std::mt19937 rng(9);
  Mat7d p = random_spd(rng);
  Vec7d x = Vec7d::Constant(0.3);
  scalar_update(x, p, 2, 0.75, 0.0);
  EXPECT_DOUBLE_EQ(x[2], 0.75);
  EXPECT_NEAR(p(2, 2), 0.0, 1e-12);
}

// The upper-triangle rank-2 update (builds without SIMD) against the whole-column one (SIMD
// builds): equal to rounding, and exactly symmetric. Float, padded to 8 lanes with 7 used and
// unpadded.
template <int N>
void expect_upper_equals_columns(int used) {
  std::mt19937 rng(11);
  std::normal_distribution<float> g;
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Matrix<float, N, N> a = Eigen::Matrix<float, N, N>::Zero();
    for (int j = 0; j < used; ++j)
      for (int i = 0; i < used; ++i) a(i, j) = g(rng);
    Eigen::Matrix<float, N, N> p = a * a.transpose();
    p = ((p + p.transpose()) / 2).eval();
    Eigen::Matrix<float, N, 1> k = Eigen::Matrix<float, N, 1>::Zero(), u = k;
    for (int i = 0; i < used; ++i) k[i] = 0.1f * g(rng), u[i] = g(rng);
    Eigen::Matrix<float, N, N> by_columns = p, upper = p;
    joseph_rank2_update_columns(by_columns, k, u, used);
    joseph_rank2_update_upper(upper, k, u, used);
    ASSERT_EQ(upper, upper.transpose()) << "trial " << trial;
    const Eigen::Matrix<float, N, N> exact =
        (p.template cast<double>() -
         k.template cast<double>() * u.template cast<double>().transpose() -
         u.template cast<double>() * k.template cast<double>().transpose())
            .template cast<float>();
    const float scale = p.norm() + (k * u.transpose()).norm();
    EXPECT_LT((upper - by_columns).norm(), 1e-6f * scale) << "trial " << trial;
    EXPECT_LT((upper - exact).norm(), 1e-6f * scale) << "trial " << trial;
    for (int j = used; j < N; ++j)  // padding untouched
      for (int i = 0; i < N; ++i) EXPECT_EQ(upper(i, j), p(i, j));
  }
}

TEST(ScalarUpdate, UpperTriangleUpdateEqualsWholeColumnsAndIsExactlySymmetric) {
  expect_upper_equals_columns<8>(7);
  expect_upper_equals_columns<7>(7);
  expect_upper_equals_columns<7>(5);
}

// A row that is zero beyond its quaternion part takes the head-row update: the same state and
// covariance as the general row update with the zero-padded row.
TEST(ScalarUpdate, HeadRowUpdateEqualsTheZeroPaddedRow) {
  std::mt19937 rng(13);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20; ++trial) {
    Mat7d p_row = random_spd(rng), p_head = p_row;
    Vec7d x_row = Vec7d::NullaryExpr([&](Eigen::Index) { return g(rng); }), x_head = x_row;
    const Eigen::Vector4d h4(g(rng), g(rng), g(rng), g(rng));
    Vec7d h = Vec7d::Zero();
    h.head<4>() = h4;
    const double innovation = g(rng), r = 0.01 * (trial + 1);
    scalar_update_row(x_row, p_row, h, innovation, r);
    scalar_update_head_row(x_head, p_head, h4, innovation, r);
    EXPECT_LT((x_head - x_row).norm(), 1e-12 * (1 + x_row.norm()));
    EXPECT_LT((p_head - p_row).norm(), 1e-12 * p_row.norm());
    EXPECT_EQ(p_head, p_head.transpose());
  }
}

// The updates on a covariance held as its upper triangle: the same upper triangle as the updates
// on the full matrix, and the lower triangle never read (NaN there stays out of the result) nor
// written.
template <class S>
void expect_upper_storage_equals_full(double tolerance) {
  using M = Eigen::Matrix<S, 7, 7>;
  using V = Eigen::Matrix<S, 7, 1>;
  std::mt19937 rng(17);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20; ++trial) {
    M full = (0.1 * random_spd(rng)).template cast<S>();
    V x_full = V::Zero();
    for (int i = 0; i < 7; ++i) x_full[i] = S(0.1 * g(rng));
    M upper = full;
    const S poison =
        std::numeric_limits<S>::has_quiet_NaN ? std::numeric_limits<S>::quiet_NaN() : S(123.0);
    for (int j = 0; j < 7; ++j)
      for (int i = j + 1; i < 7; ++i) upper(i, j) = poison;
    V x_upper = x_full;
    for (int step = 0; step < 7; ++step) {
      const S z = S(0.1 * g(rng)), r = S(0.01);
      scalar_update(x_full, full, step, z, r);
      scalar_update_upper(x_upper, upper, step, z, r);
      const Eigen::Matrix<S, 4, 1> h(S(0.5 * g(rng)), S(0.5 * g(rng)), S(0.5 * g(rng)),
                                     S(0.5 * g(rng)));
      const S innovation = S(0.01 * g(rng));
      scalar_update_head_row(x_full, full, h, innovation, r);
      scalar_update_head_row_upper(x_upper, upper, h, innovation, r);
    }
    const M sym = upper_to_symmetric(upper);
    for (int j = 0; j < 7; ++j) {
      for (int i = 0; i < 7; ++i) {
        EXPECT_NEAR(double(sym(i, j)), double(full(i, j)), tolerance) << i << "," << j;
        if (i > j && std::numeric_limits<S>::has_quiet_NaN) EXPECT_TRUE(upper(i, j) != upper(i, j));
      }
      EXPECT_NEAR(double(x_upper[j]), double(x_full[j]), tolerance);
    }
    EXPECT_EQ(sym, sym.transpose());
  }
}

TEST(ScalarUpdate, UpperStorageUpdatesEqualTheFullOnes) {
  expect_upper_storage_equals_full<double>(1e-14);
  expect_upper_storage_equals_full<float>(1e-6);
}

// Fixed point has no SIMD: its full-matrix updates compute the upper triangle and mirror it, so
// the upper-storage ones give the same bits.
TEST(ScalarUpdate, UpperStorageUpdatesEqualTheFullOnesToTheBitInFixedPoint) {
  using M = Eigen::Matrix<Fixed32, 7, 7>;
  using V = Eigen::Matrix<Fixed32, 7, 1>;
  std::mt19937 rng(19);
  std::normal_distribution<double> g;
  M full = (0.01 * random_spd(rng)).cast<Fixed32>();
  for (int j = 0; j < 7; ++j)
    for (int i = j + 1; i < 7; ++i) full(i, j) = full(j, i);
  M upper = full;
  V x_full = V::Zero(), x_upper = V::Zero();
  for (int step = 0; step < 70; ++step) {
    const Fixed32 z(0.1 * g(rng)), r(0.001);
    scalar_update(x_full, full, step % 7, z, r);
    scalar_update_upper(x_upper, upper, step % 7, z, r);
    const Eigen::Matrix<Fixed32, 4, 1> h(Fixed32(0.5 * g(rng)), Fixed32(0.5 * g(rng)),
                                         Fixed32(0.5 * g(rng)), Fixed32(0.5 * g(rng)));
    const Fixed32 innovation(0.01 * g(rng));
    scalar_update_head_row(x_full, full, h, innovation, r);
    scalar_update_head_row_upper(x_upper, upper, h, innovation, r);
    full += M::Identity() * Fixed32(1e-5);
    upper += M::Identity() * Fixed32(1e-5);
  }
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(x_upper[j].raw(), x_full[j].raw());
    for (int i = 0; i <= j; ++i) EXPECT_EQ(upper(i, j).raw(), full(i, j).raw()) << i << "," << j;
  }
  EXPECT_TRUE(full == full.transpose());
}
// Q7.24 holds at most 128, so 1/s saturates for s < 1/128: the gain must be p / s, not p (1/s).
// A quaternion variance of 1e-4 with a constraint's 1e-5 (s = 1.1e-4) and the measurement of the
// default 0.005: the fixed-point update equals the double one.
TEST(ScalarUpdate, FixedPointGainHoldsForInnovationVariancesBelowOneOver128) {
  for (const double r : {1e-5, 0.005}) {
    Mat7d pd = Mat7d::Identity() * 1e-4;
    pd(0, 1) = pd(1, 0) = 5e-5;
    pd(0, 4) = pd(4, 0) = 2e-4;
    pd.block<3, 3>(4, 4) = Eigen::Matrix3d::Identity() * 0.01;
    Vec7d xd = Vec7d::Zero();
    xd[0] = 0.9;
    Eigen::Matrix<Fixed32, 7, 7> px = pd.cast<Fixed32>();
    Eigen::Matrix<Fixed32, 7, 1> xx = xd.cast<Fixed32>();
    Eigen::Matrix<Fixed32, 7, 7> px_upper = px;
    Eigen::Matrix<Fixed32, 7, 1> xx_upper = xx;
    scalar_update(xd, pd, 0, 0.95, r);
    scalar_update(xx, px, 0, Fixed32(0.95), Fixed32(r));
    scalar_update_upper(xx_upper, px_upper, 0, Fixed32(0.95), Fixed32(r));
    for (int i = 0; i < 7; ++i) {
      EXPECT_NEAR(double(xx[i]), xd[i], 1e-4) << "r " << r << ", state " << i;
      EXPECT_NEAR(double(xx_upper[i]), xd[i], 1e-4) << "r " << r << ", state " << i;
      for (int j = i; j < 7; ++j) {
        EXPECT_NEAR(double(px(i, j)), pd(i, j), 2e-6) << "r " << r << ", " << i << "," << j;
        EXPECT_NEAR(double(px_upper(i, j)), pd(i, j), 2e-6) << "r " << r << ", " << i << "," << j;
      }
    }
    // And through a constraint row (the general path).
    Vec7d h = Vec7d::Zero();
    h.head<4>() << 0.3, -0.5, 0.2, 0.1;
    scalar_update_row(xd, pd, h, 0.01, r);
    scalar_update_row(xx, px, h.cast<Fixed32>().eval(), Fixed32(0.01), Fixed32(r));
    for (int i = 0; i < 7; ++i) EXPECT_NEAR(double(xx[i]), xd[i], 1e-4) << "row, state " << i;
  }
}
}  // namespace
}  // namespace suitkf

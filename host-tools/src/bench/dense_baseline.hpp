// A plain dense implementation of the per-segment rotation filter of rotation_filter.hpp, run by
// the same hierarchical driver (suitkf::SkeletonFilter with this per-segment filter), for the
// estimator benchmark and its tests.
//
// Same model and numbers, textbook arithmetic: the full 7x7 product F P F^T + Q with F_R from
// rotation_model.hpp, the quaternion measurement H = [I4 0] as one batch update with the 4x4
// innovation covariance S = H P H^T + R inverted explicitly (S.inverse()), K = P H^T S^-1,
// x += K (z - H x), P = (I - K H) P, the sign of z nearest the prediction, renormalisation; the
// gyro as a batch update with H = [0 I3] (then renormalised, as RotationFilter::update_rate). With
// a diagonal R the batch and the sequential scalar updates are the same estimator, so the outputs
// agree up to rounding (tests/host-tools/baselines_test.cpp checks 1e-9 deg in double on real
// data).
#pragma once

#include <Eigen/Core>

#include "suitkf/estimator/skeleton_filter.hpp"

namespace suitkf::bench {

template <class S>
class DenseRotationFilter {
 public:
  using Vec7 = Eigen::Matrix<S, 7, 1>;
  using Mat7 = Eigen::Matrix<S, 7, 7>;

  void reset(const Quat<S>& q, S initial_quat_variance, S initial_rate_variance);
  void predict(const RotationNoise<S>& noise, S dt);
  void update_quaternion(const Quat<S>& z, S r);
  void update_rate(const Vec3<S>& z, S r);
  void update_step_rate(const Vec3<S>& z, S r) { update_rate_components(z, r); }
  void update_quaternion_and_rate(const Quat<S>& z, S r, const Vec3<S>& z_rate, S r_rate) {
    update_quaternion_components(z, r);
    update_rate_components(z_rate, r_rate);
    x_.template head<4>() = normalized(quaternion());
  }

  // A constraint pseudo-measurement, the textbook way: K = P h^T / (h P h^T + r), P = (I - K h) P.
  template <class Row>
  void constrain(const Row& row, S variance) {
    const Vec7 h = row.jacobian;
    const Vec7 pht = P_ * h;
    const Vec7 k = pht / (h.dot(pht) + variance);
    x_ -= k * row.error;
    P_ = (Mat7::Identity() - k * h.transpose()) * P_;
  }
  void renormalise() { x_.template head<4>() = normalized(quaternion()); }

  Quat<S> quaternion() const { return x_.template head<4>(); }
  S quaternion_variance() const { return (P_(0, 0) + P_(1, 1) + P_(2, 2) + P_(3, 3)) * S(0.25f); }
  Vec3<S> rate() const { return x_.template tail<3>(); }
  const Mat7& covariance() const { return P_; }

 private:
  void update_quaternion_components(const Quat<S>& z, S r);
  void update_rate_components(const Vec3<S>& z, S r);

  Vec7 x_ = Vec7::Zero();
  Mat7 P_ = Mat7::Identity();
};

// The same hierarchical driver as the estimator's, with the dense per-segment filter.
template <class S, int N>
using DenseSkeletonFilter = SkeletonFilter<S, N, DenseRotationFilter<S>>;

extern template class DenseRotationFilter<float>;
extern template class DenseRotationFilter<double>;

}  // namespace suitkf::bench

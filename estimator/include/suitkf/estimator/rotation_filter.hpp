// The per-segment rotation filter (METHOD.md 2.2-2.3): 7 states [q_parent_segment; Omega], the
// constant angular velocity model of rotation_model.hpp, the segment's quaternion as measurement
// (H_R = [I4 0]) and optionally its gyro (H = [0 I3]).
#pragma once

#include <Eigen/Core>

#include "suitkf/estimator/rotation_model.hpp"
#include "suitkf/estimator/scalar_update.hpp"

namespace suitkf {

// Per-segment noise. The state's Omega is in rad/s; variances are added per filter step.
template <class S>
struct RotationNoise {
  S process_quat;      // variance added to each quaternion component per step
  S process_rate;      // variance added to each Omega component per step, (rad/s)^2
  S measurement_quat;  // the paper's measurement uncertainty (kept per segment by its users)
  S measurement_rate;  // gyro variance, (rad/s)^2
};

// The filter stores its 7 states in kLanes lanes: 8 for floating point with SIMD, so that every
// column of the covariance is a whole number of SIMD packets (the pad state is identically zero:
// no process noise, no measurement, no correlation), and exactly 7 otherwise (fixed point, and
// float on a core without SIMD, where a pad lane would only cost).
template <class S>
class RotationFilter {
 public:
  static constexpr int kLanes = kWholeColumnUpdates<S> ? 8 : 7;
  // Without SIMD the covariance is held as its upper triangle (scalar_update_upper): the entries
  // below the diagonal are stale, covariance() returns the symmetric matrix.
  static constexpr bool kUpperStorage = !kWholeColumnUpdates<S>;
  using State = Eigen::Matrix<S, kLanes, 1>;
  using Covariance = Eigen::Matrix<S, kLanes, kLanes>;

  // Starts at q with zero angular velocity and the given initial variances.
  void reset(const Quat<S>& q, S initial_quat_variance, S initial_rate_variance) {
    x_.setZero();
    x_.template head<4>() = q;
    P_.setZero();
    for (int i = 0; i < 4; ++i) P_(i, i) = initial_quat_variance;
    for (int i = 4; i < 7; ++i) P_(i, i) = initial_rate_variance;
  }

  // One step of dt seconds. P(-) = F P F^T + Q, with F_R = [[A, B], [0, I]] (A = R(w),
  // B = L(q) dw/dOmega dt) expanded by blocks: about half the multiplications of the dense 7x7
  // triple product. The rate is first clamped to kMaxRotationPerStepRad per step.
  void predict(const RotationNoise<S>& noise, S dt) {
    clamp_rate(dt);
    const Quat<S> q = quaternion();
    if constexpr (kWholeColumnUpdates<S> || kIsFixedPoint<S>) {
      // Fixed point too: the entry-by-entry form unrolled would cost tens of kilobytes of flash
      // in fixed-point products. Its upper-triangle covariance is mirrored first.
      if constexpr (kUpperStorage) P_ = upper_to_symmetric(P_);
      const RotationStep<S> step = rotation_step(q, rate(), dt);
      predict_covariance_by_blocks(step.a, step.b, noise);
      x_.template head<4>() = multiply(q, step.w);
    } else {
      Quat<S> w;
      Mat43<S> b;
      rotation_increment_and_b(q, rate(), dt, &w, &b);
      predict_covariance_by_entries(w, b, noise);
      x_.template head<4>() = multiply(q, w);
    }
  }

  // Quaternion measurement z (unit; q_parent_segment) with per-component variance r. The sign of z
  // nearest the prediction is used. The state quaternion is renormalised afterwards.
  void update_quaternion(const Quat<S>& z, S r) {
    update_quaternion_components(z, r);
    renormalise();
  }

  // Angular-velocity measurement (rad/s, segment frame, relative to the parent). The quaternion
  // moves too (through its correlation with the rate), so it is renormalised.
  void update_rate(const Vec3<S>& z, S r) {
    update_rate_components(z, r);
    renormalise();
  }

  // The same for the rate of the step to come (FilterSettings::gyro_interval_mean), before its
  // predict: not renormalised, the step's quaternion update does that.
  void update_step_rate(const Vec3<S>& z, S r) { update_rate_components(z, r); }

  // Both measurements of one sample, renormalising once.
  void update_quaternion_and_rate(const Quat<S>& z, S r, const Vec3<S>& z_rate, S r_rate) {
    update_quaternion_components(z, r);
    update_rate_components(z_rate, r_rate);
    renormalise();
  }

  // A constraint as a pseudo-measurement with target 0 (joint_constraints.hpp): the row's error
  // and Jacobian, linearised at the current state, and the variance of the pseudo-measurement.
  // A row with a zero rate part (every joint-angle and contact row) takes the cheaper update of
  // the quaternion part alone, with the same result.
  template <class Row>
  void constrain(const Row& row, S variance) {
    const auto rate_part = row.jacobian.template tail<3>();
    if (rate_part[0] == S(0) && rate_part[1] == S(0) && rate_part[2] == S(0)) {
      constrain_quaternion(row.jacobian.template head<4>(), row.error, variance);
      return;
    }
    State h = State::Zero();
    h.template head<7>() = row.jacobian;
    if constexpr (kUpperStorage) P_ = upper_to_symmetric(P_);  // the row update reads all of P
    scalar_update_row(x_, P_, h, S(0) - row.error, variance, 7);
  }

  // A constraint on the quaternion alone: its error and dE/dq (the row is [dE/dq, 0]).
  void constrain_quaternion(const Quat<S>& dE_dq, S error, S variance) {
    if constexpr (kUpperStorage) {
      scalar_update_head_row_upper(x_, P_, dE_dq, S(0) - error, variance);
    } else {
      scalar_update_head_row(x_, P_, dE_dq, S(0) - error, variance, 7);
    }
  }

  // The quaternion back on the unit sphere (after the unit-norm constraint, a guard against what
  // a linearised pseudo-measurement leaves).
  void renormalise() { x_.template head<4>() = normalized(quaternion()); }

  Quat<S> quaternion() const { return x_.template head<4>(); }
  // The quaternion's 4x4 block of the covariance.
  Mat4<S> quaternion_covariance() const {
    if constexpr (kUpperStorage) {
      Mat4<S> p;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) p(i, j) = detail::upper_entry(P_, i, j);
      return p;
    } else {
      return P_.template topLeftCorner<4, 4>();
    }
  }
  // h P_qq h^T: the variance in this estimate of a quantity with gradient h on the quaternion
  // (the consistency gate of the joint constraints).
  S quaternion_row_variance(const Quat<S>& h) const {
    S v = S(0);
    for (int i = 0; i < 4; ++i) {
      S ph = S(0);
      for (int j = 0; j < 4; ++j) {
        if constexpr (kUpperStorage) {
          ph += detail::upper_entry(P_, i, j) * h[j];
        } else {
          ph += P_(i, j) * h[j];
        }
      }
      v += h[i] * ph;
    }
    return v;
  }
  // The quaternion's variance per component, tr(P_qq) / 4 (the diagonal is kept in every storage).
  S quaternion_variance() const { return (P_(0, 0) + P_(1, 1) + P_(2, 2) + P_(3, 3)) * S(0.25f); }
  Vec3<S> rate() const { return x_.template segment<3>(4); }
  Vec7<S> state() const { return x_.template head<7>(); }
  Mat7<S> covariance() const {
    if constexpr (kUpperStorage) {
      return upper_to_symmetric(P_).template topLeftCorner<7, 7>();
    } else {
      return P_.template topLeftCorner<7, 7>();
    }
  }

 private:
  // P(-) = F P F^T + Q by blocks with Eigen products (SIMD builds, and fixed point).
  void predict_covariance_by_blocks(const Mat4<S>& a, const Mat43<S>& b,
                                    const RotationNoise<S>& noise) {
    const Mat4<S> pqq = P_.template topLeftCorner<4, 4>();
    const Mat43<S> pqw = P_.template block<4, 3>(0, 4);
    const Mat3<S> pww = P_.template block<3, 3>(4, 4);
    const Mat43<S> t2 = a * pqw + b * pww;
    const Mat4<S> t1 = a * pqq + b * pqw.transpose();
    Mat4<S> nqq = t1 * a.transpose() + t2 * b.transpose();
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < j; ++i) {
        const S v = (nqq(i, j) + nqq(j, i)) / S(2);
        nqq(i, j) = v;
        nqq(j, i) = v;
      }
      nqq(j, j) += noise.process_quat;
    }
    P_.template topLeftCorner<4, 4>() = nqq;
    P_.template block<4, 3>(0, 4) = t2;
    P_.template block<3, 4>(4, 0) = t2.transpose();
    for (int i = 4; i < 7; ++i) P_(i, i) += noise.process_rate;
  }

  // The same entry by entry, for builds without SIMD (where gcc -O2 keeps Eigen's block
  // temporaries in memory): t1 = A Pqq + B Pqw^T, t2 = A Pqw + B Pww (the new Pqw), and of
  // t1 A^T + t2 B^T only the upper triangle (266 multiply-adds instead of 308 and the
  // symmetrisation). A = R(w) is read as signed components of w. P is held as its upper
  // triangle (kUpperStorage): read there, and only the upper triangle written.
  void predict_covariance_by_entries(const Quat<S>& w, const Mat43<S>& b,
                                     const RotationNoise<S>& noise) {
    const auto a = [&w](int i, int k) { return right_matrix_entry(w, i, k); };
    const auto p = [this](int i, int j) { return detail::upper_entry(P_, i, j); };
    S t1[4][4], t2[4][3];
#pragma GCC unroll 4
    for (int i = 0; i < 4; ++i) {
#pragma GCC unroll 4
      for (int j = 0; j < 4; ++j) {
        S v = a(i, 0) * P_(0, j);
#pragma GCC unroll 4
        for (int k = 1; k < 4; ++k) v += a(i, k) * p(k, j);
#pragma GCC unroll 3
        for (int l = 0; l < 3; ++l) v += b(i, l) * P_(j, 4 + l);
        t1[i][j] = v;
      }
#pragma GCC unroll 3
      for (int c = 0; c < 3; ++c) {
        S v = a(i, 0) * P_(0, 4 + c);
#pragma GCC unroll 4
        for (int k = 1; k < 4; ++k) v += a(i, k) * P_(k, 4 + c);
#pragma GCC unroll 3
        for (int l = 0; l < 3; ++l) v += b(i, l) * p(4 + l, 4 + c);
        t2[i][c] = v;
      }
    }
#pragma GCC unroll 4
    for (int j = 0; j < 4; ++j) {
#pragma GCC unroll 4
      for (int i = 0; i <= j; ++i) {
        S v = t1[i][0] * a(j, 0);
#pragma GCC unroll 4
        for (int k = 1; k < 4; ++k) v += t1[i][k] * a(j, k);
#pragma GCC unroll 3
        for (int l = 0; l < 3; ++l) v += t2[i][l] * b(j, l);
        if (i == j) v += noise.process_quat;
        P_(i, j) = v;
      }
#pragma GCC unroll 3
      for (int c = 0; c < 3; ++c) P_(j, 4 + c) = t2[j][c];
    }
    for (int i = 4; i < 7; ++i) P_(i, i) += noise.process_rate;
  }

  void update_quaternion_components(const Quat<S>& z, S r) {
    const Quat<S> zz = nearest_sign(z, quaternion());
    for (int i = 0; i < 4; ++i) {
      if constexpr (kUpperStorage) {
        scalar_update_upper(x_, P_, i, zz[i], r);
      } else {
        scalar_update(x_, P_, i, zz[i], r, 7);
      }
    }
  }
  void update_rate_components(const Vec3<S>& z, S r) {
    for (int i = 0; i < 3; ++i) {
      if constexpr (kUpperStorage) {
        scalar_update_upper(x_, P_, 4 + i, z[i], r);
      } else {
        scalar_update(x_, P_, 4 + i, z[i], r, 7);
      }
    }
  }
  void clamp_rate(S dt) {
    static constexpr S kMaxStep = S(kMaxRotationPerStepRad);
    const S max = kMaxStep / dt;
    const S n2 = rate().squaredNorm();
    if (n2 > max * max) x_.template segment<3>(4) *= max / math::sqrt(n2);
  }

  State x_ = State::Zero();
  Covariance P_ = Covariance::Zero();
};

}  // namespace suitkf

// The paper's piecewise-constant angular velocity model (METHOD.md eqs 4-8) and its analytic
// Jacobian F_R.
//
// Convention (the paper leaves it open): the state is q = q_parent_segment and Omega, the segment's
// angular velocity relative to its parent, EXPRESSED IN THE SEGMENT FRAME. The increment therefore
// multiplies on the right:
//     q(-) = q(+) (x) w(Omega dt),   w(x) = [cos(|x|/2); sin(|x|/2) x/|x|].
// w and its Jacobian take the rotation per step (Omega dt, the paper's dt = 1 frame); the filter
// state holds Omega in rad/s so that its covariance is well scaled in fixed point.
// The paper writes w(Omega) (x) q, which is the same model with Omega in the parent frame. We take
// the segment frame because a body-worn gyro measures in it: for the root the gyro is Omega itself.
// tests/estimator/rotation_model_test.cpp checks the convention and every Jacobian here against
// central finite differences.
#pragma once

#include <Eigen/Core>

#include "suitkf/estimator/quaternion.hpp"

namespace suitkf {

template <class S>
using Mat43 = Eigen::Matrix<S, 4, 3>;
template <class S>
using Vec7 = Eigen::Matrix<S, 7, 1>;
template <class S>
using Mat7 = Eigen::Matrix<S, 7, 7>;

// Largest rotation per step the model accepts (rad). 1 rad per step is 120 rad/s at 120 Hz, far
// beyond human motion; the bound keeps the series below valid and fixed-point values in range.
constexpr double kMaxRotationPerStepRad = 1.0;

// The coefficient functions of w(Omega), with theta = |Omega|:
//   s(theta) = sin(theta/2)/theta, so w = [cos(theta/2); s * Omega];
//   d(theta) = (ds/dtheta)/theta = (theta cos(theta/2)/2 - sin(theta/2)) / theta^3.
// Near zero both use their Taylor series (sin(t/2)/t = sum (-1)^k t^2k / (2^(2k+1) (2k+1)!),
// d term by term from it): s = 1/2 - t^2/48 + t^4/3840 - t^6/645120,
// d = -1/24 + t^2/960 - t^4/107520 + t^6/23224320,
// cos(t/2) = 1 - t^2/8 + t^4/384 - t^6/46080 + t^8/10321920. Float and double use them below
// 0.1 and 1e-3 rad, where the terms up to t^4 (cos: t^6) leave below 1e-11 relative; fixed point
// up to kMaxRotationPerStepRad, where the next terms bring the truncation at 1 rad from 1.6e-6
// (s) to 5e-9, below Q7.24's step (tests/estimator/rotation_model_test.cpp, against the closed
// form).
// True where the series are used: below math::series_below_rad, and always in fixed point.
template <class S>
bool use_series(S theta_squared) {
  if constexpr (kIsFixedPoint<S>) {
    return true;
  } else {
    constexpr S below = S(math::series_below_rad<S>());
    return theta_squared < below * below;
  }
}

template <class S>
struct IncrementCoefficients {
  S half_cos;  // cos(theta/2)
  S s;
  S d;
};

// The series of the coefficients at theta^2 = t2; kWide adds the terms fixed point needs up to
// 1 rad (above), in nested form: the highest coefficients alone (1/23224320) would be below
// Q7.24's step, scaled by the first term's they are not.
template <class S, bool kWide = kIsFixedPoint<S>>
IncrementCoefficients<S> increment_series(S t2) {
  // constexpr: the coefficients are folded at compile time, never converted at run time (on the
  // FPU-less M3 a run-time double conversion would pull in soft-float code).
  static constexpr S kC8 = S(1.0 / 8), kS48 = S(1.0 / 48);
  static constexpr S kD24 = S(-1.0 / 24), kD960 = S(1.0 / 960);
  static constexpr S kHalf = S(0.5), kOne = S(1);
  const S t4 = t2 * t2;
  IncrementCoefficients<S> k;
  if constexpr (kWide) {
    // cos: 1 - t^2/8 (1 - t^2/48 + t^4/5760 - t^6/1290240); s: 1/2 - t^2/48 (1 - t^2/80 +
    // t^4/13440); d: -1/24 + t^2/960 (1 - t^2/112 + t^4/24192).
    static constexpr S kC48 = S(1.0 / 48), kC5760 = S(1.0 / 5760), kC1290240 = S(1.0 / 1290240);
    static constexpr S kS80 = S(1.0 / 80), kS13440 = S(1.0 / 13440);
    static constexpr S kD112 = S(1.0 / 112), kD24192 = S(1.0 / 24192);
    k.half_cos = kOne - t2 * kC8 * (kOne - t2 * kC48 + t4 * kC5760 - t4 * t2 * kC1290240);
    k.s = kHalf - t2 * kS48 * (kOne - t2 * kS80 + t4 * kS13440);
    k.d = kD24 + t2 * kD960 * (kOne - t2 * kD112 + t4 * kD24192);
  } else {
    static constexpr S kC384 = S(1.0 / 384), kC46080 = S(1.0 / 46080), kS3840 = S(1.0 / 3840);
    static constexpr S kD107520 = S(1.0 / 107520);
    k.half_cos = kOne - t2 * kC8 + t4 * kC384 - t4 * t2 * kC46080;
    k.s = kHalf - t2 * kS48 + t4 * kS3840;
    k.d = kD24 + t2 * kD960 - t4 * kD107520;
  }
  return k;
}

template <class S>
IncrementCoefficients<S> increment_coefficients(const Vec3<S>& omega) {
  static constexpr S kHalf = S(0.5);
  const S t2 = omega.squaredNorm();
  IncrementCoefficients<S> k;
  if (use_series<S>(t2)) {
    k = increment_series<S>(t2);
  } else {
    const S t = math::sqrt(t2);
    const S sh = math::sin(t * kHalf);
    const S ch = math::cos(t * kHalf);
    k.half_cos = ch;
    k.s = sh / t;
    k.d = (t * ch * kHalf - sh) / (t2 * t);
  }
  return k;
}

// w(Omega) and d w / d Omega from one set of coefficients. Omega in rad per step.
// d w / d Omega (4x3): row 0 is -s/2 Omega^T; rows 1-3 are s I + d Omega Omega^T.
template <class S>
void rotation_increment_and_jacobian(const Vec3<S>& omega, Quat<S>* w, Mat43<S>* j) {
  const IncrementCoefficients<S> k = increment_coefficients(omega);
  *w = Quat<S>(k.half_cos, k.s * omega[0], k.s * omega[1], k.s * omega[2]);
  if (j == nullptr) return;
  // Entry by entry (no Eigen temporaries for -O2 to keep in memory).
  const S row0 = -k.s / S(2);
#pragma GCC unroll 3
  for (int c = 0; c < 3; ++c) (*j)(0, c) = row0 * omega[c];
#pragma GCC unroll 3
  for (int r = 0; r < 3; ++r) {
    const S d_r = k.d * omega[r];
#pragma GCC unroll 3
    for (int c = 0; c < 3; ++c) (*j)(1 + r, c) = d_r * omega[c];
    (*j)(1 + r, r) += k.s;
  }
}

// w(Omega), the rotation by Omega (rad per step, segment frame).
template <class S>
Quat<S> rotation_increment(const Vec3<S>& omega) {
  Quat<S> w;
  rotation_increment_and_jacobian<S>(omega, &w, nullptr);
  return w;
}

template <class S>
Mat43<S> rotation_increment_jacobian(const Vec3<S>& omega) {
  Quat<S> w;
  Mat43<S> j;
  rotation_increment_and_jacobian(omega, &w, &j);
  return j;
}

// f_R over a step of dt seconds on the 7-state [q; Omega], Omega in rad/s:
//   q(-) = q (x) w(Omega dt), Omega(-) = Omega. With dt = 1 this is the paper's per-frame form.
template <class S>
void rotation_transition(const Quat<S>& q, const Vec3<S>& omega, S dt, Quat<S>* q_next) {
  *q_next = multiply(q, rotation_increment<S>(omega * dt));
}

// The blocks of F_R = d f_R / d [q; Omega] = [[A, B], [0, I3]]: A = R(w), B = L(q) dw/dOmega dt,
// and the increment w itself, from one evaluation of the coefficients.
template <class S>
struct RotationStep {
  Quat<S> w;
  Mat4<S> a;
  Mat43<S> b;
};

// w and B alone (A = R(w) follows from w: right_matrix_entry).
template <class S>
void rotation_increment_and_b(const Quat<S>& q, const Vec3<S>& omega, S dt, Quat<S>* w,
                              Mat43<S>* b) {
  Mat43<S> jw;
  rotation_increment_and_jacobian<S>(omega * dt, w, &jw);
  // B = L(q) (jw dt), column by column: L(q) c = q (x) c.
#pragma GCC unroll 3
  for (int c = 0; c < 3; ++c) {
    const Quat<S> col(jw(0, c) * dt, jw(1, c) * dt, jw(2, c) * dt, jw(3, c) * dt);
    b->col(c) = multiply(q, col);
  }
}

template <class S>
RotationStep<S> rotation_step(const Quat<S>& q, const Vec3<S>& omega, S dt) {
  RotationStep<S> step;
  rotation_increment_and_b(q, omega, dt, &step.w, &step.b);
  step.a = right_matrix(step.w);
  return step;
}

template <class S>
Mat7<S> rotation_transition_jacobian(const Quat<S>& q, const Vec3<S>& omega, S dt) {
  const RotationStep<S> step = rotation_step(q, omega, dt);
  Mat7<S> f = Mat7<S>::Zero();
  f.template topLeftCorner<4, 4>() = step.a;
  f.template topRightCorner<4, 3>() = step.b;
  f.template bottomRightCorner<3, 3>().setIdentity();
  return f;
}

}  // namespace suitkf

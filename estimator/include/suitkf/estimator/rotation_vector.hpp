// The rotation vector of a quaternion (METHOD.md eq 15) and its analytic Jacobian.
//
// w(q) = 2 atan2(|v|, qw) / |v| * v, v = (qx, qy, qz), taken with qw >= 0 (the short way).
// On a unit quaternion this is the paper's w = theta / sin(theta/2) * q_vec with
// theta = 2 acos(qw); the atan2 form is also defined off the unit sphere and is invariant to the
// quaternion's scale, so a constraint on w never fights the unit-norm constraint, and it stays
// accurate near theta = 0 where acos loses half the digits.
//
// Jacobian, with n = |v|, h = 2 atan2(n, qw) / n and w = h v:
//   dw/dqw = -2 v / (n^2 + qw^2)
//   dw/dv  = h I + c v v^T,  c = (dh/dn)/n = 2 (qw n / (n^2 + qw^2) - atan2(n, qw)) / n^3.
// Near n = 0 (series, from expanding atan2 about n/qw = 0): h = 2/qw - 2n^2/(3qw^3) + 2n^4/(5qw^5),
// c = -4/(3qw^3) + 8n^2/(5qw^5). tests/estimator/rotation_vector_test.cpp checks both against
// central finite differences, on both sides of the series switch.
#pragma once

#include <Eigen/Core>

#include "suitkf/estimator/quaternion.hpp"

namespace suitkf {

template <class S>
using Mat34 = Eigen::Matrix<S, 3, 4>;

template <class S>
struct RotationVector {
  Vec3<S> w;       // axis * angle, radians
  Mat34<S> dw_dq;  // d w / d (qw, qx, qy, qz)
};

namespace detail {
// The terms both functions below share, from one evaluation: the quaternion taken with qw >= 0,
// h (w = h v) and, with the Jacobian, c and r2 = |q|^2.
template <class S>
struct RotationVectorTerms {
  bool flip;
  S qw;
  Vec3<S> v;
  S h;
  S c;
  S r2;
};

template <class S, bool kWithJacobian>
EIGEN_ALWAYS_INLINE RotationVectorTerms<S> rotation_vector_terms(const Quat<S>& q_in) {
  static constexpr S kTwo = S(2);
  // Series below this |v|: 1e-3 in double, 3e-2 in float, 0.1 in fixed point (where the closed
  // form's cancellation would cost more than the series' truncation, n^4/qw^5 terms dropped).
  static constexpr S kSeriesBelow = S(kIsFixedPoint<S>           ? 0.1
                                      : std::is_same_v<S, float> ? 3e-2
                                                                 : 1e-3);
  RotationVectorTerms<S> t;
  t.flip = q_in[0] < S(0);
  t.qw = t.flip ? S(-q_in[0]) : q_in[0];
  t.v = t.flip ? Vec3<S>(-q_in.template tail<3>()) : Vec3<S>(q_in.template tail<3>());
  const S qw = t.qw;
  const S n2 = t.v.squaredNorm();
  t.c = S(0);
  t.r2 = S(0);
  if (n2 < kSeriesBelow * kSeriesBelow) {
    const S iw = S(1) / qw;
    const S iw2 = iw * iw, iw3 = iw2 * iw, iw5 = iw3 * iw2;
    static constexpr S k23 = S(2.0 / 3), k25 = S(2.0 / 5), k43 = S(4.0 / 3), k85 = S(8.0 / 5);
    t.h = kTwo * iw - k23 * n2 * iw3 + k25 * n2 * n2 * iw5;
    if constexpr (kWithJacobian) t.c = -k43 * iw3 + k85 * n2 * iw5;
  } else {
    const S n = math::sqrt(n2);
    const S angle = math::atan2_first_quadrant(n, qw);  // n, qw >= 0
    t.h = kTwo * angle / n;
    if constexpr (kWithJacobian) t.c = kTwo * (qw * n / (n2 + qw * qw) - angle) / (n2 * n);
  }
  if constexpr (kWithJacobian) t.r2 = n2 + qw * qw;
  return t;
}
}  // namespace detail

// w(q) alone: what the constraint stage checks its ranges with (no Jacobian, no division
// beyond h's). Equal to rotation_vector_with_jacobian(q).w.
template <class S>
Vec3<S> rotation_vector(const Quat<S>& q) {
  const detail::RotationVectorTerms<S> t = detail::rotation_vector_terms<S, false>(q);
  return t.h * t.v;
}

template <class S>
RotationVector<S> rotation_vector_with_jacobian(const Quat<S>& q) {
  static constexpr S kTwo = S(2);
  const detail::RotationVectorTerms<S> t = detail::rotation_vector_terms<S, true>(q);
  RotationVector<S> out;
  out.w = t.h * t.v;
  out.dw_dq.col(0) = (-kTwo / t.r2) * t.v;
  out.dw_dq.template rightCols<3>() = t.c * t.v * t.v.transpose();
  for (int i = 0; i < 3; ++i) out.dw_dq(i, 1 + i) += t.h;
  if (t.flip) out.dw_dq = -out.dw_dq;  // w(q) = w(-q): the chain rule through the flip
  return out;
}

}  // namespace suitkf

// Quaternion algebra on plain Eigen 4-vectors, scalar first (w, x, y, z), for any scalar type.
// Frames are named in variables: q_a_b maps vectors from frame b to frame a (v_a = q_a_b v_b
// q_a_b*).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

#include "suitkf/estimator/scalar_math.hpp"

namespace suitkf {

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Quat = Eigen::Matrix<S, 4, 1>;  // (w, x, y, z)
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Mat4 = Eigen::Matrix<S, 4, 4>;

template <class S>
Quat<S> quat_identity() {
  return Quat<S>(S(1), S(0), S(0), S(0));
}

template <class S>
Quat<S> conjugate(const Quat<S>& q) {
  return Quat<S>(q[0], -q[1], -q[2], -q[3]);
}

namespace detail {
template <class S>
EIGEN_ALWAYS_INLINE Quat<S> hamilton_product(const Quat<S>& a, const Quat<S>& b) {
  return Quat<S>(a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                 a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                 a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                 a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]);
}
template <class S>
EIGEN_DONT_INLINE Quat<S> hamilton_product_call(const Quat<S>& a, const Quat<S>& b) {
  return hamilton_product(a, b);
}
}  // namespace detail

// Hamilton product a (x) b. Inlined in floating point (16 multiply-adds, less than the call and
// the returned vector's trip through memory on a Cortex-M); a call in fixed point, where each
// product is a few dozen instructions and inlining would cost kilobytes of flash.
template <class S>
EIGEN_ALWAYS_INLINE Quat<S> multiply(const Quat<S>& a, const Quat<S>& b) {
  if constexpr (kIsFixedPoint<S>) {
    return detail::hamilton_product_call(a, b);
  } else {
    return detail::hamilton_product(a, b);
  }
}

// L(a) with a (x) b = L(a) b.
template <class S>
Mat4<S> left_matrix(const Quat<S>& a) {
  Mat4<S> m;
  m << a[0], -a[1], -a[2], -a[3],  //
      a[1], a[0], -a[3], a[2],     //
      a[2], a[3], a[0], -a[1],     //
      a[3], -a[2], a[1], a[0];
  return m;
}

// R(b) with a (x) b = R(b) a.
template <class S>
Mat4<S> right_matrix(const Quat<S>& b) {
  Mat4<S> m;
  m << b[0], -b[1], -b[2], -b[3],  //
      b[1], b[0], b[3], -b[2],     //
      b[2], -b[3], b[0], b[1],     //
      b[3], b[2], -b[1], b[0];
  return m;
}

// The entry (i, k) of R(b) as a signed component of b: with i and k compile-time constants (an
// unrolled loop) it folds to +-b_m, so a product with R(b) needs no matrix in memory.
template <class S>
EIGEN_ALWAYS_INLINE S right_matrix_entry(const Quat<S>& b, int i, int k) {
  constexpr int kIndex[4][4] = {{0, 1, 2, 3}, {1, 0, 3, 2}, {2, 3, 0, 1}, {3, 2, 1, 0}};
  constexpr bool kNegative[4][4] = {{false, true, true, true},
                                    {false, false, false, true},
                                    {false, true, false, false},
                                    {false, false, true, false}};
  const S v = b[kIndex[i][k]];
  return kNegative[i][k] ? S(-v) : v;
}

template <class S>
Mat3<S> rotation_matrix(const Quat<S>& q) {
  const S w = q[0], x = q[1], y = q[2], z = q[3];
  const S one(1), two(2);
  Mat3<S> r;
  r << one - two * (y * y + z * z), two * (x * y - w * z), two * (x * z + w * y),  //
      two * (x * y + w * z), one - two * (x * x + z * z), two * (y * z - w * x),   //
      two * (x * z - w * y), two * (y * z + w * x), one - two * (x * x + y * y);
  return r;
}

// v_a = R(q_a_b) v_b.
template <class S>
Vec3<S> rotate(const Quat<S>& q_a_b, const Vec3<S>& v_b) {
  return rotation_matrix(q_a_b) * v_b;
}

// v_b = R(q_a_b)^T v_a, without forming the matrix: with q = (w, r),
// R^T v = v - 2w (r x v) + 2 r x (r x v) (the rotation by the conjugate).
template <class S>
Vec3<S> rotate_inverse(const Quat<S>& q_a_b, const Vec3<S>& v_a) {
  const Vec3<S> r = q_a_b.template tail<3>();
  const Vec3<S> t = r.cross(v_a);
  return v_a - (t * q_a_b[0] - r.cross(t)) * S(2);
}

template <class S>
S squared_norm(const Quat<S>& q) {
  return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
}

// Unit quaternion in the direction of q; identity for a zero quaternion.
template <class S>
Quat<S> normalized(const Quat<S>& q) {
  const S n = math::sqrt(squared_norm(q));
  if (!(n > S(0))) return quat_identity<S>();
  return q * (S(1) / n);
}

// The representative of the same rotation (q or -q) nearest to `reference`: a quaternion and its
// negative are one rotation, so residuals must be taken against the nearer sign. Always inlined:
// gcc -O2 calls it out of line on the M4F, and the call's copies cost more than the sign flip
// (887 of about 60,000 instructions per frame, suitkf bench firmware).
template <class S>
__attribute__((always_inline)) inline Quat<S> nearest_sign(const Quat<S>& q,
                                                           const Quat<S>& reference) {
  return q.dot(reference) < S(0) ? Quat<S>(-q) : q;
}

// Angle of the rotation between two quaternions, in radians (double, for metrics and tests).
// atan2 of the relative rotation's vector and scalar parts resolves small angles, which
// 2 acos(|a . b|) cannot below about 3e-8 rad.
template <class A, class B>
double angle_between_rad(const Quat<A>& a, const Quat<B>& b) {
  const Quat<double> da = a.template cast<double>(), db = b.template cast<double>();
  const Quat<double> d = multiply<double>(conjugate<double>(da), db);
  return 2.0 * std::atan2(d.template tail<3>().norm(), std::abs(d[0]));
}

}  // namespace suitkf

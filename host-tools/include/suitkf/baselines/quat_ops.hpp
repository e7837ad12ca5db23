// The few rotation operations the baselines share: the exponential and logarithm maps between a
// unit quaternion and its rotation vector, and slerp along the short arc.
#pragma once

#include <cmath>

#include "suitkf/estimator/quaternion.hpp"

namespace suitkf::baselines {

// Rotation vector (axis * angle, rad) of a unit quaternion, the short way round.
inline Vec3<double> log_map(const Quat<double>& q_in) {
  const Quat<double> q = q_in[0] < 0 ? Quat<double>(-q_in) : q_in;
  const Vec3<double> v = q.tail<3>();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  return v * (2.0 * std::atan2(s, q[0]) / s);
}

inline Quat<double> exp_map(const Vec3<double>& v) {
  const double angle = v.norm();
  Quat<double> q;
  if (angle < 1e-12) {
    q << 1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z();  // first order: exact to rounding here
    return normalized(q);
  }
  const Vec3<double> axis = v * (std::sin(0.5 * angle) / angle);
  q << std::cos(0.5 * angle), axis.x(), axis.y(), axis.z();
  return q;
}

// a at t = 0, b at t = 1, along the short great arc (b's sign chosen nearest a).
inline Quat<double> slerp(const Quat<double>& a, const Quat<double>& b, double t) {
  const Vec3<double> step = log_map(multiply(conjugate(a), nearest_sign(b, a)));
  return normalized(multiply(a, exp_map(t * step)));
}

}  // namespace suitkf::baselines

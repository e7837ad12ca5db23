// Scalar-generic math used by the estimator: one spelling for double, float and fixed point.
// Fixed point provides its own integer-only sqrt/sin/cos found by argument-dependent lookup.
#pragma once

#include <cmath>
#include <type_traits>

#include "suitkf/estimator/fixed_point.hpp"

namespace suitkf::math {

template <class S>
constexpr S c(double v) {
  return S(v);
}

template <class S>
S sqrt(S x) {
  using std::sqrt;
  return sqrt(x);
}
template <class S>
S sin(S x) {
  using std::sin;
  return sin(x);
}
template <class S>
S cos(S x) {
  using std::cos;
  return cos(x);
}
// atan2(y, x) for y >= 0, x >= 0 (an angle in [0, pi/2]; (0, 0) -> 0): the rotation vector's
// half angle atan2(|v|, |qw|). Float takes the polynomial of the Cephes library's atanf
// (S. L. Moshier, Cephes Math Library 2.2, atanf.c: the argument reduced to |t| <= tan(pi/8) by
// atan t = pi/4 + atan((t - 1)/(t + 1)), relative error 1.9e-7), here with one division on
// either side of tan(pi/8) and the octant swap of atan2: about 20 instructions where newlib's
// atan2f and atanf take about 95 on the Cortex-M4F. Double keeps std::atan2, fixed point its
// CORDIC (found by argument-dependent lookup). Always inlined: gcc calls it out of line.
template <class S>
__attribute__((always_inline)) inline S atan2_first_quadrant(S y, S x) {
  if constexpr (std::is_same_v<S, float>) {
    constexpr float kQuarterPi = 0.785398163397448f, kHalfPi = 1.57079632679490f;
    constexpr float kTanEighthPi = 0.414213562373095f;
    const bool swap = y > x;  // beyond 45 deg: atan2(y, x) = pi/2 - atan2(x, y)
    const float num = swap ? x : y, den = swap ? y : x;
    if (den == 0.0f) return 0.0f;
    const bool reduce = num > kTanEighthPi * den;
    const float t = reduce ? (num - den) / (num + den) : num / den;
    const float z = t * t;
    const float poly = (((8.05374449538e-2f * z - 1.38776856032e-1f) * z + 1.99777106478e-1f) * z -
                        3.33329491539e-1f) *
                           z * t +
                       t;
    const float a = reduce ? kQuarterPi + poly : poly;
    return swap ? kHalfPi - a : a;
  } else {
    using std::atan2;
    return atan2(y, x);
  }
}

template <class S>
S abs(S x) {
  return x < S(0) ? -x : x;
}
template <class S>
bool isfinite(S x) {
  if constexpr (kIsFixedPoint<S>) {
    return true;
  } else {
    return std::isfinite(x);
  }
}
template <class S>
double to_double(S x) {
  return static_cast<double>(x);
}

// Below this rotation angle per step the trigonometric terms of the rotation model use their
// Taylor series: the closed forms cancel catastrophically there. Fixed point always uses the
// series (integer-only, no division by a small angle); the model clamps the angle per step.
template <class S>
constexpr double series_below_rad() {
  if constexpr (kIsFixedPoint<S>) {
    return 1e9;
  } else if constexpr (std::is_same_v<S, float>) {
    return 0.1;
  } else {
    return 1e-3;
  }
}

}  // namespace suitkf::math

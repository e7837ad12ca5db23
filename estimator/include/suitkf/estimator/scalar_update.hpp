// Sequential scalar Kalman updates on a state that is measured one component at a time (H = e_i).
// With a diagonal measurement covariance this equals the batch update, needs no matrix inverse (the
// innovation covariance is a scalar) and suits low-precision arithmetic. The covariance update is
// the Joseph form, which keeps P symmetric positive semi-definite for any gain:
//   P+ = (I - k e_i^T) P (I - e_i k^T) + r k k^T = P - k p^T - p k^T + s k k^T,
// with p = P e_i, s = P_ii + r, k = p / s. Written as P - k u^T - u k^T with u = p - (s/2) k,
// which is the same expression for any k at two multiplications per entry instead of four.
// P stays exactly symmetric: by whole columns with SIMD, on the upper triangle mirrored without.
#pragma once

#include <Eigen/Core>

#include "suitkf/estimator/fixed_point.hpp"

namespace suitkf {

// Smallest innovation variance the update divides by: with measurement uncertainty 0 and a state
// already pinned exactly, s can reach 0; the update then leaves the state as it is.
template <class S>
constexpr S kMinInnovationVariance() {
  if constexpr (kIsFixedPoint<S>) {
    return S::from_raw(1);
  } else {
    return S(1e-12);
  }
}

// Whether Eigen vectorises this build (SSE, NEON): there whole padded columns are cheaper than a
// triangle. Without SIMD (the Cortex-M4F's FPU is scalar, the Cortex-M3 has none) the triangle
// costs half the multiplications.
#if defined(EIGEN_VECTORIZE)
inline constexpr bool kEigenVectorizes = true;
#else
inline constexpr bool kEigenVectorizes = false;
#endif

// True where the covariance updates go by whole (padded) columns: floating point with SIMD.
template <class S>
inline constexpr bool kWholeColumnUpdates = !kIsFixedPoint<S> && kEigenVectorizes;

namespace detail {
// The entries 0 <= I <= J < Used of P -= k u^T + u k^T, column by column, with I and J
// compile-time constants: gcc -O2 does not unroll a triangular double loop by itself (nor inline
// a lambda called 28 times), and unrolled, k and u stay in registers.
// Mirror = false leaves the lower triangle alone (P held as its upper triangle, below).
template <int Used, bool Mirror = true, int I = 0, int J = 0, class S, int N>
EIGEN_ALWAYS_INLINE void rank2_upper_unrolled(Eigen::Matrix<S, N, N>& P,
                                              const Eigen::Matrix<S, N, 1>& k,
                                              const Eigen::Matrix<S, N, 1>& u) {
  if constexpr (J < Used) {
    const S v = P(I, J) - k[I] * u[J] - u[I] * k[J];
    P(I, J) = v;
    if constexpr (Mirror && I != J) P(J, I) = v;
    if constexpr (I < J) {
      rank2_upper_unrolled<Used, Mirror, I + 1, J>(P, k, u);
    } else {
      rank2_upper_unrolled<Used, Mirror, 0, J + 1>(P, k, u);
    }
  }
}
}  // namespace detail

// P -= k u^T + u k^T on the upper triangle of the first `used` states, mirrored: each entry is
// computed once and stored twice, so P stays exactly symmetric. Unrolled for used == N or 7.
template <class S, int N>
EIGEN_ALWAYS_INLINE void joseph_rank2_update_upper(Eigen::Matrix<S, N, N>& P,
                                                   const Eigen::Matrix<S, N, 1>& k,
                                                   const Eigen::Matrix<S, N, 1>& u, int used) {
  if (used == N && !kIsFixedPoint<S>) {
    detail::rank2_upper_unrolled<N>(P, k, u);
  } else if (N > 7 && used == 7) {
    detail::rank2_upper_unrolled<(N > 7 ? 7 : N)>(P, k, u);
  } else {
    for (int j = 0; j < used; ++j) {
      for (int i = 0; i <= j; ++i) {
        const S v = P(i, j) - k[i] * u[j] - u[i] * k[j];
        P(i, j) = v;
        P(j, i) = v;
      }
    }
  }
}

// The same by whole columns, which SIMD covers when N is a multiple of the packet size (the
// rotation filter pads its 7 states to 8 for this); the entry (i,j) gets k_i u_j + u_i k_j and
// (j,i) gets k_j u_i + u_j k_i, the same products summed in the other order, so P stays exactly
// symmetric. `used` real states; lanes beyond are padding.
template <class S, int N>
EIGEN_ALWAYS_INLINE void joseph_rank2_update_columns(Eigen::Matrix<S, N, N>& P,
                                                     const Eigen::Matrix<S, N, 1>& k,
                                                     const Eigen::Matrix<S, N, 1>& u, int used) {
  if (used == 7) {
    // The rotation filter's case, unrolled by the compiler with its bound known.
    for (int j = 0; j < 7; ++j) P.col(j) -= k * u[j] + u * k[j];
  } else {
    for (int j = 0; j < used; ++j) P.col(j) -= k * u[j] + u * k[j];
  }
}

// P -= k u^T + u k^T, the covariance part of the Joseph update below: by whole columns with SIMD,
// on the upper triangle otherwise (fixed point, and float on a core without SIMD).
template <class S, int N>
EIGEN_ALWAYS_INLINE void joseph_rank2_update(Eigen::Matrix<S, N, N>& P,
                                             const Eigen::Matrix<S, N, 1>& k,
                                             const Eigen::Matrix<S, N, 1>& u, int used) {
  if constexpr (kWholeColumnUpdates<S>) {
    joseph_rank2_update_columns(P, k, u, used);
  } else {
    joseph_rank2_update_upper(P, k, u, used);
  }
}

namespace detail {
// The common end of the updates below: k = p / s, u = p - (s/2) k, x += k innovation and
// P -= k u^T + u k^T, as Eigen expressions over whole vectors (the SIMD builds, and any `used`).
// In fixed point k = p / s entry by entry: 1/s alone saturates at the format's 128 whenever
// s < 1/128 (a quaternion variance of 0.005 with its prediction, every constraint row), which cut
// the gain to a fraction of itself.
template <class S, int N>
EIGEN_ALWAYS_INLINE void apply_scalar_gain(Eigen::Matrix<S, N, 1>& x, Eigen::Matrix<S, N, N>& P,
                                           const Eigen::Matrix<S, N, 1>& p, S s, S innovation,
                                           int used) {
  Eigen::Matrix<S, N, 1> k;
  if constexpr (kIsFixedPoint<S>) {
    for (int i = 0; i < N; ++i) k[i] = p[i] / s;
  } else {
    k = p * (S(1) / s);
  }
  const Eigen::Matrix<S, N, 1> u = p - k * (s / S(2));
  x += k * innovation;
  joseph_rank2_update(P, k, u, used);
}

// The same arithmetic entry by entry in unrolled loops, for builds without SIMD with every state
// used (the filters' case): at -O2 gcc keeps Eigen's 7-vector temporaries in memory and copies
// them with out-of-line loops; unrolled, p, k and u stay in registers.
template <bool Mirror = true, class S, int N>
EIGEN_ALWAYS_INLINE void apply_scalar_gain_unrolled(Eigen::Matrix<S, N, 1>& x,
                                                    Eigen::Matrix<S, N, N>& P, const S (&p)[N], S s,
                                                    S innovation) {
  const S half_s = s / S(2);
  Eigen::Matrix<S, N, 1> k, u;
  if constexpr (kIsFixedPoint<S>) {
    // Fixed point: the same arithmetic in loops (each fixed-point product is a few dozen
    // instructions inline: unrolling would cost kilobytes of flash and save little), and
    // k = p / s without 1/s, which saturates below s = 1/128 (apply_scalar_gain).
    for (int i = 0; i < N; ++i) {
      k[i] = p[i] / s;
      u[i] = p[i] - k[i] * half_s;
      x[i] += k[i] * innovation;
    }
    for (int j = 0; j < N; ++j) {
      for (int i = 0; i <= j; ++i) {
        const S v = P(i, j) - k[i] * u[j] - u[i] * k[j];
        P(i, j) = v;
        if (Mirror) P(j, i) = v;
      }
    }
  } else {
    const S inv_s = S(1) / s;
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i) {
      k[i] = p[i] * inv_s;
      u[i] = p[i] - k[i] * half_s;
      x[i] += k[i] * innovation;
    }
    rank2_upper_unrolled<N, Mirror>(P, k, u);
  }
}

// P(i, j) of a covariance held as its upper triangle.
template <class S, int N>
EIGEN_ALWAYS_INLINE S upper_entry(const Eigen::Matrix<S, N, N>& P, int i, int j) {
  return i <= j ? P(i, j) : P(j, i);
}
}  // namespace detail

// Updates x and P with the scalar measurement z of x[index] with variance r.
template <class S, int N>
void scalar_update(Eigen::Matrix<S, N, 1>& x, Eigen::Matrix<S, N, N>& P, int index, S z, S r,
                   int used = N) {
  const S s = P(index, index) + r;
  static constexpr S kMin = kMinInnovationVariance<S>();
  if (!(s > kMin)) return;
  if (!kWholeColumnUpdates<S> && used == N) {
    S p[N];
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i) p[i] = P(i, index);
    detail::apply_scalar_gain_unrolled(x, P, p, s, z - x[index]);
    return;
  }
  const Eigen::Matrix<S, N, 1> p = P.col(index);
  detail::apply_scalar_gain(x, P, p, s, z - x[index], used);
}

// The same update for a scalar pseudo-measurement with a general row h (a constraint): the
// innovation is given (target minus the constraint's current value), p = P h^T, s = h P h^T + r,
// and the Joseph form is again P - k u^T - u k^T with u = p - (s/2) k.
template <class S, int N>
void scalar_update_row(Eigen::Matrix<S, N, 1>& x, Eigen::Matrix<S, N, N>& P,
                       const Eigen::Matrix<S, N, 1>& h, S innovation, S r, int used = N) {
  const Eigen::Matrix<S, N, 1> p = P * h;
  const S s = h.dot(p) + r;
  static constexpr S kMin = kMinInnovationVariance<S>();
  if (!(s > kMin)) return;
  detail::apply_scalar_gain(x, P, p, s, innovation, used);
}

// The same for a row that is zero beyond its first M entries, h = [h_M; 0] (a constraint on the
// quaternion alone): p = P h^T is then the first M columns of P times h_M, and s = h_M . p_M + r.
// Equal to scalar_update_row with the zero-padded row (the dropped terms are exact zeros).
template <class S, int N, int M>
void scalar_update_head_row(Eigen::Matrix<S, N, 1>& x, Eigen::Matrix<S, N, N>& P,
                            const Eigen::Matrix<S, M, 1>& h, S innovation, S r, int used = N) {
  static_assert(M <= N, "the row's nonzero head must fit the state");
  static constexpr S kMin = kMinInnovationVariance<S>();
  if (!kWholeColumnUpdates<S> && used == N) {
    S p[N];
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i) {
      S sum = P(i, 0) * h[0];
#pragma GCC unroll 16
      for (int j = 1; j < M; ++j) sum += P(i, j) * h[j];
      p[i] = sum;
    }
    S s = h[0] * p[0];
#pragma GCC unroll 16
    for (int j = 1; j < M; ++j) s += h[j] * p[j];
    s += r;
    if (!(s > kMin)) return;
    detail::apply_scalar_gain_unrolled(x, P, p, s, innovation);
    return;
  }
  const Eigen::Matrix<S, N, 1> p = P.template leftCols<M>() * h;
  const S s = h.dot(p.template head<M>()) + r;
  if (!(s > kMin)) return;
  detail::apply_scalar_gain(x, P, p, s, innovation, used);
}

// The covariance held as its upper triangle: P(i, j) for i <= j is the covariance, the entries
// below the diagonal are neither read nor written (the rotation filter of builds without SIMD:
// 21 stores fewer per update). Otherwise the same arithmetic as scalar_update and
// scalar_update_head_row, every state used; upper_to_symmetric gives the full matrix.
template <class S, int N>
void scalar_update_upper(Eigen::Matrix<S, N, 1>& x, Eigen::Matrix<S, N, N>& P, int index, S z,
                         S r) {
  const S s = P(index, index) + r;
  static constexpr S kMin = kMinInnovationVariance<S>();
  if (!(s > kMin)) return;
  S p[N];
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) p[i] = i <= index ? P(i, index) : P(index, i);
  detail::apply_scalar_gain_unrolled<false>(x, P, p, s, z - x[index]);
}

template <class S, int N, int M>
void scalar_update_head_row_upper(Eigen::Matrix<S, N, 1>& x, Eigen::Matrix<S, N, N>& P,
                                  const Eigen::Matrix<S, M, 1>& h, S innovation, S r) {
  static_assert(M <= N, "the row's nonzero head must fit the state");
  static constexpr S kMin = kMinInnovationVariance<S>();
  S p[N];
  if constexpr (kIsFixedPoint<S>) {  // in loops: see apply_scalar_gain_unrolled
    for (int i = 0; i < N; ++i) {
      S sum = detail::upper_entry(P, i, 0) * h[0];
      for (int j = 1; j < M; ++j) sum += detail::upper_entry(P, i, j) * h[j];
      p[i] = sum;
    }
  } else {
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i) {
      S sum = detail::upper_entry(P, i, 0) * h[0];
#pragma GCC unroll 16
      for (int j = 1; j < M; ++j) sum += detail::upper_entry(P, i, j) * h[j];
      p[i] = sum;
    }
  }
  S s = h[0] * p[0];
#pragma GCC unroll 16
  for (int j = 1; j < M; ++j) s += h[j] * p[j];
  s += r;
  if (!(s > kMin)) return;
  detail::apply_scalar_gain_unrolled<false>(x, P, p, s, innovation);
}

// The symmetric matrix of a covariance held as its upper triangle.
template <class S, int N>
Eigen::Matrix<S, N, N> upper_to_symmetric(const Eigen::Matrix<S, N, N>& P) {
  Eigen::Matrix<S, N, N> full = P;
  for (int j = 0; j < N; ++j)
    for (int i = j + 1; i < N; ++i) full(i, j) = P(j, i);
  return full;
}

}  // namespace suitkf

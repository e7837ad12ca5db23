// The joint constraints on the published estimate (ConstraintStage::kOnOutput): each segment's
// posterior quaternion and its covariance are copied, the joint's rows act on the copy, and the
// copy's quaternion is what the filter publishes; the filter state keeps the measurements alone.
// Only the quaternion and its 4x4 covariance are copied: every joint-angle row acts on the
// quaternion alone, and the published pose holds no rate.
//
// The rows adapt to the wearer (ConstraintSettings::adapt_time_s): ConstraintAdaptation keeps the
// running means of the DOF and range rows' squared violations and of their variances in the
// estimate; their difference, the body model's own error, becomes the rows' uncertainty.
#pragma once

#include <type_traits>

#include "suitkf/estimator/joint_constraints.hpp"
#include "suitkf/estimator/quaternion.hpp"

namespace suitkf {

// A quaternion estimate with its covariance, with the constrain_quaternion interface of
// RotationFilter (joint_constraints.hpp): the copy the output constraints act on.
template <class S>
class QuaternionPosterior {
 public:
  QuaternionPosterior(const Quat<S>& q, const Mat4<S>& p) : q_(q), p_(p) {}

  Quat<S> quaternion() const { return q_; }
  Vec3<S> rate() const { return Vec3<S>::Zero(); }  // no rate on the output: rate rows are off
  S quaternion_row_variance(const Quat<S>& h) const { return h.dot(p_ * h); }
  Mat4<S> covariance() const { return p_; }

  // The scalar pseudo-measurement 0 of a quantity with error E and gradient h on q, variance r:
  // k = P h / (h^T P h + r), q -= k E, P -= k (P h)^T.
  void constrain_quaternion(const Quat<S>& h, S error, S variance) {
    const Quat<S> ph = p_ * h;
    const S s = h.dot(ph) + variance;
    if (!(s > S(0))) return;
    const Quat<S> k = ph / s;
    q_ -= k * error;
    p_ -= k * ph.transpose();
  }
  template <class Row>
  void constrain(const Row& row, S variance) {
    constrain_quaternion(row.jacobian.template head<4>(), row.error, variance);
  }

 private:
  Quat<S> q_;
  Mat4<S> p_;
};

namespace detail {
template <class F, class = void>
struct HasQuaternionCovariance : std::false_type {};
template <class F>
struct HasQuaternionCovariance<F, std::void_t<decltype(&F::quaternion_covariance)>>
    : std::true_type {};
}  // namespace detail

// The quaternion block of a segment filter's covariance (RotationFilter, or a baseline's 7x7).
template <class S, class Filter>
Mat4<S> quaternion_covariance_of(const Filter& f) {
  if constexpr (detail::HasQuaternionCovariance<Filter>::value) {
    return f.quaternion_covariance();
  } else {
    return f.covariance().template topLeftCorner<4, 4>();
  }
}

// The running means behind a joint's adapted model error (ConstraintSettings::adapt_time_s).
template <class S>
struct ConstraintAdaptation {
  S mean_error2 = S(0);    // of the rows' squared violations
  S mean_variance = S(0);  // of the rows' variances in the estimate, h P h^T

  // What the rows' violations show beyond the estimate's own uncertainty: the model's error.
  S model_variance() const {
    const S excess = mean_error2 - mean_variance;
    return excess > S(0) ? excess : S(0);
  }
  // One frame's rows, weighted by alpha = frame period / time constant (at most 1).
  void add(const ConstraintInnovation<S>& seen, S alpha) {
    mean_error2 += alpha * (seen.error2 - mean_error2);
    mean_variance += alpha * (seen.variance - mean_variance);
  }
};

// Whether a joint has any row on the output: a ball joint has none unless its ranges are on (the
// unit-norm row is moot there, the output is normalised anyway).
template <class S>
bool has_output_rows(const JointAxes<S>& j, const ConstraintWeights<S>& c) {
  if (j.allowed_count < 3) return c.dof || c.range;
  return c.range && c.ball_joint_ranges;
}

// The published quaternion of a posterior (q, P_qq) under its joint's constraints; with the
// adaptation on, `adaptation` supplies the model error and learns this frame's rows (period_s:
// the frame period). Unit norm.
template <class S>
Quat<S> constrained_output(const Quat<S>& q, const Mat4<S>& p_qq, const JointAxes<S>& j,
                           const ConstraintWeights<S>& c, S period_s,
                           ConstraintAdaptation<S>* adaptation) {
  QuaternionPosterior<S> posterior(q, p_qq);
  ConstraintWeights<S> rows = c;
  rows.rate = false;
  rows.unit_norm = false;
  if (!(c.adapt_rate > S(0)) || adaptation == nullptr) {
    apply_joint_constraints(posterior, j, rows);
    return normalized(posterior.quaternion());
  }
  ConstraintInnovation<S> seen;
  apply_joint_constraints(posterior, j, rows, adaptation->model_variance(), &seen);
  S alpha = period_s * c.adapt_rate;
  if (alpha > S(1)) alpha = S(1);
  adaptation->add(seen, alpha);
  return normalized(posterior.quaternion());
}

}  // namespace suitkf

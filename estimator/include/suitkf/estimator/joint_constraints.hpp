// Kinematic constraints as pseudo-measurements (METHOD.md 2.4, eqs 14-20). The joint may rotate
// freely in the model; each constraint is an extra, very certain measurement whose target is 0,
// applied to the segment's own rotation filter after its measurement update (the others held
// constant, as everywhere in the hierarchy):
//   DOF:        E = weight * (w . v) for each forbidden direction v (perpendicular to every allowed
//               axis), w the rotation vector of q_parent_segment (rotation_vector.hpp);
//   range:      E = weight * max{0, min_i - w.n_i, w.n_i - max_i} about each allowed axis n_i;
//   rate DOF:   E = weight * (Omega . v), and rate limit E = max{0, |Omega . n_i| - max_rate};
//   unit norm:  E = q^T q - 1.
// Jacobians: dE/dq = weight * v^T dw/dq (DOF), weight * a^T dw/dq with a = +n_i above the range,
// -n_i below, 0 inside (range); dE/dOmega = weight * v^T (rate DOF), sign(Omega.n_i) n_i^T (rate
// limit); dE/dq = 2 q^T (unit norm). tests/estimator/joint_constraints_test.cpp checks each against
// central finite differences of E, on both sides of every range limit.
#pragma once

#include <cstdint>
#include <type_traits>

#include "suitkf/estimator/body_model.hpp"
#include "suitkf/estimator/rotation_model.hpp"
#include "suitkf/estimator/rotation_vector.hpp"

namespace suitkf {

// The runtime knobs of the constraints of one joint (the motion resolution of METHOD.md 3.1):
// each constraint is switchable, with its weight (the length of v) and its uncertainty (the
// variance of the pseudo-measurement). Defaults: strong, near-hard constraints.
struct ConstraintSettings {
  bool dof = true;
  bool range = true;
  // Ranges of 3-DOF (ball) joints too. Components of a ball joint's rotation vector are not its
  // anatomical angles, and clipping a parent moves its error into its children's parent-relative
  // measurements, which costs accuracy on noisy input (docs/results.md); on by default so that no
  // joint leaves its range, switchable for accuracy.
  bool ball_joint_ranges = true;
  // Angular-velocity constraints: off by default (measured to cost accuracy on the CMU clips;
  // docs/results.md); the limits of the default joint tables are far above captured motion.
  bool rate = false;
  bool unit_norm = true;
  float weight = 1.0f;             // paper table 1: 0.1 ... 2.0
  float uncertainty = 1e-5f;       // rad^2, DOF and range pseudo-measurements
  float rate_uncertainty = 1e-2f;  // (rad/s)^2
  // Loose on purpose: the state is renormalised after the constraints anyway, and a stiff norm
  // pseudo-measurement collapses the covariance along q, which on the CMU walk changed the clean
  // input by 13 deg RMS at 1e-6 against 2.6 deg at 1e-2 (docs/results.md).
  float unit_norm_uncertainty = 1e-2f;
  // Consistency gate on each joint-angle row (0: off, every row applied as the paper does). A
  // row's violation E is tested against its variance in the estimate, s = h P h^T + uncertainty:
  // up to `gate` standard deviations the row is applied in full, beyond it the correction fades
  // out linearly and is gone at twice `gate`. A violation the estimate's own uncertainty cannot
  // explain says the body model is wrong there (an axis of another subject, a joint past its
  // table), and the constraint yields instead of dragging the joint (a redescending influence
  // function, Hampel et al., "Robust Statistics", 1986, ch. 2.6).
  float gate = 0.0f;
  // Time constant (s) of the DOF and range rows' adaptation to the wearer (0: off; with the
  // constraints on the output only). The filter keeps running means of the rows' squared violations
  // E^2 and of their variances in the estimate s: where the body model holds, E^2 averages s; what
  // it averages beyond is the model's error b^2 = mean(E^2) - mean(s), a subject's knee axis off
  // the table's, which then becomes the rows' uncertainty, so that each removes the share s / (s +
  // b^2) of its violation (the least-squares share for a violation of variance b^2), all of it
  // where the model is right and little where it is not. Covariance matching: R. K. Mehra, "On the
  // identification of variances and adaptive Kalman filtering", IEEE Trans. Automatic Control
  // 15(2), 1970. A quarter of a second follows a joint's angle through a stride.
  float adapt_time_s = 0.0f;
  // The two-axis DOF row linearised with its band held at the current angles
  // (two_axis_dof_constraint_held_band): its correction removes the off-plane rotation and leaves
  // the two allowed angles alone. The exact Jacobian also widens the band, turning the joint about
  // its allowed axes, which on a joint whose axes are off the table's moves the real motion.
  bool two_axis_hold_band = false;
  // With the constraints on the output: a joint whose parent is sensed, has no rows of its own
  // and no other child shares its correction with that parent, in the ratio of their variances
  // (SkeletonFilter::share_with_parent). The disagreement a hinge row removes is both sensors'
  // noise; putting all of it on the child moves the parent's noise into the child's orientation.
  bool share_with_parent = false;
  // The DOF row of a two-axis joint on its table's axes. False: only once its axes were measured
  // on the wearer (firmware::Estimation: SetJointAxis, a stored calibration). A hinge's axis is
  // well defined; an ankle's or a wrist's plane is not: the ankle complex turns about oblique
  // talocrural and subtalar axes that differ by tens of degrees between people (Inman, "The
  // Joints of the Ankle", 1976), and CMU's skeleton forbids another axis than the suit's table
  // (docs/results.md, the device path, session 9). The ranges stay on either way.
  bool table_two_axis_dof = true;
};

// What the DOF and range rows of one joint met in the estimate before they acted: their squared
// violations and their variances h P h^T, summed over the rows.
template <class S>
struct ConstraintInnovation {
  S error2 = S(0);
  S variance = S(0);
};

// A joint's axes in the scalar of the filter, derived once from its JointSpec.
template <class S>
struct JointAxes {
  int allowed_count = 3;
  int forbidden_count = 0;
  Vec3<S> allowed[3];
  Vec3<S> forbidden[2];
  S min_angle[3];
  S max_angle[3];
  S max_rate = S(0);  // 0: no limit
};

namespace detail {
inline void cross(const float a[3], const float b[3], float out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}
inline void normalise(float v[3]) {
  const float n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int i = 0; i < 3; ++i) v[i] /= n;
}
}  // namespace detail

// Forbidden directions: for a hinge about n, two unit vectors perpendicular to n (and to each
// other); for two allowed axes, their cross product. Computed in float at configuration time.
template <class S>
JointAxes<S> joint_axes(const JointSpec& spec) {
  JointAxes<S> j;
  j.allowed_count = spec.dof;
  float forbidden[2][3] = {};
  if (spec.dof == 2) {
    detail::cross(spec.axes[0], spec.axes[1], forbidden[0]);
    detail::normalise(forbidden[0]);
    j.forbidden_count = 1;
  } else if (spec.dof == 1) {
    const float* n = spec.axes[0];
    // Any vector not parallel to n, crossed with it.
    const float helper[3] = {std::fabs(n[0]) < 0.9f ? 1.0f : 0.0f,
                             std::fabs(n[0]) < 0.9f ? 0.0f : 1.0f, 0.0f};
    detail::cross(n, helper, forbidden[0]);
    detail::normalise(forbidden[0]);
    detail::cross(n, forbidden[0], forbidden[1]);
    detail::normalise(forbidden[1]);
    j.forbidden_count = 2;
  }
  for (int a = 0; a < 3; ++a) {
    j.allowed[a] = Vec3<S>(S(spec.axes[a][0]), S(spec.axes[a][1]), S(spec.axes[a][2]));
    j.min_angle[a] = S(spec.min_angle_rad[a]);
    j.max_angle[a] = S(spec.max_angle_rad[a]);
  }
  for (int f = 0; f < 2; ++f)
    j.forbidden[f] = Vec3<S>(S(forbidden[f][0]), S(forbidden[f][1]), S(forbidden[f][2]));
  j.max_rate = S(spec.max_rate_rad_s);
  return j;
}

// The constraint settings in the filter's scalar.
template <class S>
struct ConstraintWeights {
  bool dof = true, range = true, ball_joint_ranges = false, rate = true, unit_norm = true;
  S weight = S(1);
  S uncertainty = S(0);
  S rate_uncertainty = S(0);
  S unit_norm_uncertainty = S(0);
  S gate = S(0);        // 0: off
  S adapt_rate = S(0);  // 1 / adapt_time_s, 1/s (0: off)
  bool two_axis_hold_band = false;
  bool share_with_parent = false;
};

template <class S>
ConstraintWeights<S> constraint_weights(const ConstraintSettings& c) {
  ConstraintWeights<S> w;
  w.dof = c.dof;
  w.range = c.range;
  w.ball_joint_ranges = c.ball_joint_ranges;
  w.rate = c.rate;
  w.unit_norm = c.unit_norm;
  w.weight = S(c.weight);
  w.uncertainty = S(c.uncertainty);
  w.rate_uncertainty = S(c.rate_uncertainty);
  w.unit_norm_uncertainty = S(c.unit_norm_uncertainty);
  w.gate = S(c.gate);
  w.adapt_rate = c.adapt_time_s > 0.0f ? S(1.0f / c.adapt_time_s) : S(0);
  w.two_axis_hold_band = c.two_axis_hold_band;
  w.share_with_parent = c.share_with_parent;
  return w;
}

// One scalar constraint: its value E (target 0) and dE/d[q; Omega] (7 entries).
template <class S>
struct ConstraintRow {
  S error;
  Vec7<S> jacobian;
};

template <class S>
ConstraintRow<S> dof_constraint(const Quat<S>& q, const Vec3<S>& v, S weight) {
  const RotationVector<S> rv = rotation_vector_with_jacobian(q);
  ConstraintRow<S> row;
  row.error = weight * rv.w.dot(v);
  row.jacobian.setZero();
  row.jacobian.template head<4>() = (weight * v.transpose() * rv.dw_dq).transpose();
  return row;
}

// The DOF constraint of a 2-DOF joint with allowed axes n1, n2 and v = n1 x n2: a rotation made
// of turns a about n1 and b about n2 (in either order) has, by the Baker-Campbell-Hausdorff
// series, the off-plane rotation-vector component w.v = +-ab/2 + O(3), so a stiff w.v = 0 would
// fight real two-axis motion (the CMU ankles reach 5.6 deg of it, the thumbs 14). The error is the
// excess over that band: E = weight * sign(w.v) * max{0, |w.v| - |ab|/2}, a = w.n1, b = w.n2.
template <class S>
ConstraintRow<S> two_axis_dof_constraint(const Quat<S>& q, const Vec3<S>& n1, const Vec3<S>& n2,
                                         const Vec3<S>& v, S weight) {
  const RotationVector<S> rv = rotation_vector_with_jacobian(q);
  const S off = rv.w.dot(v), a = rv.w.dot(n1), b = rv.w.dot(n2);
  const S band = math::abs(a * b) / S(2);
  ConstraintRow<S> row;
  row.jacobian.setZero();
  row.error = S(0);
  if (!(math::abs(off) > band)) return row;
  const S sign_off = off < S(0) ? S(-1) : S(1);
  const S sign_ab = (a * b) < S(0) ? S(-1) : S(1);
  row.error = weight * sign_off * (math::abs(off) - band);
  // d/dw of sign(off)(|off| - |ab|/2) = v - sign(off) sign(ab) (b n1 + a n2) / 2.
  const Vec3<S> g = v - (n1 * b + n2 * a) * (sign_off * sign_ab / S(2));
  row.jacobian.template head<4>() = (weight * g.transpose() * rv.dw_dq).transpose();
  return row;
}

// The same error with the band |ab|/2 held at the current angles a, b: E = weight sign(w.v)
// (|w.v| - band), dE/dq = weight v^T dw/dq, the gradient of the off-plane angle alone.
template <class S>
ConstraintRow<S> two_axis_dof_constraint_held_band(const Quat<S>& q, const Vec3<S>& n1,
                                                   const Vec3<S>& n2, const Vec3<S>& v, S weight) {
  const RotationVector<S> rv = rotation_vector_with_jacobian(q);
  const S off = rv.w.dot(v);
  const S band = math::abs(rv.w.dot(n1) * rv.w.dot(n2)) / S(2);
  ConstraintRow<S> row;
  row.jacobian.setZero();
  row.error = S(0);
  if (!(math::abs(off) > band)) return row;
  row.error = weight * (off < S(0) ? band - math::abs(off) : math::abs(off) - band);
  row.jacobian.template head<4>() = (weight * v.transpose() * rv.dw_dq).transpose();
  return row;
}

// Zero jacobian and error inside the range (a = 0 there).
template <class S>
ConstraintRow<S> range_constraint(const Quat<S>& q, const Vec3<S>& n, S min_angle, S max_angle,
                                  S weight) {
  const RotationVector<S> rv = rotation_vector_with_jacobian(q);
  const S angle = rv.w.dot(n);
  ConstraintRow<S> row;
  row.jacobian.setZero();
  row.error = S(0);
  if (angle > max_angle) {
    row.error = weight * (angle - max_angle);
    row.jacobian.template head<4>() = (weight * n.transpose() * rv.dw_dq).transpose();
  } else if (angle < min_angle) {
    row.error = weight * (min_angle - angle);
    row.jacobian.template head<4>() = (-weight * n.transpose() * rv.dw_dq).transpose();
  }
  return row;
}

template <class S>
ConstraintRow<S> rate_dof_constraint(const Vec3<S>& v, S weight) {
  ConstraintRow<S> row;
  row.jacobian.setZero();
  row.jacobian.template tail<3>() = weight * v;
  row.error = S(0);  // filled by the caller from the state (linear in Omega)
  return row;
}

template <class S>
ConstraintRow<S> unit_norm_constraint(const Quat<S>& q) {
  ConstraintRow<S> row;
  row.error = q.squaredNorm() - S(1);
  row.jacobian.setZero();
  row.jacobian.template head<4>() = S(2) * q;
  return row;
}

}  // namespace suitkf

namespace suitkf {

namespace detail {
template <class F, class = void>
struct HasConstrainQuaternion : std::false_type {};
template <class F>
struct HasConstrainQuaternion<F, std::void_t<decltype(&F::constrain_quaternion)>> : std::true_type {
};

// A row on the quaternion alone (zero rate part): through the filter's constrain_quaternion where
// it has one (RotationFilter: no 7-entry row, no check of its rate part), else as a row.
template <class S, class Filter>
void constrain_quaternion_row(Filter& f, const Quat<S>& dE_dq, S error, S variance) {
  if constexpr (HasConstrainQuaternion<Filter>::value) {
    f.constrain_quaternion(dE_dq, error, variance);
  } else {
    ConstraintRow<S> row;
    row.error = error;
    row.jacobian.setZero();
    row.jacobian.template head<4>() = dE_dq;
    f.constrain(row, variance);
  }
}

template <class F, class = void>
struct HasQuaternionRowVariance : std::false_type {};
template <class F>
struct HasQuaternionRowVariance<F, std::void_t<decltype(&F::quaternion_row_variance)>>
    : std::true_type {};

// h P_qq h^T of a row on the quaternion: the variance of the constrained quantity in the estimate.
template <class S, class Filter>
S quaternion_row_variance(const Filter& f, const Quat<S>& h) {
  if constexpr (HasQuaternionRowVariance<Filter>::value) {
    return f.quaternion_row_variance(h);
  } else {
    const auto p = f.covariance();
    return h.dot(p.template topLeftCorner<4, 4>() * h);
  }
}

// The share of a row's correction that the consistency gate lets through (ConstraintSettings::
// gate): 1 while E^2 <= gate^2 s, then 2 - |E| / (gate sqrt(s)) down to 0 at twice the gate.
template <class S>
S gate_share(S error, S row_variance, S gate) {
  if (!(gate > S(0))) return S(1);
  const S e2 = error * error;
  const S limit2 = gate * gate * row_variance;
  if (!(e2 > limit2)) return S(1);
  if (!(e2 < S(4) * limit2)) return S(0);
  return S(2) - math::abs(error) / (gate * math::sqrt(row_variance));
}
}  // namespace detail

// Applies every enabled constraint of one joint to its segment's filter, one scalar
// pseudo-measurement at a time, re-linearising at the state each leaves behind. Filter is
// RotationFilter<S> (anything with quaternion(), rate() and constrain(row, variance); a
// constrain_quaternion(dE_dq, error, variance) is used where it exists).
// The range and band checks use the rotation vector alone, computed once per state: inside every
// range (the common case) no Jacobian is formed, and a constraint that is not active leaves the
// state, and so the rotation vector, as it was. Same updates as evaluating each row function.
// model_variance is added to the DOF and range rows' uncertainty (the adapted model error); what
// those rows met goes to *seen where given.
template <class S, class Filter>
void apply_joint_constraints(Filter& f, const JointAxes<S>& j, const ConstraintWeights<S>& c,
                             S model_variance = S(0), ConstraintInnovation<S>* seen = nullptr) {
  Vec3<S> w;
  bool w_current = false;  // w is the rotation vector of f's quaternion
  const auto current_w = [&]() -> const Vec3<S>& {
    if (!w_current) {
      w = rotation_vector(f.quaternion());
      w_current = true;
    }
    return w;
  };
  // The joint-angle rows have no rate part; each passes the consistency gate first.
  const auto apply = [&](const ConstraintRow<S>& row, S variance, bool adapted = false) {
    const Quat<S> h = row.jacobian.template head<4>();
    S error = row.error;
    if (c.gate > S(0) || (adapted && seen != nullptr)) {
      const S in_estimate = detail::quaternion_row_variance<S>(f, h);
      if (adapted && seen != nullptr) {
        seen->error2 += error * error;
        seen->variance += in_estimate;
      }
      const S share = detail::gate_share(error, in_estimate + variance, c.gate);
      if (share == S(0)) return;
      error *= share;
    }
    detail::constrain_quaternion_row<S>(f, h, error, variance);
    w_current = false;
  };
  if (c.dof && j.allowed_count == 2) {
    const Vec3<S>& w0 = current_w();
    const S off = w0.dot(j.forbidden[0]);
    const S band = math::abs(w0.dot(j.allowed[0]) * w0.dot(j.allowed[1])) / S(2);
    if (math::abs(off) > band) {
      const ConstraintRow<S> row =
          c.two_axis_hold_band
              ? two_axis_dof_constraint_held_band(f.quaternion(), j.allowed[0], j.allowed[1],
                                                  j.forbidden[0], c.weight)
              : two_axis_dof_constraint(f.quaternion(), j.allowed[0], j.allowed[1], j.forbidden[0],
                                        c.weight);
      if (row.error != S(0)) apply(row, c.uncertainty + model_variance, true);
    }
  } else if (c.dof) {
    for (int k = 0; k < j.forbidden_count; ++k)
      apply(dof_constraint(f.quaternion(), j.forbidden[k], c.weight),
            c.uncertainty + model_variance, true);
  }
  if (c.range && (j.allowed_count < 3 || c.ball_joint_ranges)) {
    for (int a = 0; a < j.allowed_count; ++a) {
      const S angle = current_w().dot(j.allowed[a]);
      if (!(angle > j.max_angle[a]) && !(angle < j.min_angle[a])) continue;
      const ConstraintRow<S> row =
          range_constraint(f.quaternion(), j.allowed[a], j.min_angle[a], j.max_angle[a], c.weight);
      if (row.error > S(0)) apply(row, c.uncertainty + model_variance, true);
    }
  }
  if (c.rate) {
    for (int k = 0; k < j.forbidden_count; ++k) {
      ConstraintRow<S> row = rate_dof_constraint(j.forbidden[k], c.weight);
      row.error = row.jacobian.template tail<3>().dot(f.rate());
      f.constrain(row, c.rate_uncertainty);
    }
    if (j.max_rate > S(0)) {
      for (int a = 0; a < j.allowed_count; ++a) {
        const S r = f.rate().dot(j.allowed[a]);
        const S over = math::abs(r) - j.max_rate;
        if (!(over > S(0))) continue;
        ConstraintRow<S> row;
        row.jacobian.setZero();
        row.jacobian.template tail<3>() = r > S(0) ? j.allowed[a] : Vec3<S>(-j.allowed[a]);
        row.error = over;
        f.constrain(row, c.rate_uncertainty);
      }
    }
  }
  // E = q^T q - 1, dE/dq = 2 q^T (unit_norm_constraint), a row without rate part.
  if (c.unit_norm) {
    const Quat<S> q = f.quaternion();
    detail::constrain_quaternion_row<S>(f, Quat<S>(S(2) * q), q.squaredNorm() - S(1),
                                        c.unit_norm_uncertainty);
  }
}

}  // namespace suitkf

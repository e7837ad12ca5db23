// The reference of a segment's parent-relative measurement when the parent's own sample of the
// frame is at hand (FilterSettings::parent_reference_blend): the blend of the parent's estimate
// and sample that leaves the least error in the child's joint angle, and the variance it carries.
//
// Small-angle model, per quaternion component. The parent's prior global orientation has an error
// e of variance P (the parent's prior), low-passed and so correlated from frame to frame; its
// sample an error n of variance r_p, white. A reference v m + (1 - v) prior has the error
// v n + (1 - v) e. The child's constant-velocity filter passes a share k of the variance of white
// measurement noise into its estimate but tracks a slow error whole, so the joint angle is left
// with k (r_c + v^2 r_p) + (1 - v)^2 P, least at v = P / (P + k r_p): the sample (v = 1) when the
// parent's estimate is poor, the estimate (v = 0) when it is exact. The parent's posterior already
// holds its gain K_p of the sample, posterior = (1 - K_p) prior + K_p m, so the same reference is
// (1 - w) posterior + w m with w = (v - K_p) / (1 - K_p).
#pragma once

#include "suitkf/estimator/quaternion.hpp"

namespace suitkf {

// Share of a white measurement noise's variance that a steady-state constant-velocity filter of
// position gain alpha passes into its position estimate, with the rate gain of the steady-state
// Kalman filter, beta = alpha^2 / (2 - alpha) (Kalata 1984): the alpha-beta filter's noise
// variance reduction ratio (2 alpha^2 + 2 beta - 3 alpha beta) / (alpha (4 - 2 alpha - beta)).
template <class S>
S constant_velocity_noise_ratio(S alpha) {
  if (!(alpha > S(0))) return S(0);
  if (!(alpha < S(1))) return S(1);
  const S beta = alpha * alpha / (S(2) - alpha);
  return (S(2) * alpha * alpha + S(2) * beta - S(3) * alpha * beta) /
         (alpha * (S(4) - S(2) * alpha - beta));
}

// What the parent hands its children for this frame: its accepted sample, the variance of its
// quaternion state before the update (per component) and the gain it gave the sample (1 for a
// fresh start, whose posterior is the sample).
template <class S>
struct ParentSample {
  Quat<S> q_world;
  S prior_variance;
  S gain;
};

template <class S>
struct ParentReference {
  Quat<S> q_world;  // what the child's measurement is taken against
  S variance;       // the child's measurement variance, its own uncertainty included
  S sample_weight;  // v above: the sample's share of the reference against the parent's prior
};

// The blend for a child of prior quaternion variance `child_prior_variance` and uncertainty
// `child_uncertainty`, whose parent (estimate `parent_estimate`, its posterior of this frame) has
// sample uncertainty `parent_uncertainty`. With no spread to go on (a zero variance on both sides)
// it is the parent's sample, the plain parent_sample_reference.
template <class S>
ParentReference<S> blended_parent_reference(const Quat<S>& parent_estimate,
                                            const ParentSample<S>& parent, S parent_uncertainty,
                                            S child_prior_variance, S child_uncertainty) {
  const S r_sample = child_uncertainty + parent_uncertainty;  // the child's variance at v = 1
  const S denominator_c = child_prior_variance + r_sample;
  const S child_gain = denominator_c > S(0) ? child_prior_variance / denominator_c : S(0);
  const S k = constant_velocity_noise_ratio(child_gain);
  const S p = parent.prior_variance;
  const S denominator_v = p + k * parent_uncertainty;
  ParentReference<S> out;
  out.sample_weight = denominator_v > S(0) && parent.gain < S(1) ? p / denominator_v : S(1);
  const S v = out.sample_weight;
  S w = parent.gain < S(1) ? (v - parent.gain) / (S(1) - parent.gain) : S(1);
  w = w < S(0) ? S(0) : (w > S(1) ? S(1) : w);
  const Quat<S> estimate = nearest_sign(parent_estimate, parent.q_world);
  out.q_world = normalized(Quat<S>(estimate * (S(1) - w) + parent.q_world * w));
  out.variance = child_uncertainty + v * v * parent_uncertainty + (S(1) - v) * (S(1) - v) * p;
  return out;
}

}  // namespace suitkf

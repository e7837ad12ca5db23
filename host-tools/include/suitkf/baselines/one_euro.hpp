// The One Euro filter (G. Casiez, N. Roussel, D. Vogel, "1 Euro Filter: A Simple Speed-based
// Low-pass Filter for Noisy Input in Interactive Systems", CHI 2012) on a segment's orientation.
//
// The paper's filter on a scalar x, at rate 1/Te:
//   dx_i   = (x_i - x_{i-1}) / Te                      the raw derivative (its reference code
//                                                      differences the raw samples)
//   edx_i  = edx_{i-1} + alpha(d_cutoff) (dx_i - edx_{i-1})
//   fc_i   = min_cutoff + beta |edx_i|                 the cutoff rises with speed
//   x^_i   = x^_{i-1} + alpha(fc_i) (x_i - x^_{i-1})
//   alpha(fc) = 1 / (1 + tau / Te), tau = 1 / (2 pi fc)
// On a quaternion the differences are rotation vectors (tangent space): dx is the angular
// velocity between consecutive raw samples (rad/s) and the output step is
// x^_i = slerp(x^_{i-1}, x_i, alpha(fc_i)), the same first-order low-pass along the arc.
#pragma once

#include "suitkf/baselines/orientation_filter.hpp"

namespace suitkf::baselines {

struct OneEuroParams {
  // The authors' starting point (the paper's tuning procedure): beta 0 and a middle-ground
  // minimum cutoff of 1 Hz, the derivative's cutoff fixed at 1 Hz.
  double min_cutoff_hz = 1.0;
  double beta = 0.0;  // Hz per rad/s: how fast the cutoff rises with angular speed
  double d_cutoff_hz = 1.0;
};

// The smoothing factor of a first-order low-pass with cutoff `cutoff_hz` sampled at `rate_hz`.
double smoothing_factor(double cutoff_hz, double rate_hz);

// One segment's filter state, stepped sample by sample.
class OneEuroQuat {
 public:
  explicit OneEuroQuat(const OneEuroParams& p) : p_(p) {}
  Quat<double> step(const Quat<double>& q, double rate_hz);
  double last_cutoff_hz() const { return cutoff_hz_; }
  double speed_estimate_rad_s() const { return speed_.norm(); }

 private:
  OneEuroParams p_;
  bool started_ = false;
  Quat<double> raw_prev_ = quat_identity<double>(), out_ = quat_identity<double>();
  Vec3<double> speed_ = Vec3<double>::Zero();  // edx, rad/s
  double cutoff_hz_ = 0;
};

class OneEuroFilter : public OrientationFilter {
 public:
  explicit OneEuroFilter(const OneEuroParams& p) : p_(p) {}
  std::string name() const override { return "One Euro"; }
  bool causal() const override { return true; }
  Status run(const OrientationTrack& in, OrientationTrack* out) const override;
  const OneEuroParams& params() const { return p_; }

 private:
  OneEuroParams p_;
};

}  // namespace suitkf::baselines

// Exponential smoothing on the sphere, the filter most game and VR pipelines use:
// q_out_i = slerp(q_out_{i-1}, q_in_i, alpha). After a step in the input the remaining angle
// decays geometrically, by (1 - alpha) per sample.
#pragma once

#include "suitkf/baselines/orientation_filter.hpp"

namespace suitkf::baselines {

class SlerpSmoother {
 public:
  explicit SlerpSmoother(double alpha) : alpha_(alpha) {}
  Quat<double> step(const Quat<double>& q);

 private:
  double alpha_;
  bool started_ = false;
  Quat<double> out_ = quat_identity<double>();
};

class SlerpFilter : public OrientationFilter {
 public:
  explicit SlerpFilter(double alpha) : alpha_(alpha) {}
  std::string name() const override { return "SLERP smoothing"; }
  bool causal() const override { return true; }
  Status run(const OrientationTrack& in, OrientationTrack* out) const override;  // alpha in (0, 1]
  double alpha() const { return alpha_; }

 private:
  double alpha_;
};

}  // namespace suitkf::baselines

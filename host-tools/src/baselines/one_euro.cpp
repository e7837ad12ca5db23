#include "suitkf/baselines/one_euro.hpp"

#include <cmath>

#include "suitkf/baselines/quat_ops.hpp"

namespace suitkf::baselines {

double smoothing_factor(double cutoff_hz, double rate_hz) {
  const double tau = 1.0 / (2.0 * M_PI * cutoff_hz), te = 1.0 / rate_hz;
  return 1.0 / (1.0 + tau / te);
}

Quat<double> OneEuroQuat::step(const Quat<double>& q_in, double rate_hz) {
  const Quat<double> q = nearest_sign(normalized(q_in), raw_prev_);
  if (!started_) {
    started_ = true;
    raw_prev_ = out_ = q;
    speed_.setZero();
    cutoff_hz_ = p_.min_cutoff_hz;
    return out_;
  }
  // The raw angular velocity between consecutive samples (the paper's dx), then its low-pass.
  const Vec3<double> dx = log_map(multiply(conjugate(raw_prev_), q)) * rate_hz;
  speed_ += smoothing_factor(p_.d_cutoff_hz, rate_hz) * (dx - speed_);
  cutoff_hz_ = p_.min_cutoff_hz + p_.beta * speed_.norm();
  out_ = slerp(out_, q, smoothing_factor(cutoff_hz_, rate_hz));
  raw_prev_ = q;
  return out_;
}

Status OneEuroFilter::run(const OrientationTrack& in, OrientationTrack* out) const {
  Status st = check_track(in);
  if (st != Status::kOk) return st;
  if (!(p_.min_cutoff_hz > 0) || !(p_.d_cutoff_hz > 0) || !(p_.beta >= 0))
    return Status::kBadArgument;
  *out = output_like(in);
  for (int s = 0; s < in.segment_count; ++s) {
    OneEuroQuat f(p_);
    Quat<double> last = quat_identity<double>();
    for (int t = 0; t < in.frame_count(); ++t) {
      if (in.has(t, s)) last = f.step(in.at(t, s), in.rate_hz);  // a gap holds the output
      out->at(t, s) = last;
    }
  }
  return Status::kOk;
}

}  // namespace suitkf::baselines

#include "suitkf/baselines/slerp_smoother.hpp"

#include "suitkf/baselines/quat_ops.hpp"

namespace suitkf::baselines {

Quat<double> SlerpSmoother::step(const Quat<double>& q) {
  if (!started_) {
    started_ = true;
    out_ = normalized(q);
    return out_;
  }
  out_ = slerp(out_, normalized(q), alpha_);
  return out_;
}

Status SlerpFilter::run(const OrientationTrack& in, OrientationTrack* out) const {
  const Status st = check_track(in);
  if (st != Status::kOk) return st;
  if (!(alpha_ > 0 && alpha_ <= 1)) return Status::kBadArgument;
  *out = output_like(in);
  for (int s = 0; s < in.segment_count; ++s) {
    SlerpSmoother f(alpha_);
    Quat<double> last = quat_identity<double>();
    for (int t = 0; t < in.frame_count(); ++t) {
      if (in.has(t, s)) last = f.step(in.at(t, s));
      out->at(t, s) = last;
    }
  }
  return Status::kOk;
}

}  // namespace suitkf::baselines

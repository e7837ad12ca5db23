#include "suitkf/baselines/orientation_filter.hpp"

#include <cmath>

namespace suitkf::baselines {

Status check_track(const OrientationTrack& t) {
  if (t.segment_count <= 0 || !(t.rate_hz > 0) || t.q_world.size() % size_t(t.segment_count))
    return Status::kBadArgument;
  if (!t.present.empty() && t.present.size() != t.q_world.size()) return Status::kBadArgument;
  if (!t.root_position_m.empty() && int(t.root_position_m.size()) != t.frame_count())
    return Status::kBadArgument;
  if (!t.rate_rad_s.empty() && t.rate_rad_s.size() != t.q_world.size()) return Status::kBadArgument;
  for (const Quat<double>& q : t.q_world)
    if (!q.allFinite()) return Status::kBadArgument;
  return Status::kOk;
}

OrientationTrack output_like(const OrientationTrack& in) {
  OrientationTrack out;
  out.segment_count = in.segment_count;
  out.rate_hz = in.rate_hz;
  out.q_world.assign(in.q_world.size(), quat_identity<double>());
  out.root_position_m = in.root_position_m;
  return out;
}

Status RawInput::run(const OrientationTrack& in, OrientationTrack* out) const {
  const Status st = check_track(in);
  if (st != Status::kOk) return st;
  *out = output_like(in);
  for (int s = 0; s < in.segment_count; ++s) {
    Quat<double> last = quat_identity<double>();
    for (int f = 0; f < in.frame_count(); ++f) {
      if (in.has(f, s)) last = normalized(in.at(f, s));
      out->at(f, s) = last;
    }
  }
  return Status::kOk;
}

}  // namespace suitkf::baselines

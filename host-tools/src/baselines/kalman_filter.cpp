#include "suitkf/baselines/kalman_filter.hpp"

#include <memory>

namespace suitkf::baselines {

Status KalmanFilter::run(const OrientationTrack& in, OrientationTrack* out) const {
  Status st = check_track(in);
  if (st != Status::kOk) return st;
  if (model_ == nullptr || in.segment_count != model_->count) return Status::kBadArgument;
  const int frames = in.frame_count();
  const bool contacts = !v_.contacts.points.empty();
  auto table = std::make_unique<ConstraintTable<double, kMaxSegments>>();
  if (v_.constraints || contacts) {
    ConstraintSettings c = v_.constraint_settings;
    if (!v_.constraints) c.dof = c.range = c.rate = c.unit_norm = false;
    st = table->configure(*model_, c);
    for (size_t p = 0; st == Status::kOk && p < v_.contacts.points.size(); ++p) {
      ContactSettings cs = v_.contacts.settings;
      cs.uncertainty_m2 = v_.contact_uncertainty_m2;
      st = table->add_contact_point(v_.contacts.points[p], cs);
    }
    if (st != Status::kOk) return st;
  }
  ConstraintTable<double, kMaxSegments>* constraints =
      (v_.constraints || contacts) ? table.get() : nullptr;
  std::vector<FrameInput<double, kMaxSegments>> input(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    for (int s = 0; s < in.segment_count; ++s) {
      input[f].sensors[s].q_world_sensor = in.at(f, s);
      input[f].sensors[s].flags = in.has(f, s) ? kHasOrientation : 0;
      if (v_.gyro && !in.rate_rad_s.empty() && in.has(f, s)) {
        input[f].sensors[s].rate_sensor_rad_s = in.rate_rad_s[in.index(f, s)];
        input[f].sensors[s].flags |= kHasRate;
      }
    }
    if (!in.root_position_m.empty()) {
      input[f].root_position_m = in.root_position_m[f];
      input[f].has_root_position = true;
    }
    input[f].contacts = f < int(v_.contacts.bits.size()) ? v_.contacts.bits[f] : 0;
  }
  edit::ClipRun run;
  FilterSettings settings = v_.settings;
  settings.rate_hz = float(in.rate_hz);
  if (v_.smoother) {
    st = edit::smooth_sequence_for_clip(*model_, settings, constraints, input, {}, &run);
    if (st == Status::kOk && contacts) {
      // As edit::run_filter_on_clip: a causal pass that follows the smoothed motion almost
      // exactly lets the contacts hold the legs too.
      for (int f = 0; f < frames; ++f) {
        for (int s = 0; s < in.segment_count; ++s)
          input[f].sensors[s].q_world_sensor = run.world(f, s);
        input[f].root_position_m = run.root_position_m[f];
        for (int s = 0; s < in.segment_count; ++s) input[f].sensors[s].flags = kHasOrientation;
      }
      // The smoothed motion has no outliers, and its follow pass no sensor noise to gate on.
      settings.outlier_gate = 0;
      settings.process_noise_rate = FilterSettings{}.process_noise_rate;
      settings.process_noise_speed_rad_s = 0;
      settings.measurement_uncertainty = edit::kFollowUncertainty;
      settings.position_uncertainty_m2 = edit::kFollowUncertainty;
      st = edit::run_causal<double>(*model_, settings, constraints, input, {}, &run, {});
    }
  } else {
    st = edit::run_causal<double>(*model_, settings, constraints, input, {}, &run, {});
  }
  if (st != Status::kOk) return st;
  *out = output_like(in);
  out->q_world = run.q_world_segment;
  if (!in.root_position_m.empty()) out->root_position_m = run.root_position_m;
  return Status::kOk;
}

}  // namespace suitkf::baselines

// Our filter behind the baselines' interface: the hierarchical Kalman filter (edit::run_causal)
// or the offline RTS smoother (edit::smooth_sequence_for_clip) over the track, on a body model,
// with the joint constraints on or off (the ablation) and optionally foot contacts. The track's
// q_world becomes each segment's sensor sample (mounting identity: the evaluation's sensors are
// mounted in the segment's axes), its root positions the root measurement.
#pragma once

#include <string>

#include "suitkf/baselines/orientation_filter.hpp"
#include "suitkf/edit/clip_filter.hpp"

namespace suitkf::baselines {

struct KalmanVariant {
  FilterSettings settings{};
  bool constraints = true;  // the body model's joint specs with constraint_settings
  ConstraintSettings constraint_settings{};
  bool smoother = false;
  bool gyro = false;            // fuse the track's rates (H = [0 I3]) where it has them
  edit::ClipContacts contacts;  // empty: no foot contact
  // The contact pseudo-measurements' variance (m^2), replacing the detector's.
  float contact_uncertainty_m2 = ContactSettings{}.uncertainty_m2;
};

class KalmanFilter : public OrientationFilter {
 public:
  // `model` must outlive the filter; its segments are the track's.
  KalmanFilter(const BodyModel<kMaxSegments>* model, KalmanVariant v, std::string name)
      : model_(model), v_(std::move(v)), name_(std::move(name)) {}
  std::string name() const override { return name_; }
  bool causal() const override { return !v_.smoother; }
  Status run(const OrientationTrack& in, OrientationTrack* out) const override;
  const KalmanVariant& variant() const { return v_; }

 private:
  const BodyModel<kMaxSegments>* model_;
  KalmanVariant v_;
  std::string name_;
};

}  // namespace suitkf::baselines

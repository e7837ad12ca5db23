// The settings every filter is run with: one factory per setting, grouped in families (one
// curve each). Internal to the evaluation.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "suitkf/baselines/kalman_filter.hpp"
#include "suitkf/baselines/orientation_filter.hpp"

namespace suitkf::evaluation {

enum class Family {
  kRaw,
  kOneEuroAuthors,
  kOneEuro,
  kSlerp,
  kButterworth,
  kOursUnconstrained,
  kOurs,
  kOursShipped,
  kOursGyro,
  kOursGyroUnconstrained,  // ablation: the gyro row with the joint constraints and contacts off
  kOursSampleOnly,         // ablation: the parent's sample as the reference, not blended
  kOursParentEstimate,     // ablation: the parent's estimate as the reference (the paper)
  kOursTableInFilter,      // ablation: the constraints in the filter on the tables' axes (before)
  kOursSmoother
};
const char* family_name(Family f);

// The body models a filter may run on: the skeleton with the joint tables' specs, and suitkf
// edit's default (edit::clip_constraint_defaults): each hinge and two-axis joint fitted to the
// input's own motion, with the constraint settings that go with it.
struct ClipModels {
  const BodyModel<kMaxSegments>* table = nullptr;
  const BodyModel<kMaxSegments>* fitted = nullptr;
  ConstraintSettings fitted_settings{};
};

using FilterFactory = std::function<std::unique_ptr<baselines::OrientationFilter>(
    const ClipModels& models, const edit::ClipContacts& contacts)>;

struct FilterSetting {
  Family family;
  std::string params;
  bool is_default = false;  // ours: the noise-derived setting (the equal-jitter reference)
  FilterFactory make;
};

// Every setting for sensors of `noise_deg` white noise and `gyro_noise_rad_s` gyro noise: the
// baselines' grids do not depend on it; ours is set from it as a user would from a datasheet
// (sensor_noise_settings), with a sweep of the uncertainty around it for the plot.
// `uncertainty_factor` (0: kNoiseUncertaintyFactor) replaces the factor of the noise-derived rows.
// For noise on the joints' rotations (`joint_noise`: an optical capture, which has no gyro)
// ours is set by joint_noise_settings and the gyro rows are left out.
std::vector<FilterSetting> filter_grid(double noise_deg, double gyro_noise_rad_s,
                                       float uncertainty_factor = 0, bool joint_noise = false);

// Ours (kOurs, kOursUnconstrained or kOursSmoother) with the shipped defaults (uncertainty
// 0.005, no gate): the real suit recording's sensors have no stated noise or calibration.
FilterSetting shipped_setting(Family family);

}  // namespace suitkf::evaluation

#include "filter_grid.hpp"

#include <cstdio>

#include "suitkf/baselines/butterworth.hpp"
#include "suitkf/baselines/one_euro.hpp"
#include "suitkf/baselines/slerp_smoother.hpp"
#include "suitkf/edit/clip_axis_fit.hpp"

namespace suitkf::evaluation {
namespace {

// The foot contacts' pseudo-measurement variance for the noise-derived rows, m^2: about the
// variance of the foot position that a degree or two of leg joint-angle error leaves (a 3 cm
// standard deviation), where the shipped 1e-6 (1 mm) pins the foot to an anchor taken from the
// noisy estimate at touchdown and forces the error into the leg's joint angles. Measured at
// 1 degree (docs/results.md): 1e-6 costs the legs 0.5 degrees of error; 1e-3 to 1e-2 the same.
constexpr float kNoisyContactUncertaintyM2 = 1e-3f;

std::string fmt(const char* f, double a, double b = 0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// The constraints a row of ours runs with: none (and no contacts), suitkf edit's default (on
// the output, the joints fitted to the input), or the paper's pseudo-measurements in the filter on
// the tables' axes (the ablation of what the bench ran before issue 16).
enum class Constraints { kOff, kEditDefault, kTableInFilter };

Constraints constraints_of(Family f) {
  switch (f) {
    case Family::kOursUnconstrained:
    case Family::kOursGyroUnconstrained:
      return Constraints::kOff;
    case Family::kOursTableInFilter:
      return Constraints::kTableInFilter;
    default:
      return Constraints::kEditDefault;
  }
}

FilterSetting ours(Family family, const FilterSettings& settings, const std::string& params,
                   bool is_default, float contact_uncertainty_m2 = kNoisyContactUncertaintyM2) {
  baselines::KalmanVariant v;
  v.contact_uncertainty_m2 = contact_uncertainty_m2;
  v.settings = settings;
  // As suitkf edit: the root position variance follows the uncertainty, 0.01 m^2 per unit.
  v.settings.position_uncertainty_m2 = settings.measurement_uncertainty * 0.01f;
  const Constraints mode = constraints_of(family);
  v.constraints = mode != Constraints::kOff;
  v.smoother = family == Family::kOursSmoother;
  v.gyro = family == Family::kOursGyro || family == Family::kOursGyroUnconstrained;
  if (mode == Constraints::kEditDefault) v.settings.constraint_stage = ConstraintStage::kOnOutput;
  if (mode == Constraints::kTableInFilter) v.settings.constraint_stage = ConstraintStage::kInFilter;
  const bool contacts = mode != Constraints::kOff;
  FilterSetting s{family, params, is_default, nullptr};
  s.make = [v, contacts, mode](const ClipModels& models, const edit::ClipContacts& c) {
    baselines::KalmanVariant with = v;
    if (contacts) with.contacts = c;
    const bool fitted = mode == Constraints::kEditDefault && models.fitted != nullptr;
    if (fitted) with.constraint_settings = models.fitted_settings;
    return std::make_unique<baselines::KalmanFilter>(fitted ? models.fitted : models.table, with,
                                                     "ours");
  };
  return s;
}

std::string describe(const FilterSettings& s) {
  std::string out = fmt("uncertainty %.3g, gate %g", s.measurement_uncertainty, s.outlier_gate);
  if (s.process_noise_speed_rad_s > 0)
    out += fmt(", Q %.3g x (1 + (|w| / %g rad/s)^2)", s.process_noise_rate,
               s.process_noise_speed_rad_s);
  if (s.parent_sample_reference)
    out += s.parent_reference_blend ? ", parent's sample blended with its estimate"
                                    : ", parent's sample";
  return out;
}

}  // namespace

const char* family_name(Family f) {
  switch (f) {
    case Family::kRaw:
      return "raw input";
    case Family::kOneEuroAuthors:
      return "One Euro, authors' start";
    case Family::kOneEuro:
      return "One Euro, tuned";
    case Family::kSlerp:
      return "SLERP smoothing";
    case Family::kButterworth:
      return "Butterworth filtfilt";
    case Family::kOursUnconstrained:
      return "ours, constraints off";
    case Family::kOurs:
      return "ours, causal";
    case Family::kOursShipped:
      return "ours, causal, shipped defaults";
    case Family::kOursGyro:
      return "ours, causal, with the sensors' gyro";
    case Family::kOursSmoother:
      return "ours, RTS smoother";
    case Family::kOursGyroUnconstrained:
      return "ours, with the gyro, constraints off";
    case Family::kOursSampleOnly:
      return "ours, parent's sample, no blend";
    case Family::kOursParentEstimate:
      return "ours, parent's estimate (the paper)";
    case Family::kOursTableInFilter:
      return "ours, constraints in the filter, tables' axes";
  }
  return "?";
}

FilterSetting shipped_setting(Family family) {
  return ours(family, FilterSettings{}, "shipped defaults: " + describe(FilterSettings{}), false,
              ContactSettings{}.uncertainty_m2);
}

std::vector<FilterSetting> filter_grid(double noise_deg, double gyro_noise_rad_s,
                                       float uncertainty_factor, bool joint_noise) {
  const bool with_gyro = !joint_noise;
  std::vector<FilterSetting> g;
  g.push_back({Family::kRaw, "-", false, [](const ClipModels&, const auto&) {
                 return std::make_unique<baselines::RawInput>();
               }});
  // The paper's starting point: beta 0, min cutoff 1 Hz, derivative cutoff 1 Hz.
  g.push_back({Family::kOneEuroAuthors, "min_cutoff 1 Hz, beta 0", false,
               [](const ClipModels&, const auto&) {
                 return std::make_unique<baselines::OneEuroFilter>(baselines::OneEuroParams{});
               }});
  for (double fc : {0.03, 0.05, 0.1, 0.2, 0.35, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0})
    for (double beta : {0.0, 0.1, 0.3, 1.0, 3.0}) {
      const baselines::OneEuroParams p{fc, beta, 1.0};
      g.push_back({Family::kOneEuro, fmt("min_cutoff %g Hz, beta %g", fc, beta), false,
                   [p](const ClipModels&, const auto&) {
                     return std::make_unique<baselines::OneEuroFilter>(p);
                   }});
    }
  for (double a : {0.004, 0.007, 0.012, 0.02, 0.04, 0.06, 0.1, 0.15, 0.2, 0.3, 0.45, 0.65, 0.85})
    g.push_back({Family::kSlerp, fmt("alpha %g", a), false, [a](const ClipModels&, const auto&) {
                   return std::make_unique<baselines::SlerpFilter>(a);
                 }});
  for (double fc : {0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 11.0, 15.0, 20.0, 30.0})
    g.push_back({Family::kButterworth, fmt("cutoff %g Hz", fc), false,
                 [fc](const ClipModels&, const auto&) {
                   return std::make_unique<baselines::ButterworthFilter>(fc);
                 }});
  // Ours from the sensors' stated noise, the same rule at every noise level.
  FilterSettings derived = joint_noise ? joint_noise_settings(float(noise_deg))
                                       : sensor_noise_settings(float(noise_deg));
  if (uncertainty_factor > 0)
    derived.measurement_uncertainty *= uncertainty_factor / kNoiseUncertaintyFactor;
  derived.gyro_noise_rad_s = float(gyro_noise_rad_s);
  const std::string d = "from the noise: " + describe(derived);
  g.push_back(ours(Family::kOursUnconstrained, derived, d, false));
  g.push_back(ours(Family::kOurs, derived, d, true));
  // Ablations of the relative measurement's reference (parent_reference.hpp); with the joints'
  // noise the parent's sample alone is the setting itself.
  FilterSettings sample_only = derived;
  sample_only.parent_reference_blend = false;
  if (!joint_noise)
    g.push_back(ours(Family::kOursSampleOnly, sample_only,
                     "from the noise: " + describe(sample_only), true));
  FilterSettings parent_estimate = derived;
  parent_estimate.parent_sample_reference = false;
  g.push_back(ours(Family::kOursParentEstimate, parent_estimate,
                   "from the noise: " + describe(parent_estimate), true));
  // The sweep for the plot and the front: the uncertainty from a tenth to 30 times the derived.
  for (float k : {0.1f, 0.3f, 3.0f, 10.0f, 30.0f}) {
    FilterSettings s = derived;
    s.measurement_uncertainty *= k;
    g.push_back(ours(Family::kOurs, s, describe(s), false));
  }
  g.push_back(ours(Family::kOursTableInFilter, derived, d, true));
  g.push_back(shipped_setting(Family::kOursShipped));
  // With the gyro the parent's estimate is far better than its sample: the gyro row takes the
  // relative measurement against the estimate (with the sample: 2.633 degrees at 3 degrees of
  // noise against 1.7, measured; with the blend of the two 2.345, its arms at
  // 3.0: the two-axis DOF rows widen their band where the gyro leaves the orientation a tiny gain,
  // docs/results.md).
  FilterSettings gyro = derived;
  gyro.parent_sample_reference = false;
  if (with_gyro) {
    g.push_back(ours(Family::kOursGyro, gyro, "from the noise: " + describe(gyro), true));
    g.push_back(
        ours(Family::kOursGyroUnconstrained, gyro, "from the noise: " + describe(gyro), true));
    // The candidates of the held-out choice (held_out_figures.hpp).
    for (float k : {0.3f, 3.0f}) {
      FilterSettings s = gyro;
      s.measurement_uncertainty *= k;
      g.push_back(ours(Family::kOursGyro, s, describe(s), false));
    }
  }
  g.push_back(ours(Family::kOursSmoother, derived, d, true));
  for (float k : {0.3f, 3.0f}) {
    FilterSettings s = derived;
    s.measurement_uncertainty *= k;
    g.push_back(ours(Family::kOursSmoother, s, describe(s), false));
  }
  return g;
}

}  // namespace suitkf::evaluation

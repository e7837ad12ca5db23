#include "filter_grid.hpp"

#include <cstdio>

#include "suitkf/baselines/butterworth.hpp"
#include "suitkf/baselines/one_euro.hpp"
#include "suitkf/baselines/slerp_smoother.hpp"

namespace suitkf::evaluation {
namespace {

std::string fmt(const char* f, double a, double b = 0) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

constexpr float kDefaultUncertainty = FilterSettings{}.measurement_uncertainty;

FilterSetting ours(Family family, float uncertainty) {
  baselines::KalmanVariant v;
  v.settings.measurement_uncertainty = uncertainty;
  // As suitkf edit: the root position variance follows the uncertainty, 0.01 m^2 per unit.
  v.settings.position_uncertainty_m2 = uncertainty * 0.01f;
  v.constraints = family != Family::kOursUnconstrained;
  v.smoother = family == Family::kOursSmoother;
  const bool contacts = family != Family::kOursUnconstrained;
  FilterSetting s{family, fmt("uncertainty %g", uncertainty), uncertainty == kDefaultUncertainty,
                  nullptr};
  s.make = [v, contacts](const BodyModel<kMaxSegments>* model, const edit::ClipContacts& c) {
    baselines::KalmanVariant with = v;
    if (contacts) with.contacts = c;
    return std::make_unique<baselines::KalmanFilter>(model, with, "ours");
  };
  return s;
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
    case Family::kOursSmoother:
      return "ours, RTS smoother";
  }
  return "?";
}

std::vector<FilterSetting> filter_grid() {
  std::vector<FilterSetting> g;
  g.push_back({Family::kRaw, "-", false,
               [](auto*, const auto&) { return std::make_unique<baselines::RawInput>(); }});
  // The paper's starting point: beta 0, min cutoff 1 Hz, derivative cutoff 1 Hz.
  g.push_back({Family::kOneEuroAuthors, "min_cutoff 1 Hz, beta 0", false, [](auto*, const auto&) {
                 return std::make_unique<baselines::OneEuroFilter>(baselines::OneEuroParams{});
               }});
  for (double fc : {0.1, 0.2, 0.35, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0})
    for (double beta : {0.0, 0.1, 0.3, 1.0, 3.0}) {
      const baselines::OneEuroParams p{fc, beta, 1.0};
      g.push_back(
          {Family::kOneEuro, fmt("min_cutoff %g Hz, beta %g", fc, beta), false,
           [p](auto*, const auto&) { return std::make_unique<baselines::OneEuroFilter>(p); }});
    }
  for (double a : {0.004, 0.007, 0.012, 0.02, 0.04, 0.06, 0.1, 0.15, 0.2, 0.3, 0.45, 0.65, 0.85})
    g.push_back({Family::kSlerp, fmt("alpha %g", a), false,
                 [a](auto*, const auto&) { return std::make_unique<baselines::SlerpFilter>(a); }});
  for (double fc : {0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 11.0, 15.0, 20.0, 30.0})
    g.push_back({Family::kButterworth, fmt("cutoff %g Hz", fc), false, [fc](auto*, const auto&) {
                   return std::make_unique<baselines::ButterworthFilter>(fc);
                 }});
  g.push_back(ours(Family::kOursUnconstrained, kDefaultUncertainty));
  for (float u : {0.0005f, 0.001f, 0.002f, kDefaultUncertainty, 0.01f, 0.02f, 0.05f, 0.1f})
    g.push_back(ours(Family::kOurs, u));
  for (float u : {0.001f, kDefaultUncertainty, 0.02f}) g.push_back(ours(Family::kOursSmoother, u));
  return g;
}

}  // namespace suitkf::evaluation

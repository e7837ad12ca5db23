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
  kOursSmoother
};
const char* family_name(Family f);

using FilterFactory = std::function<std::unique_ptr<baselines::OrientationFilter>(
    const BodyModel<kMaxSegments>* model, const edit::ClipContacts& contacts)>;

struct FilterSetting {
  Family family;
  std::string params;
  bool is_default = false;  // ours: the shipped defaults (the equal-jitter reference)
  FilterFactory make;
};

std::vector<FilterSetting> filter_grid();

}  // namespace suitkf::evaluation

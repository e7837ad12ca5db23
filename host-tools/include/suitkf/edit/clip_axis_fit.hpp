// The hinge and two-axis joints of a clip fitted to the clip's own motion
// (calibration/axis_fit.hpp), so that a new subject's knees are not forced onto the axes of the
// subject the tables were made from.
#pragma once

#include <string>
#include <vector>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/calibration/axis_fit.hpp"
#include "suitkf/edit/clip_filter.hpp"
#include "suitkf/estimator/device_defaults.hpp"

namespace suitkf::edit {

// The constraints' consistency gate when the axes are the clip's own: a calibrated joint's
// (device_defaults.hpp), where the boards' one sigma guards a table fitted to nobody.
constexpr float kFittedModelGate = kCalibratedJointGate;

// suitkf edit's constraints on a clip by default: on the output stage with the worn suit's rows
// and the ball joints' ranges (every joint of a clip is measured), each hinge and two-axis
// joint's axes fitted to `input`'s own motion (noise and all), and a fitted model's gate.
// The output stage's rows for a clip: the worn suit's, with the ball joints' ranges.
ConstraintSettings output_stage_constraint_settings();

struct ClipConstraintDefaults {
  ConstraintSettings settings;
  std::vector<JointSpec> joints;  // one per joint of the clip: fitted, or the table's
  std::vector<calibration::AxisFit> fits;
};
ClipConstraintDefaults clip_constraint_defaults(const bvh::Clip& input, const ClipUnits& units);

// One fit per joint of `clip` (table[j] is joint j's spec); joints that are not hinges or
// two-axis joints come back kNotFitted with their table spec.
std::vector<calibration::AxisFit> fit_clip_joint_axes(
    const bvh::Clip& clip, const std::vector<JointSpec>& table,
    const calibration::AxisFitSettings& settings = {});

// The specs to run: the fitted one where the fit succeeded, the table's elsewhere.
std::vector<JointSpec> fitted_joints(const std::vector<calibration::AxisFit>& fits);

// A table of the fits, one line per hinge or two-axis joint, for a terminal.
std::string describe_axis_fits(const bvh::Clip& clip,
                               const std::vector<calibration::AxisFit>& fits);

}  // namespace suitkf::edit

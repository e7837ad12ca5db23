#include "suitkf/edit/clip_axis_fit.hpp"

#include <cstdio>

#include "suitkf/bvh/bvh_pose.hpp"

namespace suitkf::edit {

std::vector<calibration::AxisFit> fit_clip_joint_axes(
    const bvh::Clip& clip, const std::vector<JointSpec>& table,
    const calibration::AxisFitSettings& settings) {
  std::vector<calibration::AxisFit> fits;
  std::vector<Eigen::Quaterniond> motion(clip.frame_count);
  for (size_t j = 0; j < table.size() && j < clip.joints.size(); ++j) {
    if (table[j].dof == 1 || table[j].dof == 2) {
      for (int f = 0; f < clip.frame_count; ++f) motion[f] = bvh::local_rotation(clip, f, int(j));
      fits.push_back(calibration::fit_joint_axes(motion, table[j], settings));
    } else {
      calibration::AxisFit none;
      none.joint = table[j];
      fits.push_back(none);
    }
  }
  return fits;
}

std::vector<JointSpec> fitted_joints(const std::vector<calibration::AxisFit>& fits) {
  std::vector<JointSpec> out;
  for (const calibration::AxisFit& fit : fits) out.push_back(fit.joint);
  return out;
}

std::string describe_axis_fits(const bvh::Clip& clip,
                               const std::vector<calibration::AxisFit>& fits) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line), "%-16s %4s %-8s %10s %9s %10s %10s  %s\n", "joint", "dof",
                "fit", "from table", "+- (deg)", "excitation", "off model", "reason");
  out += line;
  for (size_t j = 0; j < fits.size() && j < clip.joints.size(); ++j) {
    const calibration::AxisFit& f = fits[j];
    if (f.outcome == calibration::AxisFitOutcome::kNotFitted) continue;
    const bool ok = f.outcome == calibration::AxisFitOutcome::kFitted;
    std::snprintf(
        line, sizeof(line), "%-16s %4d %-8s %10.1f %9.2f %10.1f %10.1f  %s\n",
        clip.joints[j].name.c_str(), int(f.joint.dof), ok ? "fitted" : "table",
        f.angle_to_table_deg, f.uncertainty_deg, f.excitation_deg, f.off_model_deg,
        ok ? "" : (std::string(calibration::to_string(f.outcome)) + ": " + f.reason).c_str());
    out += line;
  }
  return out;
}

ConstraintSettings output_stage_constraint_settings() {
  // Every joint of a clip is measured, so the ball joints keep their ranges (the worn suit's
  // reason to drop them is its unsensed spine and neck segments).
  ConstraintSettings c = worn_suit_constraint_settings();
  c.ball_joint_ranges = true;
  // A clip's error is not known to be the sensors' (independent per global orientation, where
  // the worn suit splits a hinge's correction with the parent): optical capture's is each
  // joint's own, which the child's correction alone removes (measured: sharing raised the
  // fitted hinge's off-axis rotation 0.53 -> 0.71 deg on clip_axis_fit_test's walk).
  c.share_with_parent = false;
  // The CMU table's two-axis planes are the data's own (cmu31_joints.hpp), and a clip's fit
  // replaces them where the motion allows.
  c.table_two_axis_dof = true;
  return c;
}

ClipConstraintDefaults clip_constraint_defaults(const bvh::Clip& input, const ClipUnits& units) {
  ClipConstraintDefaults d;
  d.settings = output_stage_constraint_settings();
  d.fits = fit_clip_joint_axes(input, default_joint_specs(input, units));
  d.joints = fitted_joints(d.fits);
  if (!d.joints.empty()) d.settings.gate = kFittedModelGate;
  return d;
}

}  // namespace suitkf::edit

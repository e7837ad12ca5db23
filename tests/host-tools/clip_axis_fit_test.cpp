// The axis fit on real motion whose hinges are not the table's: a CMU walk (data/mocap/cmu) with
// its knees' and elbows' axes turned 20 deg, as another subject's are. The fit from the noisy
// motion finds the turned axes, and the constraints on them keep the flexion the table's axes
// would bend.
#include "suitkf/edit/clip_axis_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/edit/clip_filter.hpp"
#include "suitkf/edit/clip_noise.hpp"
#include "suitkf/estimator/device_defaults.hpp"
#include "suitkf/metrics/clip_rotations.hpp"
#include "suitkf/metrics/joint_metrics.hpp"

namespace suitkf::edit {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kTurnDeg = 20.0;

Eigen::Vector3d axis_of(const JointSpec& s) {
  return Eigen::Vector3d(s.axes[0][0], s.axes[0][1], s.axes[0][2]);
}

// The turn that moves hinge axis n by kTurnDeg: about a direction perpendicular to n.
Eigen::Quaterniond axis_turn(const Eigen::Vector3d& n) {
  const Eigen::Vector3d about = n.cross(Eigen::Vector3d(0.2, 1, 0.3)).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(kTurnDeg * kDeg, about));
}

struct TurnedClip {
  bvh::Clip clip;
  std::vector<JointSpec> table;
  std::vector<Eigen::Vector3d> true_axis;  // per joint; the turned axis of each hinge
};

// Every hinge of the table now bends about its axis turned: its rotations conjugated by the turn.
TurnedClip turned_walk() {
  const bvh::ParseResult r = bvh::read_file(std::string(SUITKF_DATA_DIR) + "/mocap/cmu/02_01.bvh");
  EXPECT_TRUE(r.ok()) << r.error.message;
  TurnedClip out{r.clip, default_joint_specs(r.clip, ClipUnits{}), {}};
  out.true_axis.resize(out.table.size(), Eigen::Vector3d::Zero());
  for (size_t j = 0; j < out.table.size(); ++j) {
    if (out.table[j].dof != 1) continue;
    const Eigen::Quaterniond turn = axis_turn(axis_of(out.table[j]));
    out.true_axis[j] = turn * axis_of(out.table[j]);
    for (int f = 0; f < out.clip.frame_count; ++f) {
      const Eigen::Quaterniond q = bvh::local_rotation(out.clip, f, int(j));
      bvh::set_local_rotation(out.clip, f, int(j), turn * q * turn.conjugate());
    }
  }
  return out;
}

ClipFilterOptions worn_options(const bvh::Clip& clip) {
  ClipFilterOptions o;
  o.settings.rate_hz = float(1.0 / clip.frame_time_s);
  o.settings.constraint_stage = ConstraintStage::kOnOutput;
  o.constraints = true;
  o.constraint_settings = output_stage_constraint_settings();  // suitkf edit's
  return o;
}

metrics::HingeFigures run(const bvh::Clip& input, const bvh::Clip& truth, ClipFilterOptions o,
                          const std::vector<JointSpec>& reference) {
  bvh::Clip output = input;
  EXPECT_EQ(filter_clip(&output, o), Status::kOk);
  return metrics::hinge_figures(metrics::clip_local_rotations(output),
                                metrics::clip_local_rotations(truth), reference);
}

TEST(ClipAxisFit, FindsTurnedHingesInNoisyRealMotionAndKeepsTheirFlexion) {
  const TurnedClip turned = turned_walk();
  bvh::Clip noisy = turned.clip;
  add_sensor_noise(&noisy, 2.0, 5);
  const std::vector<calibration::AxisFit> fits = fit_clip_joint_axes(noisy, turned.table);
  std::vector<JointSpec> reference = turned.table;
  int hinges = 0;
  for (size_t j = 0; j < fits.size(); ++j) {
    if (turned.table[j].dof != 1) continue;
    ++hinges;
    ASSERT_EQ(fits[j].outcome, calibration::AxisFitOutcome::kFitted)
        << turned.clip.joints[j].name << ": " << fits[j].reason;
    const double error =
        std::acos(std::min(1.0, axis_of(fits[j].joint).dot(turned.true_axis[j]))) / kDeg;
    if (fits[j].excitation_deg > 20.0) EXPECT_LT(error, 1.0) << turned.clip.joints[j].name;
    EXPECT_LT(error, 3.0 * fits[j].uncertainty_deg + 0.1) << turned.clip.joints[j].name;
    for (int k = 0; k < 3; ++k) reference[j].axes[0][k] = float(turned.true_axis[j][k]);
  }
  ASSERT_GE(hinges, 4) << "knees and elbows";

  ClipFilterOptions off = worn_options(noisy);
  off.constraints = false;
  ClipFilterOptions table = worn_options(noisy);
  ClipFilterOptions fitted = worn_options(noisy);
  fitted.joint_overrides = fitted_joints(fits);
  fitted.constraint_settings.gate = kFittedModelGate;
  const metrics::HingeFigures input = metrics::hinge_figures(
      metrics::clip_local_rotations(noisy), metrics::clip_local_rotations(turned.clip), reference);
  const metrics::HingeFigures none = run(noisy, turned.clip, off, reference);
  const metrics::HingeFigures on_table = run(noisy, turned.clip, table, reference);
  const metrics::HingeFigures on_fit = run(noisy, turned.clip, fitted, reference);
  std::printf("hinge angle error (deg): input %.3f, off %.3f, table %.3f, fitted %.3f\n",
              input.allowed_error_rms_deg, none.allowed_error_rms_deg,
              on_table.allowed_error_rms_deg, on_fit.allowed_error_rms_deg);
  std::printf("hinge off-axis (deg):    input %.3f, off %.3f, table %.3f, fitted %.3f\n",
              input.off_axis_rms_deg, none.off_axis_rms_deg, on_table.off_axis_rms_deg,
              on_fit.off_axis_rms_deg);
  // The gate scanned on the fitted axes (docs/results.md quotes these lines): the off-axis
  // rotation and the hinge angle error, without and with the adaptation.
  double off_gate1 = 0, off_gate3 = 0;
  for (const float gate : {0.0f, 1.0f, 2.0f, 3.0f}) {
    for (const float adapt : {0.0f, kWornSuitAdaptTimeS}) {
      ClipFilterOptions o = fitted;
      o.constraint_settings.gate = gate;
      o.constraint_settings.adapt_time_s = adapt;
      const metrics::HingeFigures h = run(noisy, turned.clip, o, reference);
      std::printf("gate %.0f, adaptation %.2f s: off-axis %.3f deg, hinge angle error %.3f deg\n",
                  gate, adapt, h.off_axis_rms_deg, h.allowed_error_rms_deg);
      if (adapt > 0 && gate == 1.0f) off_gate1 = h.off_axis_rms_deg;
      if (adapt > 0 && gate == 3.0f) off_gate3 = h.off_axis_rms_deg;
    }
  }
  EXPECT_LT(off_gate3, off_gate1) << "the three-sigma gate removes more of the off-axis rotation";
  EXPECT_LE(on_fit.allowed_error_rms_deg, none.allowed_error_rms_deg * 1.01);
  EXPECT_LT(on_fit.off_axis_rms_deg, on_table.off_axis_rms_deg);
  EXPECT_LT(on_fit.off_axis_rms_deg, 0.25 * none.off_axis_rms_deg);
}

}  // namespace
}  // namespace suitkf::edit

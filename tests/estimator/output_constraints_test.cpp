// The joint constraints on the published estimate (output_constraints.hpp, ConstraintStage::
// kOnOutput): the held-band row against finite differences, the consistency gate's share, the
// posterior copy against the filter's own update, the adapted model error, and on a hinge whose
// true axis is or is not the table's: the filter state untouched, the output never worse.
#include "suitkf/estimator/output_constraints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "suitkf/estimator/device_defaults.hpp"
#include "suitkf/estimator/fixed_point.hpp"
#include "suitkf/estimator/rotation_filter.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"

namespace suitkf {
namespace {

constexpr double kStep = 1e-7;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

TEST(OutputConstraints, HeldBandRowIsTheGradientOfTheOffPlaneAngleWithTheBandHeld) {
  const Vec3<double> n1(1, 0, 0), n2(0, 1, 0), v(0, 0, 1);
  for (double off : {-0.3, -0.05, 0.05, 0.3}) {
    const Quat<double> q = rotation_increment<double>(Vec3<double>(0.4, -0.2, off));
    const ConstraintRow<double> row = two_axis_dof_constraint_held_band(q, n1, n2, v, 1.5);
    const RotationVector<double> rv = rotation_vector_with_jacobian(q);
    const double band = std::abs(rv.w.dot(n1) * rv.w.dot(n2)) / 2;
    // The error is that of the exact row; its Jacobian is that of weight (w.v -+ band) with the
    // band a constant.
    EXPECT_NEAR(row.error, two_axis_dof_constraint(q, n1, n2, v, 1.5).error, 1e-12) << off;
    Vec7<double> numeric;
    for (int k = 0; k < 7; ++k) {
      Quat<double> hi = q, lo = q;
      if (k < 4) {
        hi[k] += kStep;
        lo[k] -= kStep;
      }
      const auto held = [&](const Quat<double>& x) {
        const double o = rotation_vector_with_jacobian(x).w.dot(v);
        return 1.5 * (off < 0 ? o + band : o - band);
      };
      numeric[k] = (held(hi) - held(lo)) / (2 * kStep);
    }
    EXPECT_LT((row.jacobian - numeric).norm(), 1e-6 * numeric.norm()) << off;
    EXPECT_EQ(row.jacobian.tail<3>().norm(), 0.0);
  }
  // Inside the band: no row.
  const Quat<double> inside = multiply(rotation_increment<double>(Vec3<double>(0.4, 0, 0)),
                                       rotation_increment<double>(Vec3<double>(0, -0.2, 0)));
  EXPECT_LT(std::abs(two_axis_dof_constraint_held_band(inside, n1, n2, v, 1.0).error), 1e-3);
}

TEST(OutputConstraints, GateShareIsOneWithinTheGateAndFadesToZeroAtTwice) {
  const double s = 4.0;                               // sigma 2
  EXPECT_EQ(detail::gate_share(100.0, s, 0.0), 1.0);  // off
  EXPECT_EQ(detail::gate_share(2.0, s, 1.0), 1.0);    // at 1 sigma
  EXPECT_EQ(detail::gate_share(-1.0, s, 1.0), 1.0);
  EXPECT_NEAR(detail::gate_share(3.0, s, 1.0), 0.5, 1e-12);  // halfway to 2 sigma
  EXPECT_NEAR(detail::gate_share(-3.0, s, 1.0), 0.5, 1e-12);
  EXPECT_EQ(detail::gate_share(4.0, s, 1.0), 0.0);
  EXPECT_EQ(detail::gate_share(40.0, s, 1.0), 0.0);
  EXPECT_NEAR(detail::gate_share(5.0, s, 2.0), 0.75, 1e-12);
}

TEST(OutputConstraints, PosteriorCopyUpdatesAsTheFilterItselfWould) {
  RotationFilter<double> f;
  f.reset(rotation_increment<double>(Vec3<double>(0.3, 0.5, -0.2)), 1e-3, 1.0);
  RotationNoise<double> noise{1e-6, 1e-2, 0, 1e-3};
  for (int k = 0; k < 5; ++k) {
    f.predict(noise, 0.01);
    f.update_quaternion(rotation_increment<double>(Vec3<double>(0.31, 0.5 + 0.01 * k, -0.2)), 1e-3);
  }
  QuaternionPosterior<double> copy(f.quaternion(), quaternion_covariance_of<double>(f));
  EXPECT_LT((copy.covariance() - f.covariance().topLeftCorner<4, 4>()).norm(), 1e-15);
  const Quat<double> h(0.2, -1.1, 0.4, 0.7);
  EXPECT_NEAR(copy.quaternion_row_variance(h), f.quaternion_row_variance(h), 1e-15);
  copy.constrain_quaternion(h, 0.05, 1e-5);
  f.constrain_quaternion(h, 0.05, 1e-5);
  EXPECT_LT((copy.quaternion() - f.quaternion()).norm(), 1e-12);
  EXPECT_LT((copy.covariance() - f.covariance().topLeftCorner<4, 4>()).norm(), 1e-12);
}

TEST(OutputConstraints, AdaptationLearnsTheExcessOfTheViolationsOverTheEstimatesVariance) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  const double s = 1e-4;
  ConstraintAdaptation<double> right, wrong;
  for (int k = 0; k < 2000; ++k) {
    const double e = std::sqrt(s) * g(rng);
    right.add({e * e, s}, 0.04);
    wrong.add({(0.05 + e) * (0.05 + e), s}, 0.04);  // a model 0.05 rad off
  }
  EXPECT_LT(right.model_variance(), 0.5 * s);
  EXPECT_NEAR(wrong.model_variance(), 0.05 * 0.05, 0.3 * 0.05 * 0.05);
}

// A root and a child whose true joint is a hinge about `true_axis` (in the root's frame), flexing
// by up to 60 deg at 1 Hz under a slowly turning root; samples with white noise of noise_deg.
struct HingeBody {
  BodyModel<4> model;
  explicit HingeBody(const Vec3<double>& table_axis) {
    Segment s[] = {{"root", kNoParent, {0, 0, 0}, true, {1, 0, 0, 0}, {}},
                   {"child", 0, {0, -0.4f, 0}, true, {1, 0, 0, 0}, {}}};
    s[1].joint.dof = 1;
    for (int k = 0; k < 3; ++k) s[1].joint.axes[0][k] = float(table_axis[k]);
    s[1].joint.axes[1][0] = 0;  // unused rows: any unit vectors
    s[1].joint.axes[1][1] = 0;
    s[1].joint.axes[1][2] = 1;
    s[1].joint.axes[2][0] = 1;
    s[1].joint.axes[2][1] = 0;
    s[1].joint.axes[2][2] = 0;
    s[1].joint.min_angle_rad[0] = float(-170 * kDeg);
    s[1].joint.max_angle_rad[0] = float(170 * kDeg);
    EXPECT_EQ(model.assign(s, 2), Status::kOk);
  }
};

Quat<double> noisy(const Quat<double>& q, double noise_deg, std::mt19937* rng) {
  std::normal_distribution<double> g(0.0, noise_deg * kDeg);
  return multiply(q, rotation_increment<double>(Vec3<double>(g(*rng), g(*rng), g(*rng))));
}

struct HingeRun {
  double joint_error_deg = 0;  // RMS of the published joint rotation against the truth
  double root_error_deg = 0;   // RMS of the published global orientations against the truth
  double child_error_deg = 0;
  double off_axis_deg = 0;  // RMS of the published joint rotation off the true axis
  std::vector<Vec7<double>> child_states;
};

template <class S>
HingeRun run_hinge(const Vec3<double>& true_axis, const Vec3<double>& table_axis, bool constraints,
                   const FilterSettings& settings, const ConstraintSettings& constraint_settings) {
  HingeBody body(table_axis);
  ConstraintTable<S, 4> table;
  EXPECT_EQ(table.configure(body.model, constraint_settings), Status::kOk);
  SkeletonFilter<S, 4> f;
  EXPECT_EQ(f.configure(&body.model, settings, constraints ? &table : nullptr), Status::kOk);
  std::mt19937 rng(11);
  HingeRun out;
  double sum = 0, root_sum = 0, child_sum = 0, off_sum = 0;
  const int frames = 1000;
  for (int k = 0; k < frames; ++k) {
    const double t = k / 100.0;
    const Quat<double> root = rotation_increment<double>(Vec3<double>(0.1 * t, 0.3 * t, 0));
    const double flexion = 30 * kDeg * (1 - std::cos(2 * 3.14159265358979 * t));
    const Quat<double> joint = rotation_increment<double>(true_axis.normalized() * flexion);
    FrameInput<S, 4> in;
    const Quat<double> m_root = noisy(root, 2.0, &rng);
    const Quat<double> m_child = noisy(multiply(root, joint), 2.0, &rng);
    in.sensors[0].q_world_sensor = m_root.template cast<S>();
    in.sensors[1].q_world_sensor = m_child.template cast<S>();
    in.sensors[0].flags = in.sensors[1].flags = kHasOrientation;
    f.step(in);
    const Quat<double> q = f.q_parent_segment(1).template cast<double>();
    const double e = angle_between_rad(q, joint);
    const Quat<double> world_root = f.q_world_segment(0).template cast<double>();
    const Quat<double> world_child = f.q_world_segment(1).template cast<double>();
    const double e_root = angle_between_rad(world_root, root);
    const double e_child = angle_between_rad(world_child, multiply(root, joint));
    const Vec3<double> w = rotation_vector(q);
    const Vec3<double> n = true_axis.normalized();
    const double off = (w - w.dot(n) * n).norm();
    if (k >= 50) {
      sum += e * e;
      root_sum += e_root * e_root;
      child_sum += e_child * e_child;
      off_sum += off * off;
    }
    out.child_states.push_back(f.rotation_filter(1).state().template cast<double>());
  }
  out.joint_error_deg = std::sqrt(sum / (frames - 50)) / kDeg;
  out.root_error_deg = std::sqrt(root_sum / (frames - 50)) / kDeg;
  out.child_error_deg = std::sqrt(child_sum / (frames - 50)) / kDeg;
  out.off_axis_deg = std::sqrt(off_sum / (frames - 50)) / kDeg;
  return out;
}

FilterSettings worn(ConstraintStage stage = ConstraintStage::kOnOutput) {
  FilterSettings s = worn_suit_filter_settings(2.0f, 100.0f);
  s.rate_hz = 100;
  s.constraint_stage = stage;
  return s;
}

TEST(OutputConstraints, TheFilterStateIsThatOfTheFilterWithoutConstraints) {
  const Vec3<double> axis(1, 0, 0);
  const HingeRun free =
      run_hinge<double>(axis, axis, false, worn(), worn_suit_constraint_settings());
  const HingeRun on = run_hinge<double>(axis, axis, true, worn(), worn_suit_constraint_settings());
  ASSERT_EQ(free.child_states.size(), on.child_states.size());
  for (size_t k = 0; k < free.child_states.size(); ++k)
    ASSERT_EQ(free.child_states[k], on.child_states[k]) << "frame " << k;
  EXPECT_LT(on.joint_error_deg, free.joint_error_deg);
}

TEST(OutputConstraints, ARightHingeTableRemovesTheOffAxisNoise) {
  const Vec3<double> axis(1, 0, 0);
  const double free =
      run_hinge<double>(axis, axis, false, worn(), worn_suit_constraint_settings()).joint_error_deg;
  const double on =
      run_hinge<double>(axis, axis, true, worn(), worn_suit_constraint_settings()).joint_error_deg;
  // Two of the three error axes are forbidden: at most about sqrt(1/3) of the error would remain
  // with every row in full; the gate lets part of it through.
  EXPECT_LT(on, 0.85 * free) << on << " vs " << free;
}

TEST(OutputConstraints, AHingeTable20DegreesOffTheWearersAxisCostsLittleWhereTheFedBackOneDoes) {
  const Vec3<double> table_axis(1, 0, 0);
  const Vec3<double> true_axis(std::cos(20 * kDeg), std::sin(20 * kDeg), 0);
  const ConstraintSettings worn_constraints = worn_suit_constraint_settings();
  const double free =
      run_hinge<double>(true_axis, table_axis, false, worn(), worn_constraints).joint_error_deg;
  const double on =
      run_hinge<double>(true_axis, table_axis, true, worn(), worn_constraints).joint_error_deg;
  ConstraintSettings paper;  // the paper's stiff rows in the filter, no gate, no adaptation
  const double fed_back =
      run_hinge<double>(true_axis, table_axis, true, worn(ConstraintStage::kInFilter), paper)
          .joint_error_deg;
  // Within 6 %: the gate is in standard deviations of the estimate, and the suit's process noise
  // (human motion's in SI units, following the innovations) leaves a wider estimate than the
  // per-frame constant did, so more of the wrong table passes (session 10: 2.70 -> 2.84 deg,
  // without the innovations' term, measured with it set to 0, 2.79 -> 2.88; the bound was 3 %
  // before). On the device path the rows pay more than before (docs/results.md, "The device path",
  // session 10).
  EXPECT_LT(on, 1.06 * free) << on << " vs " << free;
  EXPECT_GT(fed_back, 2.0 * free) << fed_back << " vs " << free;  // what the adaptation prevents
  RecordProperty("free_deg", std::to_string(free));
  RecordProperty("on_output_deg", std::to_string(on));
  RecordProperty("fed_back_deg", std::to_string(fed_back));
}

// The hinge's rows remove both sensors' noise off the axis; shared with the parent (the worn
// suit's default), each global orientation keeps half of it instead of the child taking the
// parent's. The joint's rotation is the same either way. (The child's error is mostly its
// flexion's lag, which no row changes.)
TEST(OutputConstraints, AHingeSharesItsCorrectionWithItsParentAndBothOrientationsGain) {
  const Vec3<double> axis(1, 0, 0);
  ConstraintSettings child_only = worn_suit_constraint_settings();
  child_only.share_with_parent = false;
  const ConstraintSettings shared = worn_suit_constraint_settings();
  ASSERT_TRUE(shared.share_with_parent);
  const HingeRun free = run_hinge<double>(axis, axis, false, worn(), shared);
  const HingeRun one = run_hinge<double>(axis, axis, true, worn(), child_only);
  const HingeRun both = run_hinge<double>(axis, axis, true, worn(), shared);
  EXPECT_EQ(one.root_error_deg, free.root_error_deg);  // the child alone moves
  EXPECT_LT(both.root_error_deg, 0.95 * free.root_error_deg)
      << both.root_error_deg << " vs " << free.root_error_deg;
  EXPECT_LT(both.child_error_deg, one.child_error_deg)
      << both.child_error_deg << " vs " << one.child_error_deg;
  EXPECT_NEAR(both.joint_error_deg, one.joint_error_deg, 0.02 * one.joint_error_deg);
  EXPECT_NEAR(both.off_axis_deg, one.off_axis_deg, 0.02 * one.off_axis_deg + 0.01);
  EXPECT_LT(both.off_axis_deg, 0.5 * free.off_axis_deg);
  for (const HingeRun* r : {&free, &one, &both})
    std::printf("root %.3f child %.3f joint %.3f off-axis %.3f deg\n", r->root_error_deg,
                r->child_error_deg, r->joint_error_deg, r->off_axis_deg);
  // Float and fixed point split as double does.
  const double f = run_hinge<float>(axis, axis, true, worn(), shared).root_error_deg;
  const double x = run_hinge<Fixed32>(axis, axis, true, worn(), shared).root_error_deg;
  EXPECT_NEAR(f, both.root_error_deg, 0.01 * both.root_error_deg);
  EXPECT_NEAR(x, both.root_error_deg, 0.1 * both.root_error_deg);
}

TEST(OutputConstraints, FloatAndFixedPointFollowDouble) {
  const Vec3<double> axis(1, 0, 0);
  const ConstraintSettings c = worn_suit_constraint_settings();
  const double d = run_hinge<double>(axis, axis, true, worn(), c).joint_error_deg;
  const double f = run_hinge<float>(axis, axis, true, worn(), c).joint_error_deg;
  const double x = run_hinge<Fixed32>(axis, axis, true, worn(), c).joint_error_deg;
  EXPECT_NEAR(f, d, 0.01 * d);
  EXPECT_NEAR(x, d, 0.1 * d) << "fixed " << x << " double " << d;
}

}  // namespace
}  // namespace suitkf

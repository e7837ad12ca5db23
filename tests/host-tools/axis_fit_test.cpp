// The joint-axis fit against synthetic motion with known axes: within 1 deg at 2 deg of noise,
// an uncertainty that covers its error, and a refusal where the motion did not excite an axis.
#include "suitkf/calibration/axis_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace suitkf::calibration {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRateHz = 120.0;

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}

Eigen::Vector3d axis_of(const JointSpec& s, int a) {
  return Eigen::Vector3d(s.axes[a][0], s.axes[a][1], s.axes[a][2]);
}

JointSpec hinge(const Eigen::Vector3d& n) {
  JointSpec s;
  s.dof = 1;
  for (int k = 0; k < 3; ++k) s.axes[0][k] = float(n[k]);
  s.min_angle_rad[0] = float(-10 * kDeg);
  s.max_angle_rad[0] = float(150 * kDeg);
  return s;
}

JointSpec two_axis(const Eigen::Vector3d& n1, const Eigen::Vector3d& n2) {
  JointSpec s = hinge(n1);
  s.dof = 2;
  for (int k = 0; k < 3; ++k) s.axes[1][k] = float(n2[k]);
  return s;
}

// Each rotation composed with a random one of `noise_deg` RMS per axis, as a sensor's noise.
std::vector<Eigen::Quaterniond> with_noise(std::vector<Eigen::Quaterniond> q, double noise_deg,
                                           uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, noise_deg * kDeg);
  for (Eigen::Quaterniond& r : q) {
    const Eigen::Vector3d e(g(rng), g(rng), g(rng));
    r = r * Eigen::Quaterniond(Eigen::AngleAxisd(
                e.norm(), e.norm() > 0 ? e.normalized() : Eigen::Vector3d::UnitX()));
  }
  return q;
}

// A knee-like hinge: flexion 5..65 deg at 0.9 Hz for 20 s.
std::vector<Eigen::Quaterniond> hinge_motion(const Eigen::Vector3d& n, double amplitude_deg) {
  std::vector<Eigen::Quaterniond> q;
  for (int f = 0; f < int(20 * kRateHz); ++f) {
    const double t = f / kRateHz;
    const double a =
        (amplitude_deg / 6.0 + amplitude_deg / 2.0 * (1 - std::cos(2 * kPi * 0.9 * t)));
    q.emplace_back(Eigen::AngleAxisd(a * kDeg, n));
  }
  return q;
}

// An ankle-like joint: a turn about n1 (fixed in the parent) then about n2 (fixed in the child).
std::vector<Eigen::Quaterniond> two_axis_motion(const Eigen::Vector3d& n1,
                                                const Eigen::Vector3d& n2, double a_deg,
                                                double b_deg) {
  std::vector<Eigen::Quaterniond> q;
  for (int f = 0; f < int(20 * kRateHz); ++f) {
    const double t = f / kRateHz;
    const double a = a_deg * std::sin(2 * kPi * 0.7 * t);
    const double b = b_deg * std::sin(2 * kPi * 0.45 * t + 1.0);
    q.push_back(Eigen::Quaterniond(Eigen::AngleAxisd(a * kDeg, n1)) *
                Eigen::Quaterniond(Eigen::AngleAxisd(b * kDeg, n2)));
  }
  return q;
}

TEST(AxisFit, FindsAHingeAxisWithinOneDegreeAtTwoDegreesOfNoise) {
  // The truth 20 deg off the table's, as a CMU knee is off the suit's.
  const Eigen::Vector3d table(1, 0, 0);
  const Eigen::Vector3d truth =
      Eigen::AngleAxisd(20 * kDeg, Eigen::Vector3d(0.3, 0.2, 1).normalized()) * table;
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const AxisFit fit =
        fit_joint_axes(with_noise(hinge_motion(truth, 60), 2.0, seed), hinge(table));
    ASSERT_EQ(fit.outcome, AxisFitOutcome::kFitted) << fit.reason;
    const double error = angle_deg(axis_of(fit.joint, 0), truth);
    EXPECT_LT(error, 1.0) << "seed " << seed;
    EXPECT_LT(error, 3.0 * fit.uncertainty_deg + 0.05) << "seed " << seed;
    EXPECT_NEAR(fit.angle_to_table_deg, 20.0, 1.0);
    EXPECT_GT(axis_of(fit.joint, 0).dot(table), 0.0) << "the table's sense is kept";
    EXPECT_GT(fit.excitation_deg, 20.0);
  }
}

TEST(AxisFit, FindsTheTwoAxisPlaneWithinOneDegreeAtTwoDegreesOfNoise) {
  const Eigen::Vector3d n1(0, 0, 1), n2(1, 0, 0);
  const Eigen::Quaterniond off(Eigen::AngleAxisd(15 * kDeg, Eigen::Vector3d(1, 1, 0).normalized()));
  const Eigen::Vector3d t1 = off * n1, t2 = off * n2;
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const AxisFit fit =
        fit_joint_axes(with_noise(two_axis_motion(t1, t2, 25, 15), 2.0, seed), two_axis(n1, n2));
    ASSERT_EQ(fit.outcome, AxisFitOutcome::kFitted) << fit.reason;
    EXPECT_LT(angle_deg(fit.direction, t1.cross(t2)), 1.0) << "seed " << seed;
    // Both fitted axes lie in the true plane.
    const Eigen::Vector3d normal = t1.cross(t2);
    for (int a = 0; a < 2; ++a)
      EXPECT_LT(std::fabs(std::asin(axis_of(fit.joint, a).dot(normal))) / kDeg, 1.0);
  }
}

TEST(AxisFit, RefusesMotionThatDidNotExciteTheAxis) {
  const Eigen::Vector3d n(1, 0, 0);
  const AxisFit still = fit_joint_axes(with_noise(hinge_motion(n, 2), 2.0, 1), hinge(n));
  EXPECT_EQ(still.outcome, AxisFitOutcome::kNotExcited);
  EXPECT_FALSE(still.reason.empty());
  EXPECT_EQ(axis_of(still.joint, 0), axis_of(hinge(n), 0)) << "the table is kept";

  // A two-axis joint turned about one axis only: its plane is not determined.
  const Eigen::Vector3d n1(0, 0, 1), n2(1, 0, 0);
  const AxisFit one_axis =
      fit_joint_axes(with_noise(two_axis_motion(n1, n2, 25, 0.5), 2.0, 2), two_axis(n1, n2));
  EXPECT_EQ(one_axis.outcome, AxisFitOutcome::kNotExcited) << one_axis.reason;
}

TEST(AxisFit, RefusesTooFewFramesAndBallJoints) {
  const Eigen::Vector3d n(1, 0, 0);
  std::vector<Eigen::Quaterniond> motion = hinge_motion(n, 60);
  motion.resize(kMinFitFrames - 1);
  EXPECT_EQ(fit_joint_axes(motion, hinge(n)).outcome, AxisFitOutcome::kTooFewFrames);
  EXPECT_EQ(fit_joint_axes(hinge_motion(n, 60), JointSpec{}).outcome, AxisFitOutcome::kNotFitted);
}

TEST(AxisFit, AnAxisThatChangesDuringTheMotionIsUncertain) {
  // Half the take about one axis, half about another 40 deg away: no single hinge explains it
  // and the parts disagree.
  const Eigen::Vector3d a(1, 0, 0), b = Eigen::AngleAxisd(40 * kDeg, Eigen::Vector3d::UnitZ()) * a;
  std::vector<Eigen::Quaterniond> motion = hinge_motion(a, 60);
  const std::vector<Eigen::Quaterniond> second = hinge_motion(b, 60);
  std::copy(second.begin() + second.size() / 2, second.end(), motion.begin() + motion.size() / 2);
  AxisFitSettings settings;
  settings.max_uncertainty_deg = 2.0;
  const AxisFit fit = fit_joint_axes(motion, hinge(a), settings);
  EXPECT_EQ(fit.outcome, AxisFitOutcome::kUncertain) << fit.uncertainty_deg;
}

}  // namespace
}  // namespace suitkf::calibration

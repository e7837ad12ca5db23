// The hinge fit between two sensors at unknown mountings: a knee-like hinge under a moving thigh,
// both sensors mounted 30-40 deg off their segments, 2 deg of noise on each sensor.
#include "suitkf/calibration/sensor_hinge_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace suitkf::calibration {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRateHz = 100.0;

Eigen::Quaterniond turn(double deg, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kDeg, axis.normalized()));
}

// Up to the sign the pair shares.
double axis_error_deg(const Eigen::Vector3d& fitted, const Eigen::Vector3d& truth, double sign) {
  return std::acos(std::clamp(sign * fitted.dot(truth), -1.0, 1.0)) / kDeg;
}

struct TwoSensors {
  std::vector<Eigen::Quaterniond> parent, child;
  Eigen::Vector3d axis_parent, axis_child;  // the truth, in each sensor's frame
};

TwoSensors knee(double flexion_amplitude_deg, double noise_deg, uint32_t seed) {
  const Eigen::Vector3d n = Eigen::Vector3d(1, 0.1, -0.2).normalized();  // in the segments' frames
  const Eigen::Quaterniond q_sensor_segment_p = turn(35, {0.3, 1, 0.2});
  const Eigen::Quaterniond q_sensor_segment_c = turn(40, {-1, 0.4, 0.5});
  TwoSensors s;
  s.axis_parent = q_sensor_segment_p * n;
  s.axis_child = q_sensor_segment_c * n;
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, noise_deg * kDeg);
  auto noisy = [&](const Eigen::Quaterniond& q) {
    const Eigen::Vector3d e(g(rng), g(rng), g(rng));
    return e.norm() > 0 ? Eigen::Quaterniond(
                              q * Eigen::Quaterniond(Eigen::AngleAxisd(e.norm(), e.normalized())))
                        : q;
  };
  for (int f = 0; f < int(30 * kRateHz); ++f) {
    const double t = f / kRateHz;
    // The thigh swings and turns; the knee flexes at another rate.
    const Eigen::Quaterniond thigh = turn(90 * t, {0, 1, 0}) *
                                     turn(30 * std::sin(2 * kPi * 0.8 * t), {1, 0, 0}) *
                                     turn(10 * std::sin(2 * kPi * 0.3 * t), {0, 0, 1});
    const double flexion = flexion_amplitude_deg * 0.5 * (1 - std::cos(2 * kPi * 0.8 * t + 0.7));
    const Eigen::Quaterniond shank = thigh * turn(flexion, n);
    s.parent.push_back(noisy(thigh * q_sensor_segment_p.conjugate()));
    s.child.push_back(noisy(shank * q_sensor_segment_c.conjugate()));
  }
  return s;
}

TEST(SensorHingeFit, FindsTheAxisInBothSensorsWithinOneDegreeAtTwoDegreesOfNoise) {
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    const TwoSensors s = knee(70, 2.0, seed);
    const SensorHingeFit fit = fit_hinge_between_sensors(s.parent, s.child);
    ASSERT_EQ(fit.outcome, AxisFitOutcome::kFitted) << fit.reason;
    const double sign = fit.axis_in_child_sensor.dot(s.axis_child) < 0 ? -1.0 : 1.0;
    EXPECT_LT(axis_error_deg(fit.axis_in_child_sensor, s.axis_child, sign), 1.0) << seed;
    EXPECT_LT(axis_error_deg(fit.axis_in_parent_sensor, s.axis_parent, sign), 1.0) << seed;
    EXPECT_GT(fit.excitation_deg, 15.0);
    // Off the hinge only the noise: two sensors, each turning the axis by its two components
    // across it, sqrt(4 x 2^2) = 4 deg RMS.
    EXPECT_NEAR(fit.violation_rms_deg, 4.0, 0.3);
    // Without noise the fit is exact and nothing is off the hinge.
    const TwoSensors clean = knee(70, 0.0, seed);
    const SensorHingeFit exact = fit_hinge_between_sensors(clean.parent, clean.child);
    EXPECT_LT(exact.violation_rms_deg, 1e-6);
  }
}

TEST(SensorHingeFit, AStillJointIsRefusedWhateverItsMountings) {
  const TwoSensors s = knee(1.0, 2.0, 3);
  const SensorHingeFit fit = fit_hinge_between_sensors(s.parent, s.child);
  EXPECT_EQ(fit.outcome, AxisFitOutcome::kNotExcited) << fit.excitation_deg;
  EXPECT_FALSE(fit.reason.empty());
}

TEST(SensorHingeFit, RejectsMismatchedAndShortInput) {
  const TwoSensors s = knee(70, 0.0, 1);
  std::vector<Eigen::Quaterniond> shorter(s.child.begin(), s.child.end() - 1);
  EXPECT_EQ(fit_hinge_between_sensors(s.parent, shorter).outcome, AxisFitOutcome::kTooFewFrames);
  std::vector<Eigen::Quaterniond> few(s.parent.begin(), s.parent.begin() + 10);
  EXPECT_EQ(fit_hinge_between_sensors(few, few).outcome, AxisFitOutcome::kTooFewFrames);
}

}  // namespace
}  // namespace suitkf::calibration

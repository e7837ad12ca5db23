// The heading alignment (heading_alignment.hpp) against motion with known heading errors: a
// thigh that swings and a shank that flexes about its hinge, each sensor mounted off its segment
// and turned about the vertical by its own error. Only the difference across the hinge is
// observable, so that is what is checked.
#include "suitkf/estimator/heading_alignment.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "suitkf/estimator/fixed_point.hpp"

namespace suitkf {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRate = 100.0;

Eigen::Quaterniond about(double x, double y, double z, double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d(x, y, z).normalized()));
}

struct Leg {
  BodyModel<3> model;
  Eigen::Quaterniond mount[3];
  Leg() {
    mount[0] = Eigen::Quaterniond::Identity();
    mount[1] = about(1, 2, 3, 0.5);
    mount[2] = about(-2, 1, 0.5, 0.8);
    Segment s[3];
    s[0] = {"pelvis", kNoParent, {0, 0, 0}, false, {1, 0, 0, 0}, {}};
    s[1] = {"thigh", 0, {0, -0.1f, 0}, true, {1, 0, 0, 0}, {}};
    s[2] = {"shank", 1, {0, -0.4f, 0}, true, {1, 0, 0, 0}, {}};
    for (int i = 1; i < 3; ++i) {
      const Eigen::Quaterniond& m = mount[i];
      const float q[4] = {float(m.w()), float(m.x()), float(m.y()), float(m.z())};
      for (int k = 0; k < 4; ++k) s[i].q_sensor_segment[k] = q[k];
    }
    s[2].joint.dof = 1;  // the knee: about the thigh's X
    EXPECT_EQ(model.assign(s, 3), Status::kOk);
  }
};

// The segments' world orientations at time t: the thigh swings forward and sideways, the knee
// flexes; `still` holds the standing pose.
void pose_at(double t, bool still, Eigen::Quaterniond* thigh, Eigen::Quaterniond* shank) {
  const double a = still ? 0 : 0.5 * std::sin(1.3 * t), b = still ? 0 : 0.2 * std::sin(0.7 * t);
  const double knee = still ? 0 : 0.6 * (1 - std::cos(2.1 * t));
  *thigh = about(0, 1, 0, 0.3 * std::sin(0.2 * t)) * about(1, 0, 0, a) * about(0, 0, 1, b);
  *shank = *thigh * about(1, 0, 0, knee);
}

template <class S>
struct Alignment {
  HeadingAlignment<S, 3> heading;
  // The correction's angle (rad) of segment i.
  double correction(int i) const {
    return 2 * std::atan2(double(heading.half_turn_sin(i)), double(heading.half_turn_cos(i)));
  }
};

// Steps `frames` frames from `first`; error[i](t) is sensor i's heading error (rad).
template <class S, class Error>
void run(Alignment<S>* r, const Leg& leg, int first, int frames, bool still, double noise_deg,
         Error error, std::mt19937_64* rng) {
  std::normal_distribution<double> gauss(0, noise_deg * kDeg);
  for (int f = first; f < first + frames; ++f) {
    const double t = f / kRate;
    Eigen::Quaterniond world[3];
    world[0] = Eigen::Quaterniond::Identity();
    pose_at(t, still, &world[1], &world[2]);
    FrameInput<S, 3> in;
    for (int i = 1; i < 3; ++i) {
      const Eigen::Quaterniond noise(Eigen::AngleAxisd(gauss(*rng), Eigen::Vector3d::UnitX()) *
                                     Eigen::AngleAxisd(gauss(*rng), Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(gauss(*rng), Eigen::Vector3d::UnitZ()));
      const Eigen::Quaterniond q =
          about(0, 1, 0, error(i, t)) * noise * world[i] * leg.mount[i].conjugate();
      in.sensors[i].q_world_sensor = Quat<S>(S(q.w()), S(q.x()), S(q.y()), S(q.z()));
      in.sensors[i].flags = kHasOrientation;
    }
    r->heading.step(&in);
    for (int i = 1; i < 3; ++i)
      for (int k = 0; k < 4; ++k)
        ASSERT_TRUE(std::isfinite(double(in.sensors[i].q_world_sensor[k])));
  }
}

// The heading difference across the knee left after the corrections (deg).
template <class S, class Error>
double residual_deg(const Alignment<S>& r, Error error, double t) {
  const double d = (error(2, t) + r.correction(2)) - (error(1, t) + r.correction(1));
  return std::remainder(d, 2 * kPi) / kDeg;
}

TEST(HeadingAlignment, RemovesAConstantHeadingDifferenceAcrossAFlexingHinge) {
  const Leg leg;
  auto error = [](int i, double) { return i == 1 ? 20 * kDeg : -15 * kDeg; };
  std::mt19937_64 rng(1);
  Alignment<double> r;
  ASSERT_EQ(r.heading.configure(leg.model, HeadingSettings{}), Status::kOk);
  ASSERT_EQ(r.heading.hinges(), 1);
  EXPECT_NEAR(residual_deg(r, error, 0), -35, 1e-9);
  run(&r, leg, 0, 3000, false, 2.0, error, &rng);
  EXPECT_LT(std::abs(residual_deg(r, error, 30)), 1.0);
  // Float follows double.
  std::mt19937_64 rng_f(1);
  Alignment<float> rf;
  ASSERT_EQ(rf.heading.configure(leg.model, HeadingSettings{}), Status::kOk);
  run(&rf, leg, 0, 3000, false, 2.0, error, &rng_f);
  EXPECT_NEAR(residual_deg(rf, error, 30), residual_deg(r, error, 30), 0.1);
  // So does fixed point (its variances held scaled, kVarianceScale).
  std::mt19937_64 rng_x(1);
  Alignment<Fixed32> rx;
  ASSERT_EQ(rx.heading.configure(leg.model, HeadingSettings{}), Status::kOk);
  run(&rx, leg, 0, 3000, false, 2.0, error, &rng_x);
  EXPECT_NEAR(residual_deg(rx, error, 30), residual_deg(r, error, 30), 0.2);
  EXPECT_NEAR(rx.heading.variance(2), r.heading.variance(2), 0.05 * r.heading.variance(2));
}

// A functional calibration measures the knee's axis after the start (Estimation::set_joint_axis):
// the hinge is observed about the measured axis from then on, the corrections carried over.
TEST(HeadingAlignment, AMeasuredAxisReachesTheHingeAndKeepsTheCorrections) {
  Leg leg;
  const float table_axis[3] = {0.8f, 0.0f, 0.6f};  // a table 37 deg off the knee's real X
  for (int k = 0; k < 3; ++k) leg.model.segments[2].joint.axes[0][k] = table_axis[k];
  auto error = [](int i, double) { return i == 1 ? 20 * kDeg : -15 * kDeg; };
  std::mt19937_64 rng(4);
  Alignment<double> r;
  ASSERT_EQ(r.heading.configure(leg.model, HeadingSettings{}), Status::kOk);
  run(&r, leg, 0, 500, false, 2.0, error, &rng);
  const double before[3] = {r.correction(0), r.correction(1), r.correction(2)};
  const double variance = r.heading.variance(2);
  for (int k = 0; k < 3; ++k) leg.model.segments[2].joint.axes[0][k] = k == 0 ? 1.0f : 0.0f;
  r.heading.set_axes(leg.model);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.correction(i), before[i]);
  EXPECT_EQ(r.heading.variance(2), variance);
  run(&r, leg, 500, 3000, false, 2.0, error, &rng);
  EXPECT_LT(std::abs(residual_deg(r, error, 35)), 1.0);
}

// A leg standing still with no heading error: noise alone moves the corrections by little.
TEST(HeadingAlignment, AStillJointWithoutAnErrorIsLeftWhereItIs) {
  const Leg leg;
  auto none = [](int, double) { return 0.0; };
  std::mt19937_64 rng(2);
  Alignment<double> r;
  ASSERT_EQ(r.heading.configure(leg.model, HeadingSettings{}), Status::kOk);
  run(&r, leg, 0, 2000, true, 2.0, none, &rng);
  EXPECT_LT(std::abs(residual_deg(r, none, 20)), 1.0);
}

// A sensor whose heading jumps by 180 deg: no NaN, no limb held flipped; back within 2 deg.
TEST(HeadingAlignment, AHalfTurnOfOneSensorIsTurnedBack) {
  const Leg leg;
  auto error = [](int i, double t) { return i == 2 && t >= 10 ? kPi : 0.0; };
  std::mt19937_64 rng(3);
  Alignment<double> r;
  ASSERT_EQ(r.heading.configure(leg.model, HeadingSettings{}), Status::kOk);
  run(&r, leg, 0, 1000, false, 2.0, error, &rng);
  run(&r, leg, 1000, 4000, false, 2.0, error, &rng);
  EXPECT_LT(std::abs(residual_deg(r, error, 50)), 2.0);
}

}  // namespace
}  // namespace suitkf

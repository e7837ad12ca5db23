#include "suitkf/soak/soak_motion.hpp"

#include <cmath>
#include <random>

#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"

namespace suitkf::soak {
namespace {

void mul(const double a[4], const double b[4], double out[4]) {
  const double r[4] = {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                       a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                       a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                       a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
  for (int k = 0; k < 4; ++k) out[k] = r[k];
}

// Rotation by the vector v (axis times angle, radians).
void from_rotation_vector(const double v[3], double q[4]) {
  const double a = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double s = a > 1e-12 ? std::sin(a / 2) / a : 0.5;
  q[0] = std::cos(a / 2);
  for (int k = 0; k < 3; ++k) q[k + 1] = v[k] * s;
}

}  // namespace

SuitMotion::SuitMotion(uint64_t seed) {
  std::mt19937_64 rng(seed ^ 0x5eed5eedULL);
  std::uniform_real_distribution<double> amp(0.2, 0.7), freq(0.1, 1.0), phase(0, 2 * M_PI);
  for (Wave& w : waves_) {
    for (int k = 0; k < 3; ++k) {
      w.amplitude[k] = amp(rng);
      w.freq_hz[k] = freq(rng);
      w.phase[k] = phase(rng);
    }
  }
}

void SuitMotion::world(int seg, double t, double q[4]) const {
  const Wave& w = waves_[seg];
  const JointSpec& joint = topologies::kSuit23Joints[seg];
  const int parent = topologies::kSuit23[seg].parent;
  // About each of the joint's allowed axes, an angle that swings inside its anatomical range
  // (the filter's constraints then describe the motion, as they would a person's).
  double v[3] = {0, 0, 0};
  for (int k = 0; k < joint.dof && k < 3; ++k) {
    double lo = joint.min_angle_rad[k], hi = joint.max_angle_rad[k];
    if (parent < 0) lo = -0.4, hi = 0.4;  // the pelvis: sway about upright
    const double mid = (lo + hi) / 2, half = (hi - lo) / 2;
    const double a =
        mid + w.amplitude[k] * half * std::sin(2 * M_PI * w.freq_hz[k] * t + w.phase[k]);
    for (int c = 0; c < 3; ++c) v[c] += a * joint.axes[k][c];
  }
  double local[4];
  from_rotation_vector(v, local);
  if (parent < 0) {
    const double yaw[3] = {0, 0.2 * t, 0};  // the wearer turns slowly about Y (up)
    double turn[4];
    from_rotation_vector(yaw, turn);
    mul(turn, local, q);
    return;
  }
  double up[4];
  world(parent, t, up);
  mul(up, local, q);
}

SensorReading SuitMotion::read(int seg, double t) const {
  double q[4], a[4], b[4];
  world(seg, t, q);
  // Body rate from a central difference: w = 2 log(conj(q(t - h)) q(t + h)) / (2h).
  constexpr double h = 1e-4;
  world(seg, t - h, a);
  world(seg, t + h, b);
  const double ca[4] = {a[0], -a[1], -a[2], -a[3]};
  double d[4];
  mul(ca, b, d);
  if (d[0] < 0) {
    for (double& x : d) x = -x;
  }
  const double s = std::sqrt(d[1] * d[1] + d[2] * d[2] + d[3] * d[3]);
  const double angle = 2 * std::atan2(s, d[0]);
  const double k = s > 1e-15 ? angle / s / (2 * h) : 1.0 / h;
  SensorReading r;
  if (q[0] < 0) {
    for (double& x : q) x = -x;
  }
  for (int i = 0; i < 4; ++i) r.q_wxyz[i] = static_cast<float>(q[i]);
  for (int i = 0; i < 3; ++i) r.rate_rad_s[i] = static_cast<float>(d[i + 1] * k);
  return r;
}

}  // namespace suitkf::soak

// Sensor-to-segment calibration from a known pose: the wearer stands in it (N-pose: arms down;
// T-pose: arms out), so every segment's orientation q_world_segment is the suit table's reference
// for that pose; with the sensor's q_world_sensor the mounting follows as
//   q_sensor_segment = conj(q_world_sensor) (x) q_world_segment_reference.
// q_world_sensor is each sensor's mean over the hold (PoseAverage): one sample carries the
// sensor's noise whole into the mounting, where it stays as a constant error of every joint;
// the mean of n samples carries 1/sqrt(n) of it (a 2 deg sensor held for 1 s at 60 Hz: 0.26 deg).
// The sensors' world frame is taken to be the model's (Y up), with the wearer facing its forward
// (+Z). Neither is sensed: a pose measures each sensor's inclination to gravity only. A wearer
// who faced psi about the vertical leaves every mounting turned by psi about the pose's vertical,
// which keeps each joint's angle but turns its axes by psi (a knee would bend about a tilted
// hinge): kSetFacing turns them back once the host has found psi from the functional motion
// (turn_mounting_to_facing). A sensor world with another up axis turns the joints' axes the
// same way, about a horizontal axis; the suit's sensors must report Y up (docs/design.md).
// Runs once per command, in float: on the FPU-less M3 it is part of the configuration path.
#pragma once

#include <cmath>
#include <cstdint>

#include "suitkf/estimator/body_model.hpp"
#include "suitkf/firmware/sample_alignment.hpp"

namespace suitkf::firmware {

// q = conj(a) (x) b, normalised; scalar first.
inline void conj_multiply_normalised(const float a[4], const float b[4], float out[4]) {
  const float aw = a[0], ax = -a[1], ay = -a[2], az = -a[3];
  const float r[4] = {
      aw * b[0] - ax * b[1] - ay * b[2] - az * b[3], aw * b[1] + ax * b[0] + ay * b[3] - az * b[2],
      aw * b[2] - ax * b[3] + ay * b[0] + az * b[1], aw * b[3] + ax * b[2] - ay * b[1] + az * b[0]};
  const float n = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  const float sign = r[0] < 0.0f ? -1.0f : 1.0f;  // w >= 0: one of the two equal quaternions
  for (int k = 0; k < 4; ++k) out[k] = sign * r[k] / n;
}

// q = a (x) b, scalar first.
inline void multiply_quat(const float a[4], const float b[4], float out[4]) {
  const float r[4] = {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
                      a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
                      a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
                      a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
  for (int k = 0; k < 4; ++k) out[k] = r[k];
}

// The mounting of a segment calibrated in a pose whose reference is `reference`, turned to a
// wearer who faced `angle_rad` about the vertical (+Y) in it: the pose's segment orientation
// becomes R_Y(angle) (x) reference, so
//   q_sensor_segment' = q_sensor_segment (x) conj(reference) (x) R_Y(angle) (x) reference.
inline void turn_mounting_to_facing(const float reference[4], float angle_rad, float mounting[4]) {
  const float half = 0.5f * angle_rad;
  const float turn[4] = {std::cos(half), 0.0f, std::sin(half), 0.0f};
  const float conj_ref[4] = {reference[0], -reference[1], -reference[2], -reference[3]};
  float a[4], b[4];
  multiply_quat(conj_ref, turn, a);
  multiply_quat(a, reference, b);
  float m[4];
  multiply_quat(mounting, b, m);
  const float n = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[3] * m[3]);
  const float sign = m[0] < 0.0f ? -1.0f : 1.0f;
  for (int k = 0; k < 4; ++k) mounting[k] = sign * m[k] / n;
}

// How long the wearer's pose is averaged over, and the share of it a sensor must deliver.
inline constexpr float kCalibrationHoldS = 1.0f;
inline constexpr float kCalibrationMinShare = 0.5f;

// The running sum of each sensed segment's q_world_sensor over the hold, each sample's sign
// aligned with the first one's (q and -q are one orientation), for the chordal mean
// normalise(sum q): the minimiser of the summed squared quaternion distances, accurate for a
// wearer who holds still (F. L. Markley et al., "Averaging quaternions", J. Guidance, Control,
// and Dynamics 30(4), 2007, eq. 12 for the close-together case).
template <int N>
struct PoseAverage {
  float sum[N][4] = {};
  uint16_t count[N] = {};

  void clear() {
    for (int i = 0; i < N; ++i) {
      for (int k = 0; k < 4; ++k) sum[i][k] = 0.0f;
      count[i] = 0;
    }
  }

  // Adds the samples that arrived in `frame`.
  void add(const LatestSamples& latest, uint32_t frame, const BodyModel<N>& model) {
    for (int i = 0; i < model.count; ++i) {
      if (!model.segments[i].has_sensor || !latest.valid[i] || latest.frame[i] != frame) continue;
      const float* q = latest.q_world_sensor[i];
      float dot = 0.0f;
      for (int k = 0; k < 4; ++k) dot += sum[i][k] * q[k];
      const float sign = dot < 0.0f ? -1.0f : 1.0f;
      for (int k = 0; k < 4; ++k) sum[i][k] += sign * q[k];
      ++count[i];
    }
  }

  // Sets the mounting of every sensed segment with at least min_count samples; returns how many
  // it set, the others keep theirs.
  int solve(const float (*reference)[4], uint16_t min_count, BodyModel<N>* model) const {
    int calibrated = 0;
    for (int i = 0; i < model->count; ++i) {
      Segment& seg = model->segments[i];
      if (!seg.has_sensor || count[i] < min_count) continue;
      conj_multiply_normalised(sum[i], reference[i], seg.q_sensor_segment);
      ++calibrated;
    }
    return calibrated;
  }
};

}  // namespace suitkf::firmware

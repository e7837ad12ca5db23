// Sensor-to-segment calibration from a known pose: the wearer stands in it (N-pose: arms down;
// T-pose: arms out), so every segment's orientation q_world_segment is the suit table's reference
// for that pose; with the sensor's current q_world_sensor the mounting follows as
//   q_sensor_segment = conj(q_world_sensor) (x) q_world_segment_reference.
// The sensors' world frame is taken to be the model's (Y up): an error in that assumption tilts
// or turns the whole body as one, but cancels in every joint angle (parent and child sensors share
// it). Runs once per command, in float: on the FPU-less M3 it is part of the configuration path.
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

// Sets the mounting of every sensed segment that has a sample from the last `max_age_frames`
// frames (up to and including `frame`); returns how many it set. Segments without a current
// sample keep their mounting.
template <int N>
int calibrate_mounting(const float (*reference)[4], const LatestSamples& latest, uint32_t frame,
                       uint32_t max_age_frames, BodyModel<N>* model) {
  int calibrated = 0;
  for (int i = 0; i < model->count; ++i) {
    Segment& seg = model->segments[i];
    if (!seg.has_sensor || !latest.valid[i] || frame - latest.frame[i] > max_age_frames) continue;
    conj_multiply_normalised(latest.q_world_sensor[i], reference[i], seg.q_sensor_segment);
    ++calibrated;
  }
  return calibrated;
}

}  // namespace suitkf::firmware

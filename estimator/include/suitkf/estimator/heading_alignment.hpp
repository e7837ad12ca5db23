// Each sensor's heading error, estimated through the hinges (issue 17). A sensor without a
// magnetometer keeps its tilt from gravity but its heading drifts; one near steel turns by tens of
// degrees. A hinge (a knee, an elbow) turns about one axis n only, fixed in both its segments,
// so n carried into the world through the parent (R_p n) and through the child (R_c n) is one
// direction in every pose; a heading error between the two sensors turns one of them about the
// vertical. Its angle is read off the two directions' horizontal parts, and a scalar Kalman
// filter per sensor (a random walk) takes it, split between the parent's and the child's
// sensor by their variances (the diagonal form: the pair's correlation is dropped after each
// update). What the hinges cannot see is left alone: the whole body's heading (only differences
// across a hinge are observed), and the heading across a ball joint (a hip, a shoulder) - the
// two sensors of a limb move to the mean of their errors, not to the pelvis's.
//
// The same constraint as Laidig, Schauer and Seel, "Exploiting kinematic constraints to
// compensate magnetic disturbances when calculating joint angles of approximate hinge joints
// from orientation estimates of inertial sensors", ICORR 2017, which fits the heading offset of
// a hinge's two sensors over a window; here recursively, per frame, on the device.
//
// Freestanding, static allocation; the samples are corrected in place before the filter's step.
// Float and double; the variances (~1e-7 rad^2 per step) are below Q7.24's resolution, so the
// fixed-point build does not run it.
#pragma once

#include "suitkf/estimator/body_model.hpp"
#include "suitkf/estimator/quaternion.hpp"
#include "suitkf/estimator/scalar_math.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"
#include "suitkf/estimator/status.hpp"

namespace suitkf {

struct HeadingSettings {
  // The heading's random walk (rad/sqrt(s)): 0.3 deg/sqrt(s), issue 17's bench, 7 deg RMS after
  // ten minutes (the BNO080's game rotation vector: 0.5 deg/min, datasheet figure 6-12).
  float walk_rad_per_sqrt_s = 0.0052f;
  float initial_sd_rad = 0.52f;  // 30 deg: sensors strapped on facing roughly the same way
  // The spread of one frame's heading difference across a hinge: the two sensors' noise (2 deg
  // each) and a real joint's departure from a hinge, a few degrees.
  float hinge_sd_rad = 0.087f;
  // The product of the two directions' horizontal lengths below which the hinge's axis is too
  // near the vertical to show a heading (a knee of a leg lifted sideways).
  float min_horizontal = 0.1f;
  float rate_hz = 100.0f;
};

template <class S, int N = kMaxSegments>
class HeadingAlignment {
 public:
  // Every hinge whose segment and parent carry a sensor, with the model's mountings and axes
  // (call again after a calibration changes them); every correction back to none.
  Status configure(const BodyModel<N>& model, const HeadingSettings& s) {
    if (!(s.rate_hz > 0.0f) || !(s.hinge_sd_rad > 0.0f) || s.walk_rad_per_sqrt_s < 0.0f)
      return Status::kBadArgument;
    count_ = model.count;
    hinge_count_ = 0;
    for (int i = 0; i < count_; ++i) {
      const Segment& seg = model.segments[i];
      const float* m = seg.q_sensor_segment;
      mount_[i] = Quat<S>(S(m[0]), S(m[1]), S(m[2]), S(m[3]));
      turn_c_[i] = S(1);
      turn_s_[i] = S(0);
      variance_[i] = S(s.initial_sd_rad * s.initial_sd_rad);
      if (seg.parent == kNoParent || seg.joint.dof != 1 || !seg.has_sensor ||
          !model.segments[seg.parent].has_sensor)
        continue;
      Hinge& h = hinges_[hinge_count_++];
      h.parent = seg.parent;
      h.child = i;
      h.axis = Vec3<S>(S(seg.joint.axes[0][0]), S(seg.joint.axes[0][1]), S(seg.joint.axes[0][2]));
    }
    process_ = S(s.walk_rad_per_sqrt_s * s.walk_rad_per_sqrt_s / s.rate_hz);
    hinge_variance_ = S(s.hinge_sd_rad * s.hinge_sd_rad);
    min_horizontal2_ = S(s.min_horizontal * s.min_horizontal);
    return Status::kOk;
  }

  int hinges() const { return hinge_count_; }

  // One frame: every sample turned by its sensor's correction, then each hinge observed on the
  // turned samples and the corrections updated (they act from the next frame on).
  void step(FrameInput<S, N>* in) {
    for (int i = 0; i < count_; ++i) {
      corrected_[i] = false;
      variance_[i] += process_;
    }
    for (int k = 0; k < hinge_count_; ++k) {
      correct(&in->sensors[hinges_[k].parent], hinges_[k].parent);
      correct(&in->sensors[hinges_[k].child], hinges_[k].child);
    }
    for (int k = 0; k < hinge_count_; ++k) observe(hinges_[k], *in);
  }

  // The correction applied to segment i's sensor, R_Y(psi) as the cosine and sine of psi / 2
  // (the sensor's heading error is -psi).
  S half_turn_cos(int i) const { return turn_c_[i]; }
  S half_turn_sin(int i) const { return turn_s_[i]; }
  S variance(int i) const { return variance_[i]; }

 private:
  struct Hinge {
    int parent = 0, child = 0;
    Vec3<S> axis = Vec3<S>::UnitX();  // in the parent's frame at rest, and so in the child's
  };

  // q_world_sensor <- R_Y(psi) q_world_sensor, once per frame however many hinges share it.
  void correct(SensorSample<S>* sample, int i) {
    if (corrected_[i] || !(sample->flags & kHasOrientation)) return;
    corrected_[i] = true;
    const Quat<S> q = sample->q_world_sensor;
    const S c = turn_c_[i], s = turn_s_[i];
    // (c, 0, s, 0) (w, x, y, z)
    sample->q_world_sensor =
        Quat<S>(c * q[0] - s * q[2], c * q[1] + s * q[3], c * q[2] + s * q[0], c * q[3] - s * q[1]);
  }

  void observe(const Hinge& h, const FrameInput<S, N>& in) {
    const SensorSample<S>& sp = in.sensors[h.parent];
    const SensorSample<S>& sc = in.sensors[h.child];
    if (!(sp.flags & kHasOrientation) || !(sc.flags & kHasOrientation)) return;
    const Vec3<S> ap = rotate(multiply(sp.q_world_sensor, mount_[h.parent]), h.axis);
    const Vec3<S> ac = rotate(multiply(sc.q_world_sensor, mount_[h.child]), h.axis);
    // The angle about +Y that turns ac's horizontal part onto ap's: sine from the cross product,
    // the side from the dot (beyond 90 deg the sine saturates, so that a flipped sensor is turned
    // back rather than held at 180).
    const S cross = ac[2] * ap[0] - ac[0] * ap[2];
    const S dot = ac[0] * ap[0] + ac[2] * ap[2];
    const S w2 = (ac[0] * ac[0] + ac[2] * ac[2]) * (ap[0] * ap[0] + ap[2] * ap[2]);
    if (!(w2 > min_horizontal2_)) return;
    const S w = math::sqrt(w2);
    S delta = cross / w;
    if (dot < S(0)) delta = delta < S(0) ? S(-1) : S(1);
    // The measurement 0 = delta(psi), with d delta / d psi_parent = +1, / d psi_child = -1.
    S& pp = variance_[h.parent];
    S& pc = variance_[h.child];
    const S total = pp + pc + hinge_variance_ / w;
    turn(h.parent, -pp * delta / total);
    turn(h.child, pc * delta / total);
    pp -= pp * pp / total;
    pc -= pc * pc / total;
  }

  // psi += d, on the half-angle's cosine and sine (no trigonometry: d is small after the first
  // frames; the first ones' error is taken up by the next).
  void turn(int i, S d) {
    const S half = d * S(0.5f);
    const S c = turn_c_[i], s = turn_s_[i];
    const S nc = c - s * half, ns = s + c * half;
    const S inv = S(1) / math::sqrt(nc * nc + ns * ns);
    turn_c_[i] = nc * inv;
    turn_s_[i] = ns * inv;
  }

  int count_ = 0;
  int hinge_count_ = 0;
  Hinge hinges_[N];
  Quat<S> mount_[N];
  S turn_c_[N] = {};
  S turn_s_[N] = {};
  S variance_[N] = {};
  bool corrected_[N] = {};
  S process_ = S(0);
  S hinge_variance_ = S(0);
  S min_horizontal2_ = S(0);
};

}  // namespace suitkf

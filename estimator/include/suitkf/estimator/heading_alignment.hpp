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
// Float, double and fixed point: the variances are held times kVarianceScale, 256 in fixed point
// (a step's walk, 2.7e-7 rad^2, would be 4.5 of Q7.24's steps; scaled, 1160; the largest, the
// start's 0.27 rad^2, scaled 69, within Q7.24's range of 128). The device loop leaves it off in
// fixed point for now (firmware/estimation.hpp).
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
  // The fastest a correction turns (rad/s) once its hinge is acquired: twice a magnetic
  // disturbance's 30 deg in its 1-s ramp (the simulator's model, sim/sensor_model.hpp). A heading
  // error moves no faster, and a correction that jumps would be a jump of the sample, which the
  // filter's gate rejects as an outlier. The acquisition (a hinge's first observation, on the
  // frame the filter starts from) takes up the offset at once.
  float max_turn_rad_per_s = 1.05f;
  float rate_hz = 100.0f;
  // Frames between two observations of one hinge. The hinges take turns, a frame observing every
  // observe_every-th of them: a heading error moves over seconds (the walk above, a disturbance's
  // ramp), and the device's frame budget holds the cost of one frame (M4F: 552 instructions for
  // the suit's four hinges in one frame, suitkf bench firmware).
  int observe_every = 2;
};

template <class S, int N = kMaxSegments>
class HeadingAlignment {
 public:
  static constexpr float kVarianceScale = kIsFixedPoint<S> ? 256.0f : 1.0f;

  // Every hinge whose segment and parent carry a sensor, with the model's mountings and axes
  // (call again after a calibration changes them); every correction back to none.
  Status configure(const BodyModel<N>& model, const HeadingSettings& s) {
    if (!(s.rate_hz > 0.0f) || !(s.hinge_sd_rad > 0.0f) || s.walk_rad_per_sqrt_s < 0.0f ||
        !(s.max_turn_rad_per_s > 0.0f) || s.observe_every < 1 || s.observe_every > N)
      return Status::kBadArgument;
    // One observation of a hinge stands for observe_every frames of turning.
    max_turn_ = S(s.max_turn_rad_per_s * static_cast<float>(s.observe_every) / s.rate_hz);
    observe_every_ = s.observe_every;
    phase_ = 0;
    started_ = false;
    count_ = model.count;
    hinge_count_ = 0;
    for (int i = 0; i < count_; ++i) {
      const Segment& seg = model.segments[i];
      const float* m = seg.q_sensor_segment;
      mount_[i] = Quat<S>(S(m[0]), S(m[1]), S(m[2]), S(m[3]));
      turn_c_[i] = S(1);
      turn_s_[i] = S(0);
      variance_[i] = S(s.initial_sd_rad * s.initial_sd_rad * kVarianceScale);
      if (seg.parent == kNoParent || seg.joint.dof != 1 || !seg.has_sensor ||
          !model.segments[seg.parent].has_sensor)
        continue;
      Hinge& h = hinges_[hinge_count_++];
      h.parent = seg.parent;
      h.child = i;
    }
    set_axes(model);
    sensor_count_ = 0;
    for (int i = 0; i < count_; ++i) {
      bool in_hinge = false;
      for (int k = 0; k < hinge_count_; ++k)
        in_hinge = in_hinge || hinges_[k].parent == i || hinges_[k].child == i;
      if (in_hinge) sensors_[sensor_count_++] = i;
    }
    process_ = S(s.walk_rad_per_sqrt_s * s.walk_rad_per_sqrt_s / s.rate_hz * kVarianceScale);
    hinge_variance_ = S(s.hinge_sd_rad * s.hinge_sd_rad * kVarianceScale);
    min_horizontal2_ = S(s.min_horizontal * s.min_horizontal);
    return Status::kOk;
  }

  // The hinges' axes from the model again (a functional calibration measured them), the
  // corrections and their variances kept: no frame is lost to it.
  void set_axes(const BodyModel<N>& model) {
    for (int k = 0; k < hinge_count_; ++k) {
      Hinge& h = hinges_[k];
      const float* n = model.segments[h.child].joint.axes[0];
      const Vec3<S> axis = Vec3<S>(S(n[0]), S(n[1]), S(n[2]));
      // R_world_segment n = R_world_sensor (R_sensor_segment n): the axis in each sensor's frame.
      h.axis_parent_sensor = rotate(mount_[h.parent], axis);
      h.axis_child_sensor = rotate(mount_[h.child], axis);
    }
  }

  // Whether the hinge of child segment `segment` is observed (a joint whose constraint weight is
  // 0 runs without its body model: a calibration take measures that model). Off, its sensors
  // keep their corrections and the variances grow.
  void set_observed(int segment, bool on) {
    for (int k = 0; k < hinge_count_; ++k)
      if (hinges_[k].child == segment) hinges_[k].observed = on;
  }

  int hinges() const { return hinge_count_; }

  // One frame: a hinge not yet acquired is observed on the samples as they come (after a
  // configure the filter starts from this frame too, so the offset taken up is no jump to it);
  // then every sample turned by its sensor's correction, and this frame's share of the hinges
  // observed on the turned samples, the corrections updated (they act from the next frame on).
  void step(FrameInput<S, N>* in) {
    for (int k = 0; k < hinge_count_; ++k) {
      Hinge& h = hinges_[k];
      // Only the filter's first frame takes an offset at once; a hinge first seen later (a
      // sensor silent at the start) turns at the limit like any other.
      if (!h.acquired && h.observed) h.acquired = observe(h, *in, started_);
    }
    started_ = true;
    for (int k = 0; k < sensor_count_; ++k) {
      const int i = sensors_[k];
      variance_[i] += process_;
      correct(&in->sensors[i], i);
    }
    for (int k = phase_; k < hinge_count_; k += observe_every_)
      if (hinges_[k].observed && hinges_[k].acquired) observe(hinges_[k], *in, true);
    phase_ = phase_ + 1 < observe_every_ ? phase_ + 1 : 0;
  }

  // The correction applied to segment i's sensor, R_Y(psi) as the cosine and sine of psi / 2
  // (the sensor's heading error is -psi).
  S half_turn_cos(int i) const { return turn_c_[i]; }
  S half_turn_sin(int i) const { return turn_s_[i]; }
  // The correction's variance (rad^2).
  double variance(int i) const { return math::to_double(variance_[i]) / kVarianceScale; }

 private:
  struct Hinge {
    int parent = 0, child = 0;
    bool observed = true;
    bool acquired = false;  // observed once since the configure
    // The axis (the same in the parent's and the child's segment frame at rest) in each sensor's.
    Vec3<S> axis_parent_sensor = Vec3<S>::UnitX();
    Vec3<S> axis_child_sensor = Vec3<S>::UnitX();
  };

  // The horizontal components (x, z) of R(q) v: v + w t + u x t, t = 2 u x v, u = (x, y, z).
  static void horizontal(const Quat<S>& q, const Vec3<S>& v, S* x, S* z) {
    const S tx = S(2) * (q[2] * v[2] - q[3] * v[1]);
    const S ty = S(2) * (q[3] * v[0] - q[1] * v[2]);
    const S tz = S(2) * (q[1] * v[1] - q[2] * v[0]);
    *x = v[0] + q[0] * tx + (q[2] * tz - q[3] * ty);
    *z = v[2] + q[0] * tz + (q[1] * ty - q[2] * tx);
  }

  // q_world_sensor <- R_Y(psi) q_world_sensor.
  void correct(SensorSample<S>* sample, int i) {
    if (!(sample->flags & kHasOrientation)) return;
    const Quat<S> q = sample->q_world_sensor;
    const S c = turn_c_[i], s = turn_s_[i];
    // (c, 0, s, 0) (w, x, y, z)
    sample->q_world_sensor =
        Quat<S>(c * q[0] - s * q[2], c * q[1] + s * q[3], c * q[2] + s * q[0], c * q[3] - s * q[1]);
  }

  // False when the hinge was not observable in this frame (a sample missing, its axis vertical).
  bool observe(const Hinge& h, const FrameInput<S, N>& in, bool limit) {
    const SensorSample<S>& sp = in.sensors[h.parent];
    const SensorSample<S>& sc = in.sensors[h.child];
    if (!(sp.flags & kHasOrientation) || !(sc.flags & kHasOrientation)) return false;
    S px, pz, cx, cz;
    horizontal(sp.q_world_sensor, h.axis_parent_sensor, &px, &pz);
    horizontal(sc.q_world_sensor, h.axis_child_sensor, &cx, &cz);
    // The angle about +Y that turns the child's horizontal part onto the parent's: sine from the
    // cross product, the side from the dot (beyond 90 deg the sine saturates, so that a flipped
    // sensor is turned back rather than held at 180).
    const S cross = cz * px - cx * pz;
    const S dot = cx * px + cz * pz;
    const S w2 = (cx * cx + cz * cz) * (px * px + pz * pz);
    if (!(w2 > min_horizontal2_)) return false;
    const S inv_w = S(1) / math::sqrt(w2);
    S delta = cross * inv_w;
    if (dot < S(0)) delta = delta < S(0) ? S(-1) : S(1);
    // The measurement 0 = delta(psi), with d delta / d psi_parent = +1, / d psi_child = -1.
    S& pp = variance_[h.parent];
    S& pc = variance_[h.child];
    const S inv_total = S(1) / (pp + pc + hinge_variance_ * inv_w);
    S gain_p = pp * inv_total, gain_c = pc * inv_total;
    // Beyond the fastest turn both gains shrink by one factor: the variances fall by the share of
    // the correction taken, so that the rest is still taken quickly in the next frames.
    const S largest = math::abs((gain_p > gain_c ? gain_p : gain_c) * delta);
    if (limit && largest > max_turn_) {
      const S share = max_turn_ / largest;
      gain_p *= share;
      gain_c *= share;
    }
    turn(h.parent, -gain_p * delta);
    turn(h.child, gain_c * delta);
    pp -= pp * gain_p;
    pc -= pc * gain_c;
    return true;
  }

  // psi += d, on the half-angle's cosine and sine: no trigonometry (once acquired d is at most
  // max_turn_, 1.2 deg at the suit's rate; the acquisition's larger turn falls short by
  // d - 2 atan(d / 2), which the next observations take up) and no square root (the norm, 1 +
  // d^2/4 off unit, back by one Newton step of 1/sqrt, 1.5 - n^2 / 2).
  void turn(int i, S d) {
    const S half = d * S(0.5f);
    const S c = turn_c_[i], s = turn_s_[i];
    const S nc = c - s * half, ns = s + c * half;
    const S k = S(1.5f) - S(0.5f) * (nc * nc + ns * ns);
    turn_c_[i] = nc * k;
    turn_s_[i] = ns * k;
  }

  int count_ = 0;
  int hinge_count_ = 0;
  Hinge hinges_[N];
  Quat<S> mount_[N];
  S turn_c_[N] = {};
  S turn_s_[N] = {};
  S variance_[N] = {};   // times kVarianceScale
  int sensors_[N] = {};  // the segments of a hinge, each once
  int sensor_count_ = 0;
  int observe_every_ = 1;
  bool started_ = false;  // a frame stepped since the configure
  int phase_ = 0;            // the first hinge observed in this frame
  S process_ = S(0);         // times kVarianceScale
  S max_turn_ = S(0);        // rad per observation
  S hinge_variance_ = S(0);  // times kVarianceScale
  S min_horizontal2_ = S(0);
};

}  // namespace suitkf

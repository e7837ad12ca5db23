// Hierarchical filtering of a whole body (METHOD.md, end of 2.3): one rotation filter per segment,
// run down the tree root first; while a segment is filtered, every other segment's current
// estimate is held constant. Sensors deliver global orientations (q_world_sensor); this class
// turns them into the parent-relative measurements the per-segment filters need, using the
// parent's estimate of this frame.
//
// Static storage only: capacity N is a compile-time constant; the body model is owned by the
// caller (a constexpr table in flash on the MCU) and must outlive the filter.
#pragma once

#include <cstdint>

#include "suitkf/estimator/body_model.hpp"
#include "suitkf/estimator/constraint_table.hpp"
#include "suitkf/estimator/foot_contact.hpp"
#include "suitkf/estimator/output_constraints.hpp"
#include "suitkf/estimator/parent_reference.hpp"
#include "suitkf/estimator/rotation_filter.hpp"
#include "suitkf/estimator/translation_filter.hpp"

namespace suitkf {

// The process noise of sensor_noise_settings at rest, its growth with the joint's speed (rad/s),
// and its outlier gate (a Mahalanobis distance: 5 keeps chance rejections of Gaussian noise below
// 1e-4). The process noise is human motion's, so it is a property of the body in SI units, not of
// the suit's rate: the spectral density of the angular acceleration, rad^2/s^3 (the rate's
// variance grows by it times dt a step). Chosen once on the CMU clips at their 120 Hz as
// 3e-6 (rad/frame)^2 per frame (docs/results.md), 3e-6 * 120^3; a per-frame constant would have
// given a 100 Hz suit 58 % of it, and a bandwidth a sixth lower.
constexpr float kHumanMotionProcessNoiseDensity = 5.184f;
constexpr float kHumanMotionSpeedRadS = 0.5f;
// The innovation-driven process noise's time (FilterSettings::innovation_adapt_time_s): about
// how long a limb's acceleration keeps its sign at a swing's turn or a step's start (a tenth of a
// second; a walking stride lasts about a second).
constexpr float kHumanMotionAdaptTimeS = 0.1f;
constexpr float kDefaultOutlierGate = 5.0f;
// The uncertainty is this many times the sensor's variance: the relative measurement also carries
// the parent's estimation error, and the constant angular velocity model leaves the motion's
// acceleration out. Measured on the CMU clips (suitkf bench accuracy, 1 and 3 deg): with the bare
// variance and a constant process noise the filter is 22 to 24 % worse than a tuned One Euro at
// equal jitter (docs/results.md, "Accuracy against the filters people use").
constexpr float kNoiseUncertaintyFactor = 10.0f;

// Where the joint constraints act. kInFilter: as the paper's pseudo-measurements on each
// segment's filter state, so that they shape the next prediction too. kOnOutput: on a copy of
// each segment's posterior, the estimate the filter publishes, while the recursion goes on with
// the measurements alone (estimate projection: D. Simon and T. L. Chia, "Kalman filtering with
// state equality constraints", IEEE Trans. Aerospace and Electronic Systems 38(1), 2002; D. Simon,
// "Kalman filtering with state constraints: a survey of linear and nonlinear algorithms", IET
// Control Theory & Applications 4(8), 2010, sec. 2.3). Fed back, a constraint the wearer's body
// does not obey collapses the state's covariance across the joint and drags the joint for good
// (with a gyro the orientation's gain is a few thousandths and the error never returns); on the
// output it costs at most that frame, and with the constraints' gate not even that.
enum class ConstraintStage : uint8_t { kInFilter, kOnOutput };

// The filter's numbers. The noise knobs are per frame, as in the paper (dt = 1 frame), so that a
// setting means the same smoothing at any suit rate; configure() converts them to the state's
// SI units (rad/s, m/s) for rate_hz.
struct FilterSettings {
  float rate_hz = 120.0f;
  // The paper's measurement uncertainty (motion resolution): variance of each quaternion
  // component. 0 reproduces the input exactly (paper fig. 4, curve A); the paper shows 0.001 to
  // 0.5. 0.005 is the default: with the constraints on, every shipped CMU clip keeps its hinge
  // motion within 5 percent of its range (suitkf figures) while the jitter of 2 deg sensor noise
  // falls to the clean clip's own (./scripts/demo).
  float measurement_uncertainty = 0.005f;
  // Angular-velocity random walk, (rad/frame)^2 per frame. With the uncertainty above this sets
  // the bandwidth, about (q/r)^(1/4) rad per frame (0.3 rad/frame, 6 Hz at 120 Hz by default).
  float process_noise_rate = 1e-4f;
  // Small variance per step on each quaternion component: keeps P positive definite when the
  // uncertainty is 0 and models what constant angular velocity leaves out.
  float process_noise_quat = 1e-7f;
  float gyro_noise_rad_s = 0.05f;         // gyro white noise (standard deviation); typical MEMS
  float position_uncertainty_m2 = 1e-4f;  // root position measurement variance
  float process_noise_position = 1e-8f;   // m^2 per frame, beside the velocity random walk
  float process_noise_velocity = 1e-5f;   // (m/frame)^2 per frame
  float initial_rate_variance = 4.0f;     // (rad/s)^2 at the first sample: 2 rad/s std
  // Samples whose quaternion norm is further than this from 1 are rejected as corrupt.
  float max_norm_error = 0.05f;
  // Outlier gate (0: off, the filter as before). A sample whose innovation y = z - q(-) has
  // |y|^2 > gate^2 tr(P_qq(-) + r I4) / 4, a Mahalanobis distance above `gate` with the
  // innovation covariance taken as isotropic (no inverse, no division), is rejected
  // (kRejectedOutlier). It needs r to be the sensor's real variance (sensor_noise_settings): the
  // default motion-resolution uncertainty 0.005 is so wide that the gate passes 45-degree jumps.
  float outlier_gate = 0.0f;
  // Re-acquisition after a real fast motion: a sample that fails the gate after this many failing
  // samples in a row, each within one step's largest rotation (kMaxRotationPerStepRad) of the
  // one before as the sensor's global orientation, is a fresh start; so is the first failing sample
  // after this many frames without any (a long outage). The gate costs at most this many frames of
  // a genuine step, and a burst of unrelated outliers (a sensor's garbage) is never taken for one:
  // it is predicted through.
  uint16_t outlier_reacquire_frames = 4;
  // Speed-dependent process noise (0: off, the rate's process noise is constant). Otherwise each
  // segment's rate process noise is process_noise_rate (1 + (|Omega| / this)^2), Omega its
  // estimated rate relative to the parent (rad/s), the factor capped at 101: a still joint (the
  // spine) is smoothed hard, a swinging limb followed. The cap keeps Q7.24 in range.
  float process_noise_speed_rad_s = 0.0f;
  // Innovation-driven process noise (0: off), for a segment without a gyro sample in the frame.
  // Each segment keeps the running mean m of its innovations y = z - q(-) over about this time;
  // a model that follows the motion leaves them white and m near 0 (an optimal filter's
  // innovations are white: R. K. Mehra, "On the identification of variances and adaptive Kalman
  // filtering", IEEE Trans. Automatic Control 15(2), 1970), one that lags a limb's acceleration
  // (the constant-velocity model at a swing's turn, where the speed term is at its least) leaves
  // a run of one sign, and |m|^2 grows beyond white noise's alpha / (2 - alpha) tr(S), alpha the
  // mean's weight a frame, S the innovations' covariance with the sensors' own variance (the
  // rule's without kNoiseUncertaintyFactor). While it is beyond, a factor on the segment's rate
  // process noise grows (with the speed factor, capped as it is); while within, it falls back to
  // 1: the filter opens until it follows (the fading factor of the adaptive fading and strong
  // tracking filters: Q. Xia et al., "Adaptive fading Kalman filter with an application",
  // Automatica 30(8), 1994; D. H. Zhou and P. M. Frank, "Strong tracking filtering of nonlinear
  // time-varying stochastic systems with coloured noise", Int. J. Control 65(2), 1997). A gyro
  // measures the rate itself: those segments keep the plain process noise.
  float innovation_adapt_time_s = 0.0f;
  // What a segment's parent-relative measurement is taken against (false: the paper's hierarchy).
  // False: the parent's estimate of this frame, z = conj(q_world_parent(+)) q_world_segment; the
  // parent's estimation error, low-pass and so correlated from frame to frame, then enters the
  // child's measurement and, once tracked, its joint angle. True: the parent's own sample of this
  // frame where it was accepted (the estimate otherwise), z = conj(m_parent) m_segment, whose
  // error is the two sensors' white noise, with the two uncertainties added as its variance. The
  // global orientations are composed from the estimates either way. On the CMU clips it lowers the
  // joint-angle error by 12 % at 1 degree and 14 % at 3 degrees of sensor noise (suitkf bench
  // accuracy, its ablation rows).
  bool parent_sample_reference = false;
  // With parent_sample_reference: the reference is the blend of the parent's estimate and sample
  // that leaves the least error in the joint angle, from the two filters' variances
  // (parent_reference.hpp), instead of the sample alone. The sample's white error counts twice in
  // the joint angle, the estimate's slow error once; the blend weighs the one against the other.
  bool parent_reference_blend = false;
  ConstraintStage constraint_stage = ConstraintStage::kInFilter;
  // What a gyro sample is. False: the rate at the sample's instant, fused after the step's
  // prediction. True: the mean rate over the step ending at the sample, what a sensor's strapdown
  // integration delivers (Xsens' orientation increment dq over [previous, this sample), from
  // which its rate of turn at the output rate follows; a decimated gyro is near it), and what
  // the constant-velocity step needs: it updates Omega before the prediction. Taken as the
  // instant's rate, it lags the motion by half a step and the prediction that uses the last
  // step's rate by a whole one (docs/results.md: 9.5 ms and 1.2 deg on noise-free input).
  bool gyro_interval_mean = false;
};

// Settings for a sensor of the stated white orientation noise (degrees, standard deviation per
// axis, from its datasheet), for users without ground truth: the measurement uncertainty follows
// that noise's variance per quaternion component (a rotation error e moves a unit quaternion by
// e/2: (noise/2)^2, times kNoiseUncertaintyFactor), the outlier gate is on, and the rate's
// process noise is that of human motion (small at rest, growing with the joint's speed), the same
// at every noise level and, in SI units, at base.rate_hz as at any other; each relative measurement
// is taken against the parent's own sample, so that its variance is the two sensors', blended with
// the parent's estimate by their variances (parent_sample_reference, parent_reference_blend). 0
// degrees: uncertainty 0 (the input reproduced) and no gate.
constexpr FilterSettings sensor_noise_settings(float noise_deg, FilterSettings base = {}) {
  const float noise_rad = noise_deg * 0.017453292519943295f;
  base.measurement_uncertainty = kNoiseUncertaintyFactor * noise_rad * noise_rad / 4.0f;
  base.process_noise_rate =
      kHumanMotionProcessNoiseDensity / (base.rate_hz * base.rate_hz * base.rate_hz);
  base.process_noise_speed_rad_s = kHumanMotionSpeedRadS;
  base.outlier_gate = noise_deg > 0.0f ? kDefaultOutlierGate : 0.0f;
  base.parent_sample_reference = true;
  base.parent_reference_blend = true;
  return base;
}

// Settings for a capture whose noise is on each joint's parent-relative rotation, of the stated
// degrees per axis (optical motion capture solved onto a skeleton): as sensor_noise_settings,
// but each relative measurement is taken against the parent's sample alone, without the blend
// with its estimate. There conj(m_parent) m_segment is the captured joint rotation itself: the
// parent's noise cancels out of it (the child's global orientation carries it too), so its
// error is the joint's own white noise, the filter model's assumption, where the blend would mix
// the parent's correlated estimation error back in (suitkf bench accuracy, joint noise model:
// the blend's row is the worse one there).
constexpr FilterSettings joint_noise_settings(float noise_deg, FilterSettings base = {}) {
  base = sensor_noise_settings(noise_deg, base);
  base.parent_reference_blend = false;
  return base;
}

// |q1 - q2|^2 of two unit quaternions kMaxRotationPerStepRad (1 rad) apart, 4 sin^2(1 rad / 4):
// a constant, so that no libm sine (whose last bit differs between the host's and newlib's) enters
// the fixed-point image's arithmetic (skeleton_filter_test checks it against its definition).
constexpr float kMaxStepQuaternionDistance2 = 0.24483487621f;

// A discontinuity of the whole body (a clip start, a cut, a suit switched on in another pose):
// with the outlier gate on, a frame in which at least kDiscontinuityMinSegments sensed segments,
// and at least a kDiscontinuityShare of them, have samples more than kDiscontinuityJumpRad
// (45 degrees) from their last output. Sensor spikes are independent per sensor, so they never
// make one. It is asked when a sample first fails its gate in a frame (so it costs nothing in
// the others); from that segment on, every segment with a sample starts afresh from it at once,
// instead of a failing one after outlier_reacquire_frames (issue 16: a clip start held the arms
// in the T-pose for 4 frames, 90 degrees off). |q1 - q2|^2 of unit quaternions 45 degrees
// apart, 4 sin^2(pi / 16).
constexpr float kDiscontinuityQuaternionDistance2 = 0.15224093498f;
constexpr int kDiscontinuityMinSegments = 3;
constexpr int kDiscontinuityShare = 4;  // a quarter

enum SampleFlags : uint8_t { kHasOrientation = 1u << 0, kHasRate = 1u << 1 };

template <class S>
struct SensorSample {
  Quat<S> q_world_sensor = quat_identity<S>();
  Vec3<S> rate_sensor_rad_s = Vec3<S>::Zero();  // gyro, sensor frame
  uint8_t flags = 0;
};

// One frame of input: a sample per segment (ignored for segments without a sensor), the root
// position if measured, and which contact points of the constraint table touch the floor.
template <class S, int N>
struct FrameInput {
  SensorSample<S> sensors[N];
  Vec3<S> root_position_m = Vec3<S>::Zero();
  bool has_root_position = false;
  uint8_t contacts = 0;  // bit c: contact point c is on the floor
};

enum class SampleStatus : uint8_t {
  kUpdated,            // a valid sample was used this frame
  kStale,              // no sample this frame: predicted only
  kRejectedNonFinite,  // the sample had NaN/inf: predicted only
  kRejectedNotUnit,    // the sample's norm was far from 1: predicted only
  kNoSensor,           // the segment carries no sensor: predicted only
  kRejectedOutlier,    // the orientation failed the outlier gate: predicted (and gyro) only
};

// Six bytes a segment (the 23-segment float filter stays within 8 KiB; docs/results.md).
struct SegmentReport {
  SampleStatus status = SampleStatus::kStale;
  bool initialized = false;   // a first sample has been seen
  uint16_t stale_frames = 0;  // frames since the last accepted sample (saturates)
  uint16_t outliers = 0;      // samples rejected by the outlier gate since configure (saturates)
};

// SegmentFilter is the per-segment rotation filter: RotationFilter<S>, or a baseline with the same
// interface (reset, predict, update_quaternion, update_rate, quaternion, rate) for comparisons.
template <class S, int N = kMaxSegments, class SegmentFilter = RotationFilter<S>>
class SkeletonFilter {
 public:
  // Binds the model (validated), the settings and optionally the constraints (null: none; both
  // caller-owned and outliving the filter); resets every state.
  Status configure(const BodyModel<N>* model, const FilterSettings& settings,
                   ConstraintTable<S, N>* constraints = nullptr) {
    if (model == nullptr) return Status::kBadArgument;
    const Status st = model->validate();
    if (st != Status::kOk) return st;
    if (!(settings.rate_hz > 0.0f) || !(settings.measurement_uncertainty >= 0.0f) ||
        !(settings.outlier_gate >= 0.0f) || !(settings.process_noise_speed_rad_s >= 0.0f) ||
        !(settings.innovation_adapt_time_s >= 0.0f))
      return Status::kBadArgument;
    model_ = model;
    constraints_ = constraints;
    if (constraints_ != nullptr) {
      for (int c = 0; c < kMaxContactPoints; ++c) constraints_->anchored[c] = false;
    }
    period_s_ = S(1.0f / settings.rate_hz);
    min_norm2_ = S((1.0f - settings.max_norm_error) * (1.0f - settings.max_norm_error));
    max_norm2_ = S((1.0f + settings.max_norm_error) * (1.0f + settings.max_norm_error));
    process_position_ = S(settings.process_noise_position);
    const float rate2 = settings.rate_hz * settings.rate_hz;
    process_velocity_ = S(settings.process_noise_velocity * rate2);
    position_variance_ = S(settings.position_uncertainty_m2);
    initial_rate_variance_ = S(settings.initial_rate_variance);
    gate_quarter_ = S(settings.outlier_gate * settings.outlier_gate / 4.0f);
    gate_on_ = settings.outlier_gate > 0.0f;
    reacquire_frames_ = settings.outlier_reacquire_frames;
    max_step2_ = S(kMaxStepQuaternionDistance2);
    speed_on_ = settings.process_noise_speed_rad_s > 0.0f;
    parent_sample_ = settings.parent_sample_reference;
    on_output_ = settings.constraint_stage == ConstraintStage::kOnOutput;
    blend_ = settings.parent_sample_reference && settings.parent_reference_blend;
    gyro_interval_mean_ = settings.gyro_interval_mean;
    half_period_s_ = S(0.5f / settings.rate_hz);
    innovation_on_ = settings.innovation_adapt_time_s > 0.0f;
    if (innovation_on_) {
      const float a = 1.0f / (settings.innovation_adapt_time_s * settings.rate_hz);
      const float alpha = a < 1.0f ? a : 1.0f;
      innovation_alpha_ = S(alpha);
      innovation_white_share_ = S(alpha / (2.0f - alpha));  // E|m|^2 / E|y|^2 of white y
    }
    if (speed_on_) {
      const float w0 = settings.process_noise_speed_rad_s;
      inv_speed2_ = S(1.0f / (w0 * w0));
      max_speed2_ = S(kSpeedCap * kSpeedCap * w0 * w0);
    }
    noise_ =
        RotationNoise<S>{S(settings.process_noise_quat), S(settings.process_noise_rate * rate2),
                         S(0), S(settings.gyro_noise_rad_s * settings.gyro_noise_rad_s)};
    for (int i = 0; i < model->count; ++i) {
      uncertainty_[i] = S(settings.measurement_uncertainty);
      const float* m = model->segments[i].q_sensor_segment;
      q_sensor_segment_[i] = normalized(Quat<S>(S(m[0]), S(m[1]), S(m[2]), S(m[3])));
      mounted_identity_[i] = m[0] == 1.0f && m[1] == 0.0f && m[2] == 0.0f && m[3] == 0.0f;
      reports_[i] = SegmentReport{};
      adaptation_[i] = ConstraintAdaptation<S>{};
      failing_run_[i] = 0;
      suspect_run_[i] = 0;
      innovation_mean_[i].setZero();
      innovation_factor_[i] = S(1);
      last_failing_[i] = quat_identity<S>();
      reacquisitions_ = 0;
      rotation_[i].reset(quat_identity<S>(), S(1), S(settings.initial_rate_variance));
      q_world_[i] = quat_identity<S>();
      rate_world_[i].setZero();
    }
    for (int i = 0; i < model->count; ++i) has_children_[i] = false;
    for (int i = 0; i < model->count; ++i) {
      const int16_t p = model->segments[i].parent;
      int children = 0;
      for (int k = 0; k < model->count; ++k) children += model->segments[k].parent == p ? 1 : 0;
      only_child_of_sensed_[i] = p != kNoParent && children == 1 && model->segments[p].has_sensor;
      if (p != kNoParent) has_children_[p] = true;
    }
    translation_initialized_ = false;
    translation_.reset(Vec3<S>::Zero(), S(1), S(1));
    return Status::kOk;
  }

  // The per-segment motion resolution knob (variance of each quaternion component).
  Status set_measurement_uncertainty(int segment, S uncertainty) {
    if (segment < 0 || segment >= count() || uncertainty < S(0)) return Status::kBadArgument;
    uncertainty_[segment] = uncertainty;
    return Status::kOk;
  }
  void set_measurement_uncertainty_all(S uncertainty) {
    for (int i = 0; i < count(); ++i) set_measurement_uncertainty(i, uncertainty);
  }

  // One frame: predict every segment, update those with a valid sample and apply the joint
  // constraints, root first; then the root translation, with the foot contacts (which need this
  // frame's rotations).
  void step(const FrameInput<S, N>& in) {
    // Each segment's accepted global orientation of this frame, with its prior variance and gain
    // for the blend (parent_sample_reference, parent_reference_blend), on the stack: the filter
    // object stays within its 8 KiB.
    ParentSample<S> sampled[N];
    // The global orientations of the filter states (the references of the children's relative
    // measurements); the published ones (q_world_) differ where the constraints act on the output.
    Quat<S> state_world[N];
    // Whether the frame is a whole-body jump is only asked when a sample first fails its gate.
    frame_in_ = &in;
    jump_checked_ = false;
    discontinuity_ = false;
    for (int i = 0; i < count(); ++i) step_segment(i, in.sensors[i], sampled, state_world);
    // The frame's question ends with it: step_segment_with_parent (the smoother's segment-major
    // pass) has no frame to ask about.
    frame_in_ = nullptr;
    discontinuity_ = false;
    step_translation(in);
  }

  // World position of a point given in a segment's frame (foot_contact.hpp).
  Vec3<S> world_point(int segment, const Vec3<S>& offset_in_segment) const {
    return suitkf::world_point(*model_, q_world_, translation_.position(), segment,
                               offset_in_segment);
  }

  int count() const { return model_ == nullptr ? 0 : model_->count; }
  const BodyModel<N>& model() const { return *model_; }
  // The published parent-relative rotation (the state's, unless the constraints act on the output).
  Quat<S> q_parent_segment(int i) const {
    if (!on_output_) return rotation_[i].quaternion();
    const int16_t parent = model_->segments[i].parent;
    return parent == kNoParent ? q_world_[i] : multiply(conjugate(q_world_[parent]), q_world_[i]);
  }
  const Quat<S>& q_world_segment(int i) const { return q_world_[i]; }
  // Angular velocity relative to the parent, segment frame, rad/s.
  Vec3<S> rate_rad_s(int i) const { return rotation_[i].rate(); }
  const SegmentFilter& rotation_filter(int i) const { return rotation_[i]; }
  const TranslationFilter<S>& translation_filter() const { return translation_; }
  Vec3<S> root_position_m() const { return translation_.position(); }
  const SegmentReport& report(int i) const { return reports_[i]; }
  // Fresh starts of a segment after outlier_reacquire_frames, all segments, since configure.
  uint32_t reacquisitions() const { return reacquisitions_; }

 private:
  void step_translation(const FrameInput<S, N>& in) {
    translation_.predict(process_position_, process_velocity_, period_s_);
    if (in.has_root_position && all_finite(in.root_position_m)) {
      if (!translation_initialized_) {
        translation_.reset(in.root_position_m, position_variance_, process_velocity_);
        translation_initialized_ = true;
      } else {
        translation_.update_position(in.root_position_m, position_variance_);
      }
    }
    if (constraints_ != nullptr) {
      apply_contacts(*model_, q_world_, in.contacts, constraints_, &translation_);
      reconcile_contacts(in.contacts);
    }
  }

  // The segments from `foot` up to the root's child, foot first; returns how many.
  int chain_below_root(int foot, int* chain) const {
    int length = 0;
    for (int i = foot; i > 0; i = model_->segments[i].parent) chain[length++] = i;
    return length;
  }

  // Where contact point c is held: its anchor, on the floor.
  static Vec3<S> contact_target(const ConstraintTable<S, N>& t, int c) {
    Vec3<S> target = t.anchor[c];
    target[t.up_axis] = t.floor_height;
    return target;
  }

  // What the root cannot satisfy (both feet down, at odds), the legs do: for each point in contact,
  // each segment of its chain below the root, top down, gets the point's position as a
  // pseudo-measurement (the joint-position constraint of METHOD.md 2.4) with the others held
  // constant, then its joint constraints again; the chain's global orientations follow.
  void reconcile_contacts(uint8_t contacts) {
    if (on_output_) {
      reconcile_contacts_on_output(contacts);
      return;
    }
    const ConstraintTable<S, N>& t = *constraints_;
    for (int c = 0; c < t.contact_count; ++c) {
      if (!(contacts & (1u << c)) || !t.anchored[c]) continue;
      const int foot = t.contact_segment[c];
      int chain[N];
      const int length = chain_below_root(foot, chain);
      const Vec3<S> target = contact_target(t, c);
      // Top down, so each segment's point-from-joint vector uses only the rotations below it,
      // which this pass has not changed yet: one copy of them serves the whole chain.
      Quat<S> q_rel[N];
      for (int i = 0; i < count(); ++i) q_rel[i] = rotation_[i].quaternion();
      for (int k = length - 1; k >= 0; --k) {
        const int seg = chain[k];
        if (!reports_[seg].initialized) continue;
        const Vec3<S> error = world_point(foot, t.contact_offset[c]) - target;
        const Vec3<S> d = point_from_joint(*model_, q_rel, seg, foot, t.contact_offset[c]);
        const Quat<S> q_world_parent = q_world_[model_->segments[seg].parent];
        const Mat34<S> jacobian = rotation_matrix(q_world_parent) *
                                  rotated_vector_jacobian(rotation_[seg].quaternion(), d);
        for (int axis = 0; axis < 3; ++axis) {
          if (axis == t.up_axis) continue;  // height is the root's (a tilted capture floor)
          ConstraintRow<S> row;
          row.error = error[axis];
          row.jacobian.setZero();
          row.jacobian.template head<4>() = jacobian.row(axis).transpose();
          rotation_[seg].constrain(row, t.contact_variance);
        }
        apply_joint_constraints(rotation_[seg], t.axes[seg], t.weights[seg]);
        rotation_[seg].renormalise();
        refresh_world_below(seg);
      }
    }
  }

  // The same with the constraints on the output: the contact rows act, like the joint rows, on a
  // copy of each chain segment's posterior (the published rotation), never on the filter state.
  void reconcile_contacts_on_output(uint8_t contacts) {
    const ConstraintTable<S, N>& t = *constraints_;
    Quat<S> corrected[N];
    bool has_corrected[N] = {};
    for (int c = 0; c < t.contact_count; ++c) {
      if (!(contacts & (1u << c)) || !t.anchored[c]) continue;
      const int foot = t.contact_segment[c];
      int chain[N];
      const int length = chain_below_root(foot, chain);
      const Vec3<S> target = contact_target(t, c);
      Quat<S> q_rel[N];
      for (int i = 0; i < count(); ++i) q_rel[i] = q_parent_segment(i);
      for (int k = length - 1; k >= 0; --k) {
        const int seg = chain[k];
        if (!reports_[seg].initialized) continue;
        const Vec3<S> error = world_point(foot, t.contact_offset[c]) - target;
        const Vec3<S> d = point_from_joint(*model_, q_rel, seg, foot, t.contact_offset[c]);
        QuaternionPosterior<S> post(has_corrected[seg] ? corrected[seg] : q_rel[seg],
                                    quaternion_covariance_of<S>(rotation_[seg]));
        const Mat34<S> jacobian = rotation_matrix(q_world_[model_->segments[seg].parent]) *
                                  rotated_vector_jacobian(post.quaternion(), d);
        for (int axis = 0; axis < 3; ++axis) {
          if (axis == t.up_axis) continue;  // height is the root's (a tilted capture floor)
          post.constrain_quaternion(jacobian.row(axis).transpose(), error[axis],
                                    t.contact_variance);
        }
        ConstraintWeights<S> rows = t.weights[seg];
        rows.rate = false;
        rows.unit_norm = false;
        apply_joint_constraints(post, t.axes[seg], rows, adaptation_[seg].model_variance());
        corrected[seg] = normalized(post.quaternion());
        has_corrected[seg] = true;
        refresh_world_below(seg, corrected, has_corrected);
      }
    }
  }

  // Recomposes the global orientations of a segment and of everything below it (with the
  // constraints on the output: from `corrected` where given, else published afresh).
  void refresh_world_below(int segment, const Quat<S>* corrected = nullptr,
                           const bool* has_corrected = nullptr) {
    for (int i = segment; i < count(); ++i) {
      int a = i;
      while (a > segment) a = model_->segments[a].parent;
      if (a != segment) continue;
      const int16_t parent = model_->segments[i].parent;
      const Quat<S> q_world_parent = parent == kNoParent ? quat_identity<S>() : q_world_[parent];
      const Quat<S> rel =
          has_corrected != nullptr && has_corrected[i] ? corrected[i] : published(i);
      q_world_[i] = multiply(q_world_parent, rel);
    }
  }

  // Whether the segment's joint has constraint rows that act this frame.
  bool has_rows_now(int i) const {
    return constraints_ != nullptr && reports_[i].initialized &&
           has_output_rows(constraints_->axes[i], constraints_->weights[i]);
  }
  // The segment's published parent-relative rotation: its state's, or with the constraints on the
  // output, its posterior's under them (output_constraints.hpp). `adapt`: this frame's rows
  // update the segment's model-error estimate (once per frame; not on a re-publication).
  Quat<S> published(int i, bool adapt = false) {
    if (!on_output_ || !has_rows_now(i)) return rotation_[i].quaternion();
    ConstraintAdaptation<S> scratch = adaptation_[i];
    return constrained_output(rotation_[i].quaternion(), quaternion_covariance_of<S>(rotation_[i]),
                              constraints_->axes[i], constraints_->weights[i], period_s_,
                              adapt ? &adaptation_[i] : &scratch);
  }

  void step_segment(int i, const SensorSample<S>& sample, ParentSample<S>* sampled,
                    Quat<S>* state_world) {
    const int16_t parent = model_->segments[i].parent;
    if (parent == kNoParent) {
      step_segment_impl(i, sample, quat_identity<S>(), Vec3<S>::Zero(), nullptr, S(0), &sampled[i]);
      state_world[i] = rotation_[i].quaternion();
      moved_[i] = on_output_ && has_rows_now(i);
      if (moved_[i]) q_world_[i] = published(i, true);
      return;
    }
    if (parent_sample_ && reports_[parent].status == SampleStatus::kUpdated) {
      step_segment_impl(i, sample, state_world[parent], rate_world_[parent], &sampled[parent],
                        uncertainty_[parent], &sampled[i]);
    } else {
      step_segment_impl(i, sample, state_world[parent], rate_world_[parent], nullptr, S(0),
                        &sampled[i]);
    }
    state_world[i] = q_world_[i];  // the state's: step_segment_impl composed it on state_world
    moved_[i] = false;
    if (!on_output_) return;
    if (!has_rows_now(i)) {
      // Published as its state unless a constraint moved the chain above it, which it follows.
      if (moved_[parent]) {
        q_world_[i] = multiply(q_world_[parent], rotation_[i].quaternion());
        moved_[i] = true;
      }
      return;
    }
    // With share_with_parent the published orientations are each segment's own estimate, turned
    // by its joints' shares: the rows act on the rotation from the published parent to this
    // segment's estimate, a moved parent does not carry it along. Without, the rows act on the
    // state's relative rotation and the segment follows its parent.
    const bool own_estimate = moved_[parent] && constraints_->weights[i].share_with_parent;
    const Quat<S> r = own_estimate ? multiply(conjugate(q_world_[parent]), state_world[i])
                                   : rotation_[i].quaternion();
    const Quat<S> constrained =
        constrained_output(r, quaternion_covariance_of<S>(rotation_[i]), constraints_->axes[i],
                           constraints_->weights[i], period_s_, &adaptation_[i]);
    if (shares_with_parent(i, parent)) {
      share_with_parent(i, parent, r, constrained);
      moved_[parent] = true;
    }
    q_world_[i] = multiply(q_world_[parent], constrained);
    moved_[i] = true;
  }

  // Whether segment i's constraint correction this frame is shared with its parent
  // (ConstraintSettings::share_with_parent): both sampled this frame, the parent sensed, without
  // rows of its own and without other children (whose published orientations were composed on
  // the parent's already, or would follow its turn).
  bool shares_with_parent(int i, int16_t parent) const {
    if (!only_child_of_sensed_[i] || !constraints_->weights[i].share_with_parent) return false;
    if (reports_[i].status != SampleStatus::kUpdated) return false;
    if (reports_[parent].status != SampleStatus::kUpdated) return false;
    return !has_output_rows(constraints_->axes[parent], constraints_->weights[parent]);
  }

  // The joint's rows moved the child's rotation r (relative to the published parent) to
  // `constrained` = d r, d the correction in the parent's frame. Both orientations are estimates
  // of their own sensors with independent errors, and the violation the rows removed is the sum
  // of both: the least-squares split leaves the child the share v_child / (v_child + v_parent)
  // of d and turns the parent's published orientation by the rest, backwards (x = rest^-1). The
  // caller composes the child on the turned parent, so that the joint's relative rotation stays
  // `constrained` exactly, whatever the split.
  void share_with_parent(int i, int16_t parent, const Quat<S>& r, const Quat<S>& constrained) {
    const S child_variance = rotation_[i].quaternion_variance();
    const S total = child_variance + rotation_[parent].quaternion_variance();
    if (!(total > S(0))) return;
    Quat<S> d = multiply(constrained, conjugate(r));
    if (d[0] < S(0)) d = -d;
    // x = (1 - |u|^2 / 2, -u), u = (1 - share) d_v: unit to second order in the small angle.
    const Vec3<S> u = d.template tail<3>() * (S(1) - child_variance / total);
    Quat<S> x;
    x[0] = S(1) - u.squaredNorm() * S(0.5f);
    x.template tail<3>() = -u;
    q_world_[parent] = multiply(q_world_[parent], x);
  }

 public:
  // One segment's step with its parent's global orientation and world-relative rate (segment
  // frame of the parent, rad/s) given: the device passes its own estimates of this frame; the
  // offline smoother passes the parent's smoothed ones.
  void step_segment_with_parent(int i, const SensorSample<S>& sample, const Quat<S>& q_world_parent,
                                const Vec3<S>& parent_rate) {
    step_segment_impl(i, sample, q_world_parent, parent_rate, nullptr, S(0), nullptr);
  }

 private:
  // The step with, optionally, the parent's accepted sample of this frame as the reference of the
  // relative measurement (parent_sample_reference) and its uncertainty, added to this segment's;
  // the segment's own accepted global orientation is written to *sampled (if not null).
  void step_segment_impl(int i, const SensorSample<S>& sample, const Quat<S>& q_world_parent,
                         const Vec3<S>& parent_rate, const ParentSample<S>* parent_sample,
                         S parent_uncertainty, ParentSample<S>* sampled) {
    const Segment& seg = model_->segments[i];
    const bool is_root = seg.parent == kNoParent;
    SegmentFilter& f = rotation_[i];
    SegmentReport& report = reports_[i];

    report.status = check(seg, sample);
    const bool has_rate = report.status == SampleStatus::kUpdated && (sample.flags & kHasRate) &&
                          all_finite(sample.rate_sensor_rad_s);
    // A gyro sample that is the mean rate over the step ending at it is the constant-velocity
    // model's Omega of that step: it updates the rate before the step's prediction.
    const bool rate_before_step = has_rate && gyro_interval_mean_ && report.initialized;
    // With interval-mean rates: the parent's rate over this step, u, in this segment's frame at the
    // step's start (a step's rotations compose, below).
    const bool compose = gyro_interval_mean_ && !is_root && report.initialized;
    const Vec3<S> parent_in_segment =
        compose ? rotate_inverse(f.quaternion(), parent_rate) : Vec3<S>::Zero();
    if (rate_before_step) {
      // The step's increment is the parent's, seen from here, then the relative one:
      // exp(w dt) = exp(u dt) exp(Omega dt), Omega = w - u - dt/2 (u x w) to second order
      // (Baker-Campbell-Hausdorff); the sum alone is off by 0.6 deg per step at 10 rad/s.
      const Vec3<S> w = segment_rate(i, sample);
      const Vec3<S> relative =
          is_root ? w
                  : Vec3<S>(w - parent_in_segment - parent_in_segment.cross(w) * half_period_s_);
      f.update_step_rate(relative, noise_.measurement_rate);
    }
    const bool adapt = innovation_on_ && !has_rate;
    if (report.initialized) {
      if (speed_on_ || adapt) {
        RotationNoise<S> noise = noise_;
        noise.process_rate = noise_.process_rate *
                             process_noise_factor(f.rate(), adapt ? innovation_factor_[i] : S(1));
        f.predict(noise, period_s_);
      } else {
        f.predict(noise_, period_s_);
      }
    }
    // The blend needs this segment's prior variance, for its own reference and its children's.
    const S prior_variance = blend_ && report.initialized ? f.quaternion_variance() : S(0);
    if (report.status == SampleStatus::kUpdated) {
      const Quat<S> q_world_sensor = normalized(sample.q_world_sensor);
      const Quat<S> q_world_segment =
          mounted_identity_[i] ? q_world_sensor : multiply(q_world_sensor, q_sensor_segment_[i]);
      Quat<S> reference = q_world_parent;
      S r = uncertainty_[i];
      const bool rate_after_step = has_rate && !rate_before_step;
      if (parent_sample != nullptr && blend_ && report.initialized) {
        const ParentReference<S> b = blended_parent_reference(
            q_world_parent, *parent_sample, parent_uncertainty, prior_variance, r);
        reference = b.q_world;
        r = b.variance;
      } else if (parent_sample != nullptr) {
        reference = parent_sample->q_world;
        r += parent_uncertainty;
      }
      const Quat<S> z = is_root ? q_world_segment : multiply(conjugate(reference), q_world_segment);
      if (discontinuity_) failing_run_[i] = 0;
      const Gate gate = report.initialized && !discontinuity_
                            ? gate_check(i, f, z, q_world_segment, r, report, has_rate)
                            : kPass;
      // In a whole-body jump, from its first failing segment on, every sampled segment starts
      // afresh, those whose gate would pass too: a gyro sample cannot be trusted across a jump no
      // motion makes, and a segment inside its gate would lag its sample by its gain.
      const bool fresh_start = !report.initialized || gate == kReacquire || discontinuity_;
      if (sampled != nullptr) {
        sampled->q_world = q_world_segment;
        if (blend_) {
          // The gain this update gives the sample; a fresh start's posterior is the sample itself.
          const S denominator = prior_variance + r;
          sampled->prior_variance = prior_variance;
          sampled->gain = !fresh_start && denominator > S(0) ? prior_variance / denominator : S(1);
        }
      }
      if (adapt && gate == kPass && report.initialized) adapt_to_innovation(i, f, z, r);
      if (fresh_start) {
        f.reset(z, r, initial_rate_variance_);
        innovation_mean_[i].setZero();
        innovation_factor_[i] = S(1);
        if (report.initialized) ++reacquisitions_;
        report.initialized = true;
      } else if (gate == kReject) {
        // The orientation is an outlier; a gyro sample of the same frame is still used.
        report.status = SampleStatus::kRejectedOutlier;
        if (report.outliers < 0xffff) ++report.outliers;
        if (rate_after_step)
          f.update_rate(relative_rate(i, is_root, f, sample, parent_rate), noise_.measurement_rate);
        if (rate_before_step) f.renormalise();  // no quaternion update does it this step
      } else if (rate_after_step) {
        f.update_quaternion_and_rate(z, r, relative_rate(i, is_root, f, sample, parent_rate),
                                     noise_.measurement_rate);
      } else {
        f.update_quaternion(z, r);
      }
    }
    if (report.status == SampleStatus::kUpdated) {
      report.stale_frames = 0;
    } else if (report.stale_frames < 0xffff) {
      ++report.stale_frames;
    }
    if (constraints_ != nullptr && report.initialized && !on_output_) {
      apply_joint_constraints(f, constraints_->axes[i], constraints_->weights[i]);
      f.renormalise();
    }
    // The root's parent is the identity: its product would give f's quaternion bit for bit.
    q_world_[i] = is_root ? f.quaternion() : multiply(q_world_parent, f.quaternion());
    if (compose) {
      // exp(w dt) = exp(u dt) exp(Omega dt): w = u + Omega + dt/2 (u x Omega) to second order; the
      // second-order term only where a child reads w.
      rate_world_[i] = f.rate() + parent_in_segment;
      if (has_children_[i]) rate_world_[i] += parent_in_segment.cross(f.rate()) * half_period_s_;
    } else {
      rate_world_[i] =
          is_root ? f.rate() : Vec3<S>(f.rate() + rotate_inverse(f.quaternion(), parent_rate));
    }
  }

 public:
  // The process noise and step the rotation filters use (for an offline smoother's backward pass).
  const RotationNoise<S>& rotation_noise() const { return noise_; }
  // The factor on the rate's process noise a predict from this rate uses: 1 + (|rate| / speed)^2,
  // capped; 1 without the speed term. No square root: |rate|^2 is compared with the cap first.
  S process_noise_factor(const Vec3<S>& rate_rad_s) const {
    static constexpr S kOne = S(1), kMaxFactor = S(kMaxProcessNoiseFactor);
    if (!speed_on_) return kOne;
    const S n2 = rate_rad_s.squaredNorm();
    return n2 >= max_speed2_ ? kMaxFactor : kOne + n2 * inv_speed2_;
  }
  // With the innovations' factor (innovation_adapt_time_s) where it exceeds 1, under the same cap.
  S process_noise_factor(const Vec3<S>& rate_rad_s, S innovation_factor) const {
    static constexpr S kOne = S(1), kMaxFactor = S(kMaxProcessNoiseFactor);
    const S speed = process_noise_factor(rate_rad_s);
    if (!(innovation_factor > kOne)) return speed;
    // Compared before the product, so that a fixed-point product cannot overflow.
    return innovation_factor >= kMaxFactor / speed ? kMaxFactor : speed * innovation_factor;
  }
  // The factor segment i's next predict uses without a gyro sample: the speed factor of its
  // rate and, with innovation_adapt_time_s, its innovations' (an offline smoother's backward pass
  // repeats the forward pass's predictions).
  S next_process_noise_factor(int i) const {
    const Vec3<S> rate = rotation_[i].rate();
    return innovation_on_ ? process_noise_factor(rate, innovation_factor_[i])
                          : process_noise_factor(rate);
  }
  S period_s() const { return period_s_; }
  const Vec3<S>& rate_world(int i) const { return rate_world_[i]; }

 private:
  // Gyro: the segment's world-relative rate in its own frame, minus the parent's seen from this
  // segment (through the prediction, held constant), gives the relative rate the state holds.
  Vec3<S> segment_rate(int i, const SensorSample<S>& sample) const {
    return mounted_identity_[i] ? sample.rate_sensor_rad_s
                                : rotate_inverse(q_sensor_segment_[i], sample.rate_sensor_rad_s);
  }
  Vec3<S> relative_rate(int i, bool is_root, const SegmentFilter& f, const SensorSample<S>& sample,
                        const Vec3<S>& parent_rate) const {
    const Vec3<S> rate_segment = segment_rate(i, sample);
    return is_root ? rate_segment
                   : Vec3<S>(rate_segment - rotate_inverse(f.quaternion(), parent_rate));
  }

  enum Gate : uint8_t { kPass, kReject, kReacquire };

  // An accepted sample's innovation against the predicted state into the segment's running mean,
  // and the factor on its next process noise (FilterSettings::innovation_adapt_time_s). The
  // factor integrates |m|^2 against white noise's share of the innovations' covariance: it grows
  // while the mean is beyond it and falls back to 1 while within, so that it settles where the
  // model follows (a factor read off the ratio alone would fall back as soon as the filter
  // opened, and follow only half way). Capped at the process noise's cap, compared before each
  // product so that Q7.24 cannot overflow.
  void adapt_to_innovation(int i, const SegmentFilter& f, const Quat<S>& z, S r) {
    static constexpr S kOne = S(1), kFour = S(4), kCap = S(kMaxProcessNoiseFactor);
    static constexpr S kSensorShare = S(1.0f / kNoiseUncertaintyFactor);
    static constexpr S kClip2 = S(kInnovationClipSigmas * kInnovationClipSigmas);
    const Quat<S> q = f.quaternion();
    // E|y|^2 of a white innovation, tr(S) / kNoiseUncertaintyFactor: the covariance with the
    // sensors' own variance (P scales with r).
    const S expected = (f.quaternion_variance() + r) * kSensorShare * kFour;
    Quat<S> y = nearest_sign(z, q) - q;
    // Huber's clip (P. J. Huber, "Robust estimation of a location parameter", Ann. Math. Statist.
    // 35(1), 1964): a sample beyond kInnovationClipSigmas enters the mean at that length, so that
    // a spike inside the outlier gate moves it as one large white sample would, where a lag is a
    // run of moderate ones.
    const S y2 = y.squaredNorm();
    if (y2 > kClip2 * expected) y *= math::sqrt(kClip2 * expected / y2);
    Quat<S>& m = innovation_mean_[i];
    m += (y - m) * innovation_alpha_;
    const S white = expected * innovation_white_share_;
    const S m2 = m.squaredNorm();
    const S ratio = !(white > S(0)) || m2 >= kCap * white ? kCap : m2 / white;
    const S growth = kOne + (ratio - kOne) * innovation_alpha_;
    S& factor = innovation_factor_[i];
    if (factor >= kCap / growth) {
      factor = kCap;
    } else {
      factor *= growth;
      if (factor < kOne) factor = kOne;
    }
  }

  // The outlier gate on the predicted state: |y|^2 against gate^2 tr(S) / 4, S = P_qq(-) + r I4,
  // about 20 operations. A failing sample starts the segment afresh after reacquire_frames_
  // failing ones in a row that follow each other as a motion can (a real step), or after as many
  // frames without any sample (an outage).
  // The failing samples are compared as global orientations (`sample_world`): a real motion's
  // follow each other whatever the parent's estimate does meanwhile.
  // With a gyro the model follows every real motion, so a run of samples that pass the gate but
  // lie beyond kInnovationClipSigmas of a white innovation (E|y|^2 = tr(S) /
  // kNoiseUncertaintyFactor, as adapt_to_innovation has it), reacquire_frames_ + 1 frames in a row,
  // is a state gone wrong (a jump the gyro did not carry), which the gyro's small covariance would
  // take seconds to correct: the segment starts afresh as after a failing run. White noise crosses
  // that line with a chance of 3e-7 per sample (chi-square with 4 degrees of freedom beyond 36).
  Gate gate_check(int i, const SegmentFilter& f, const Quat<S>& z, const Quat<S>& sample_world, S r,
                  const SegmentReport& report, bool has_rate) {
    if (!gate_on_) return kPass;
    const Quat<S> q = f.quaternion();
    const Quat<S> y = nearest_sign(z, q) - q;
    static constexpr S kFour = S(4);
    static constexpr S kSuspectShare =
        S(kInnovationClipSigmas * kInnovationClipSigmas / kNoiseUncertaintyFactor);
    const S trace = f.quaternion_variance() * kFour + kFour * r;
    const S y2 = y.squaredNorm();
    if (!(y2 > gate_quarter_ * trace)) {
      failing_run_[i] = 0;
      if (!has_rate || !(y2 > kSuspectShare * trace)) {
        suspect_run_[i] = 0;
        return kPass;
      }
      if (++suspect_run_[i] <= reacquire_frames_) return kPass;
      suspect_run_[i] = 0;
      return kReacquire;
    }
    suspect_run_[i] = 0;
    if (!jump_checked_ && frame_in_ != nullptr) {
      jump_checked_ = true;
      discontinuity_ = whole_body_jump(i);
      if (discontinuity_) {
        failing_run_[i] = 0;
        return kReacquire;
      }
    }
    const bool outage = failing_run_[i] == 0 && report.stale_frames >= reacquire_frames_;
    const bool follows =
        failing_run_[i] > 0 &&
        (nearest_sign(sample_world, last_failing_[i]) - last_failing_[i]).squaredNorm() <=
            max_step2_;
    failing_run_[i] = follows ? uint16_t(failing_run_[i] + 1) : uint16_t(1);
    last_failing_[i] = sample_world;
    if (outage || failing_run_[i] > reacquire_frames_) {
      failing_run_[i] = 0;
      return kReacquire;
    }
    return kReject;
  }

  // Whether this frame's samples are a discontinuity of the whole body (the constants above),
  // asked when segment `first` is the first of the frame to fail its gate: the segments before it
  // passed theirs and so did not jump; it and those after it are compared with their last
  // published global orientations (not yet overwritten this frame), about 40 operations each,
  // in the few frames where a gate fails. The samples are not normalised: the norm check allows
  // 5 %, far inside the 45-degree test; a non-finite one compares false.
  bool whole_body_jump(int first) const {
    static constexpr S kJump2 = S(kDiscontinuityQuaternionDistance2);
    const FrameInput<S, N>& in = *frame_in_;
    int sensed = 0, jumped = 0;
    for (int i = 0; i < count(); ++i) {
      const SensorSample<S>& sample = in.sensors[i];
      if (!model_->segments[i].has_sensor || !reports_[i].initialized ||
          !(sample.flags & kHasOrientation))
        continue;
      ++sensed;
      if (i < first) continue;
      const Quat<S> q = mounted_identity_[i]
                            ? sample.q_world_sensor
                            : multiply(sample.q_world_sensor, q_sensor_segment_[i]);
      if ((nearest_sign(q, q_world_[i]) - q_world_[i]).squaredNorm() > kJump2) ++jumped;
    }
    return jumped >= kDiscontinuityMinSegments && jumped * kDiscontinuityShare >= sensed;
  }

  SampleStatus check(const Segment& seg, const SensorSample<S>& sample) const {
    if (!seg.has_sensor) return SampleStatus::kNoSensor;
    if (!(sample.flags & kHasOrientation)) return SampleStatus::kStale;
    for (int k = 0; k < 4; ++k)
      if (!math::isfinite(sample.q_world_sensor[k])) return SampleStatus::kRejectedNonFinite;
    const S n2 = squared_norm(sample.q_world_sensor);
    if (n2 < min_norm2_ || n2 > max_norm2_) return SampleStatus::kRejectedNotUnit;
    return SampleStatus::kUpdated;
  }

  static bool all_finite(const Vec3<S>& v) {
    return math::isfinite(v[0]) && math::isfinite(v[1]) && math::isfinite(v[2]);
  }

  const BodyModel<N>* model_ = nullptr;
  ConstraintTable<S, N>* constraints_ = nullptr;
  // Settings converted to S once, so that the loop never converts (no soft float on the M3).
  S period_s_ = S(1);
  S min_norm2_ = S(0);  // accepted band of the sample's squared norm
  S max_norm2_ = S(0);
  S process_position_ = S(0);
  S process_velocity_ = S(0);
  S position_variance_ = S(0);
  S initial_rate_variance_ = S(0);
  S gate_quarter_ = S(0);  // outlier_gate^2 / 4
  bool gate_on_ = false;
  uint16_t reacquire_frames_ = 0;
  // |q1 - q2|^2 of two unit quaternions kMaxRotationPerStepRad apart: 4 sin^2(angle / 4).
  S max_step2_ = S(0);
  const FrameInput<S, N>* frame_in_ = nullptr;  // the frame being stepped
  bool jump_checked_ = false;                   // whole_body_jump asked this frame
  bool discontinuity_ = false;    // this frame is a whole-body jump: the rest start afresh
  uint16_t failing_run_[N] = {};  // failing samples in a row, each following the one before
  uint16_t suspect_run_[N] = {};  // gyro segments: passing samples in a row far beyond white
  Quat<S> last_failing_[N];
  static constexpr float kSpeedCap = 10.0f;  // |Omega| / speed, at most
  // The rate's process noise is at most this many times process_noise_rate (Q7.24's range).
  static constexpr float kMaxProcessNoiseFactor = 1.0f + kSpeedCap * kSpeedCap;
  // The innovations' clip (adapt_to_innovation), in standard deviations of a white one: 3 leaves
  // 99.7 % of Gaussian samples as they are.
  static constexpr float kInnovationClipSigmas = 3.0f;
  bool innovation_on_ = false;       // innovation_adapt_time_s > 0
  S innovation_alpha_ = S(0);        // the running mean's weight of a new sample
  S innovation_white_share_ = S(0);  // alpha / (2 - alpha)
  Quat<S> innovation_mean_[N];       // each segment's innovations, averaged
  S innovation_factor_[N] = {};      // the factor on its next process noise
  bool speed_on_ = false;
  bool parent_sample_ = false;         // parent_sample_reference
  bool on_output_ = false;             // constraint_stage == kOnOutput
  bool only_child_of_sensed_[N] = {};  // the parent has a sensor and no other child
  // This frame's published orientation is not the state's (a constraint moved it or the chain
  // above it; with the constraints on the output).
  bool moved_[N] = {};
  bool has_children_[N] = {};              // some segment's parent
  ConstraintAdaptation<S> adaptation_[N];  // each joint's model error (adapt_time_s)
  bool blend_ = false;                     // parent_reference_blend (with parent_sample_reference)
  bool gyro_interval_mean_ = false;        // FilterSettings::gyro_interval_mean
  S half_period_s_ = S(0);
  S inv_speed2_ = S(0);  // 1 / speed^2
  S max_speed2_ = S(0);  // (cap speed)^2, (rad/s)^2
  SegmentFilter rotation_[N];
  RotationNoise<S> noise_{};  // process and gyro noise, shared by all segments
  S uncertainty_[N];          // the per-segment measurement uncertainty
  Quat<S> q_sensor_segment_[N];
  bool mounted_identity_[N] = {};  // skips the mounting products for sensors mounted as-is
  Quat<S> q_world_[N];
  Vec3<S> rate_world_[N];  // world-relative angular velocity, segment frame, rad/s
  SegmentReport reports_[N];
  uint32_t reacquisitions_ = 0;
  TranslationFilter<S> translation_;
  bool translation_initialized_ = false;
};

}  // namespace suitkf

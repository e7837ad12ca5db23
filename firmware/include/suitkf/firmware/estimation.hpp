// The estimation state the device loop owns: the suit's body model in RAM (its mountings change
// on calibration), the constraint table, the filter, and the per-segment knobs the host may set.
// A reset re-initialises the filter from the next samples and re-applies the knobs.
#pragma once

#include <cstdint>

#include "suitkf/estimator/constraint_table.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"
#include "suitkf/firmware/calibration_record.hpp"
#include "suitkf/firmware/loop_config.hpp"
#include "suitkf/firmware/mounting_calibration.hpp"
#include "suitkf/firmware/suit_config.hpp"

namespace suitkf::firmware {

// Two allowed axes closer than this sine (~6 deg) have no well-defined forbidden direction.
inline constexpr float kMinTwoAxisSine = 0.1f;

template <class S, int N>
class Estimation {
 public:
  Status configure(const SuitConfig& suit, const LoopConfig& config) {
    if (suit.segments == nullptr || suit.count <= 0 || suit.count > N) return Status::kBadArgument;
    suit_ = &suit;
    posed_reference_ = nullptr;  // a new model: no pose solved on it yet
    Status st = model_.assign(suit.segments, suit.count);
    if (st != Status::kOk) return st;
    for (int i = 0; i < suit.count; ++i) {
      if (suit.joints != nullptr) model_.segments[i].joint = suit.joints[i];
      if (suit.sensor_ids != nullptr) {
        model_.segments[i].has_sensor = suit.sensor_ids[i] != kNoSensorId;
      }
    }
    settings_ = config.filter;
    settings_.rate_hz = config.rate_hz;
    constraint_settings_ = config.constraints;
    use_constraints_ = config.use_constraints;
    // Not in fixed point yet: the estimator runs there (heading_alignment_test: within 0.2 deg of
    // double), but the M3 loop with it drifts from double by 1.24 deg RMS on the real suit
    // recording (3 deg at the left arm), against 0.5 without it (firmware_qemu_mps2-an385_...).
    heading_on_ = config.heading_alignment && !kIsFixedPoint<S>;
    heading_settings_ = config.heading;
    heading_settings_.rate_hz = config.rate_hz;
    for (int i = 0; i < suit.count; ++i) {
      uncertainty_[i] = settings_.measurement_uncertainty;
      weight_[i] = constraint_settings_.weight;
      axes_measured_[i] = false;
    }
    return reset();
  }

  // Back to the state before the first sample, keeping the mountings and the knobs.
  Status reset() {
    if (use_constraints_) {
      const Status st = constraints_.configure(model_, constraint_settings_);
      if (st != Status::kOk) return st;
    }
    const Status st =
        filter_.configure(&model_, settings_, use_constraints_ ? &constraints_ : nullptr);
    if (st != Status::kOk) return st;
    // The mountings may have changed: the hinges are observed in the new segment frames.
    if (heading_on_ && heading_.configure(model_, heading_settings_) != Status::kOk)
      return Status::kBadArgument;
    for (int i = 0; i < model_.count; ++i) {
      filter_.set_measurement_uncertainty(i, S(uncertainty_[i]));
      if (use_constraints_) apply_weight(i);
      if (heading_on_) heading_.set_observed(i, weight_[i] > 0.0f);
    }
    return Status::kOk;
  }

  // One frame. With the heading alignment the samples' headings are corrected in place: the
  // loop aligns fresh samples into `input` every frame.
  void step(FrameInput<S, N>& input) {
    if (heading_on_) heading_.step(&input);
    filter_.step(input);
  }
  const HeadingAlignment<S, N>& heading() const { return heading_; }

  // Per-segment knobs; `segment` is an index below count() (the command handler resolves "all").
  Status set_uncertainty(int segment, float value) {
    if (segment < 0 || segment >= model_.count || !(value >= 0.0f)) return Status::kBadArgument;
    uncertainty_[segment] = value;
    return filter_.set_measurement_uncertainty(segment, S(value));
  }
  Status set_constraint_weight(int segment, float value) {
    if (segment < 0 || segment >= model_.count || !(value >= 0.0f)) return Status::kBadArgument;
    weight_[segment] = value;
    if (use_constraints_) apply_weight(segment);
    // The heading alignment is a body-model constraint too: weight 0 holds it at that hinge.
    if (heading_on_) heading_.set_observed(segment, value > 0.0f);
    return Status::kOk;
  }

  // A joint's allowed axis `axis` from the functional calibration (unit, parent frame at rest):
  // the model's spec and the constraint table's axes change between two frames, the filter keeps
  // its state (no pose frame is lost). kBadArgument for a joint without that axis (a ball joint,
  // the second axis of a hinge), a vector off unit, or two-axis axes within ~6 deg of each other.
  Status set_joint_axis(int segment, int axis, const float (&vector)[3]) {
    if (segment < 0 || segment >= model_.count) return Status::kBadArgument;
    JointSpec joint = model_.segments[segment].joint;
    if (axis < 0 || axis >= joint.dof || joint.dof > 2 || !suitkf::detail::is_unit(vector, 3))
      return Status::kBadArgument;
    for (int k = 0; k < 3; ++k) joint.axes[axis][k] = vector[k];
    if (joint.dof == 2) {
      float c[3];
      suitkf::detail::cross(joint.axes[0], joint.axes[1], c);
      if (c[0] * c[0] + c[1] * c[1] + c[2] * c[2] < kMinTwoAxisSine * kMinTwoAxisSine)
        return Status::kBadArgument;
    }
    model_.segments[segment].joint = joint;
    axes_measured_[segment] = true;
    if (heading_on_) heading_.set_axes(model_);
    if (use_constraints_) {
      constraints_.axes[segment] = joint_axes<S>(joint);
      apply_weight(segment);  // a two-axis joint's DOF row may act now
    }
    return Status::kOk;
  }

  // A segment's mounting set outright (protocol kSetMounting: a stored calibration restored),
  // then a restart on it. It is no pose's solution: a later facing does not turn it.
  Status set_mounting(int segment, const float (&q)[4]) {
    if (segment < 0 || segment >= model_.count || !model_.segments[segment].has_sensor ||
        !suitkf::detail::is_unit(q, 4))
      return Status::kBadArgument;
    for (int k = 0; k < 4; ++k) model_.segments[segment].q_sensor_segment[k] = q[k];
    posed_[segment] = false;
    return reset();
  }

  // The calibration as stored: every segment's mounting and its joint's first two axes.
  void export_calibration(CalibrationRecord* r) const {
    *r = CalibrationRecord{};
    r->topology_hash = suit_->topology_hash;
    r->count = static_cast<uint8_t>(model_.count);
    for (int i = 0; i < model_.count; ++i) {
      const Segment& seg = model_.segments[i];
      for (int k = 0; k < 4; ++k) r->mounting[i][k] = seg.q_sensor_segment[k];
      for (int a = 0; a < 2 && a < seg.joint.dof && seg.joint.dof <= 2; ++a)
        for (int k = 0; k < 3; ++k) r->axes[i][a][k] = seg.joint.axes[a][k];
    }
  }

  // A stored calibration back into the model (its topology checked by decode_calibration), then
  // a restart on it. kBadArgument, and nothing changed, for another segment count or a record
  // the model rejects.
  Status apply_calibration(const CalibrationRecord& r) {
    if (r.count != model_.count) return Status::kBadArgument;
    BodyModel<N> candidate = model_;
    bool measured[N] = {};
    for (int i = 0; i < model_.count; ++i) {
      Segment& seg = candidate.segments[i];
      for (int k = 0; k < 4; ++k) seg.q_sensor_segment[k] = r.mounting[i][k];
      for (int a = 0; a < 2 && a < seg.joint.dof && seg.joint.dof <= 2; ++a) {
        const float* axis = r.axes[i][a];
        if (axis[0] == 0.0f && axis[1] == 0.0f && axis[2] == 0.0f) continue;  // not recorded
        for (int k = 0; k < 3; ++k) {
          // The record holds every joint's axes; those off the suit's table were measured.
          if (suit_->joints == nullptr || axis[k] != suit_->joints[i].axes[a][k])
            measured[i] = true;
          seg.joint.axes[a][k] = axis[k];
        }
      }
    }
    if (candidate.validate() != Status::kOk) return Status::kBadArgument;
    model_ = candidate;
    for (int i = 0; i < model_.count; ++i) axes_measured_[i] = axes_measured_[i] || measured[i];
    return reset();
  }

  // The mounting calibration, over the wearer's hold of the pose: begin, then one add per
  // estimated frame (before its step) until it says kDone or kFailed. Done solves the mountings
  // from each sensor's mean and restarts the filter on them, so that it does not glide from the
  // old mounting to the new one; failed (a sensed segment delivered too little of the hold)
  // changes nothing.
  enum class Calibration { kIdle, kHolding, kDone, kFailed };

  bool begin_calibration(bool t_pose, uint32_t hold_frames) {
    const float(*reference)[4] = t_pose ? suit_->t_pose : suit_->n_pose;
    if (reference == nullptr || calibration_ == Calibration::kHolding || hold_frames == 0)
      return false;
    calibration_reference_ = reference;
    facing_pending_ = false;  // a new pose: the wearer may face anywhere in it
    calibration_left_ = hold_frames;
    calibration_min_count_ =
        static_cast<uint16_t>(static_cast<float>(hold_frames) * kCalibrationMinShare + 0.5f);
    if (calibration_min_count_ == 0) calibration_min_count_ = 1;
    average_.clear();
    calibration_ = Calibration::kHolding;
    return true;
  }

  Calibration add_calibration_frame(const LatestSamples& latest, uint32_t frame) {
    if (calibration_ != Calibration::kHolding) return calibration_;
    average_.add(latest, frame, model_);
    if (--calibration_left_ > 0) return calibration_;
    calibration_ = Calibration::kIdle;
    for (int i = 0; i < model_.count; ++i) {
      if (model_.segments[i].has_sensor && average_.count[i] < calibration_min_count_)
        return Calibration::kFailed;
    }
    average_.solve(calibration_reference_, calibration_min_count_, &model_);
    posed_reference_ = calibration_reference_;
    for (int i = 0; i < model_.count; ++i)
      posed_[i] = model_.segments[i].has_sensor && average_.count[i] >= calibration_min_count_;
    facing_rad_ = 0.0f;
    if (facing_pending_) {
      facing_pending_ = false;
      turn_to_facing(pending_facing_rad_);
    }
    return reset() == Status::kOk ? Calibration::kDone : Calibration::kFailed;
  }

  // The wearer's facing in the pose (protocol kSetFacing): while a pose is held it is kept for
  // the pose's solution; after one, the mountings it solved are turned to it and the filter
  // restarts on them. kBadArgument when no pose was calibrated since start (nothing to turn).
  Status set_facing(float angle_rad) {
    if (calibration_ == Calibration::kHolding) {
      pending_facing_rad_ = angle_rad;
      facing_pending_ = true;
      return Status::kOk;
    }
    if (posed_reference_ == nullptr) return Status::kBadArgument;
    turn_to_facing(angle_rad);
    return reset();
  }

  void cancel_calibration() {
    calibration_ = Calibration::kIdle;
    facing_pending_ = false;
  }
  bool calibrating() const { return calibration_ == Calibration::kHolding; }

  int count() const { return model_.count; }
  const BodyModel<N>& model() const { return model_; }
  const SkeletonFilter<S, N>& filter() const { return filter_; }
  const SuitConfig& suit() const { return *suit_; }
  float uncertainty(int i) const { return uncertainty_[i]; }
  float constraint_weight(int i) const { return weight_[i]; }
  // Whether joint i's DOF rows act (a two-axis joint's wait for its measured axes, unless the
  // settings trust the table).
  bool dof_rows_on(int i) const { return use_constraints_ && constraints_.weights[i].dof; }

 private:
  // From the facing the mountings have now to `angle_rad` (absolute: a repeat changes nothing).
  void turn_to_facing(float angle_rad) {
    const float delta = angle_rad - facing_rad_;
    for (int i = 0; i < model_.count; ++i)
      if (posed_[i])
        turn_mounting_to_facing(posed_reference_[i], delta, model_.segments[i].q_sensor_segment);
    facing_rad_ = angle_rad;
  }

  void apply_weight(int segment) {
    ConstraintSettings c = constraint_settings_;
    c.weight = weight_[segment];
    constraints_.set_weights(segment, c, axes_measured_[segment]);
  }

  const SuitConfig* suit_ = nullptr;
  BodyModel<N> model_;
  ConstraintTable<S, N> constraints_;
  SkeletonFilter<S, N> filter_;
  FilterSettings settings_;
  ConstraintSettings constraint_settings_;
  bool use_constraints_ = true;
  float uncertainty_[N] = {};
  float weight_[N] = {};
  bool axes_measured_[N] = {};  // the joint's axes set on the wearer (table_two_axis_dof)
  bool heading_on_ = false;
  HeadingSettings heading_settings_;
  HeadingAlignment<S, N> heading_;
  PoseAverage<N> average_;
  const float (*calibration_reference_)[4] = nullptr;
  // The last solved pose: its reference, the segments it solved, the facing they are turned to.
  const float (*posed_reference_)[4] = nullptr;
  bool posed_[N] = {};
  float facing_rad_ = 0.0f;
  bool facing_pending_ = false;  // a kSetFacing for the pose being held
  float pending_facing_rad_ = 0.0f;
  uint32_t calibration_left_ = 0;
  uint16_t calibration_min_count_ = 0;
  Calibration calibration_ = Calibration::kIdle;
};

}  // namespace suitkf::firmware

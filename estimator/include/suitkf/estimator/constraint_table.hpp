// The constraint configuration of a whole body, in the filter's scalar: each joint's axes
// (derived once from the body model's JointSpec), its runtime knobs (switches, weight,
// uncertainty: the per-segment motion resolution), and the foot-contact points. Caller-owned and
// static like the body model, so that the filter object holds only the estimation state; the
// filter reads it through a pointer (null: no constraints).
#pragma once

#include "suitkf/estimator/joint_constraints.hpp"

namespace suitkf {

constexpr int kMaxContactPoints = 4;

// A point of a segment that can rest on the floor (a heel, a toe), in the segment's frame.
struct ContactPointSpec {
  int16_t segment = -1;
  float offset_m[3] = {0, 0, 0};
};

// The foot-contact constraint ("a foot in contact does not slide or sink", METHOD.md 2.4): while
// a point is in contact its world position is held at where the contact began (horizontally) and
// at the floor (vertically), through pseudo-measurements of the root position with this variance.
struct ContactSettings {
  float floor_height_m = 0.0f;
  float uncertainty_m2 = 1e-6f;
  int up_axis = 1;  // 0 x, 1 y, 2 z: the world's vertical
};

template <class S, int N = kMaxSegments>
struct ConstraintTable {
  JointAxes<S> axes[N];
  ConstraintWeights<S> weights[N];
  int contact_count = 0;
  int16_t contact_segment[kMaxContactPoints] = {-1, -1, -1, -1};
  Vec3<S> contact_offset[kMaxContactPoints];
  S floor_height = S(0);
  S contact_variance = S(0);
  int up_axis = 1;
  // Contact state: where each point touched down, and whether it is down.
  Vec3<S> anchor[kMaxContactPoints];
  bool anchored[kMaxContactPoints] = {};

  // Derives the axes from the model's joint specs and gives every joint the same settings (a
  // two-axis joint's DOF row off unless the settings trust the table: table_two_axis_dof).
  Status configure(const BodyModel<N>& model, const ConstraintSettings& settings) {
    const Status st = model.validate();
    if (st != Status::kOk) return st;
    for (int i = 0; i < model.count; ++i) {
      axes[i] = joint_axes<S>(model.segments[i].joint);
      set_weights(i, settings);
    }
    contact_count = 0;
    return Status::kOk;
  }

  // `axes_measured`: the joint's axes were measured on the wearer, so that a two-axis joint's DOF
  // row acts whatever table_two_axis_dof says.
  Status set_weights(int segment, const ConstraintSettings& settings, bool axes_measured = false) {
    if (segment < 0 || segment >= N) return Status::kBadArgument;
    weights[segment] = constraint_weights<S>(settings);
    if (axes[segment].allowed_count == 2 && !settings.table_two_axis_dof && !axes_measured)
      weights[segment].dof = false;
    return Status::kOk;
  }

  Status add_contact_point(const ContactPointSpec& point, const ContactSettings& settings) {
    if (contact_count >= kMaxContactPoints || point.segment < 0 || point.segment >= N)
      return Status::kBadArgument;
    if (settings.up_axis < 0 || settings.up_axis > 2) return Status::kBadArgument;
    contact_segment[contact_count] = point.segment;
    contact_offset[contact_count] =
        Vec3<S>(S(point.offset_m[0]), S(point.offset_m[1]), S(point.offset_m[2]));
    anchored[contact_count] = false;
    ++contact_count;
    floor_height = S(settings.floor_height_m);
    contact_variance = S(settings.uncertainty_m2);
    up_axis = settings.up_axis;
    return Status::kOk;
  }
};

}  // namespace suitkf

// Running the estimator over a BVH clip: the clip's skeleton becomes a body model, each frame's
// joint rotations become the global orientations a suit's sensors would deliver, and the filtered
// parent-relative rotations are written back in the clip's own channel layout.
#pragma once

#include <functional>
#include <memory>
#include <type_traits>
#include <vector>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/estimator/skeleton_filter.hpp"

namespace suitkf::edit {

// Length unit of the clip's offsets and positions, in metres (CMU: 0.056444).
struct ClipUnits {
  double metres_per_unit = 0.056444;
};

// Builds the body model of a clip: one segment per joint, every joint carrying a sensor, with the
// shipped default joint specs when the clip has the CMU or the suit skeleton (else free joints),
// replaced by `joint_overrides` when that is not empty. kTooManySegments when the clip has more
// joints than the estimator's capacity.
Status body_model_from_clip(const bvh::Clip& clip, const ClipUnits& units,
                            BodyModel<kMaxSegments>* model,
                            const std::vector<JointSpec>& joint_overrides = {});

// The joint specs body_model_from_clip gives the clip without overrides (empty when it has more
// joints than the estimator holds).
std::vector<JointSpec> default_joint_specs(const bvh::Clip& clip, const ClipUnits& units);

// The contact table and per-frame contact bits of a clip, from the motion itself.
struct ClipContacts {
  std::vector<ContactPointSpec> points;
  ContactSettings settings;
  std::vector<uint8_t> bits;  // per frame
};
ClipContacts detect_clip_contacts(const bvh::Clip& clip, const ClipUnits& units);

// The global orientation of every joint in every frame: frames x joints, as the sensors of an
// ideal suit would report them.
std::vector<std::vector<Eigen::Quaterniond>> clip_global_rotations(const bvh::Clip& clip);

// Fills one frame of estimator input from precomputed global rotations and the root position.
template <class S, int N>
void frame_input_from_clip(const bvh::Clip& clip, const std::vector<Eigen::Quaterniond>& q_world,
                           int frame, const ClipUnits& units, FrameInput<S, N>* in) {
  for (int j = 0; j < static_cast<int>(q_world.size()) && j < N; ++j) {
    const Eigen::Quaterniond& q = q_world[j];
    in->sensors[j].q_world_sensor = Quat<S>(S(q.w()), S(q.x()), S(q.y()), S(q.z()));
    in->sensors[j].flags = kHasOrientation;
  }
  const Eigen::Vector3d p = bvh::root_position(clip, frame) * units.metres_per_unit;
  in->root_position_m = Vec3<S>(S(p.x()), S(p.y()), S(p.z()));
  in->has_root_position = true;
}

struct ClipFilterOptions {
  FilterSettings settings{};
  ClipUnits units{};
  // Joint constraints (METHOD.md 2.4): off, or the joints' specs (the shipped defaults for the
  // CMU skeleton, or joint_overrides per joint when given) with these settings.
  bool constraints = false;
  ConstraintSettings constraint_settings{};
  std::vector<JointSpec> joint_overrides;  // empty, or one per joint of the clip
  // Foot contact detected from the input motion (metrics/foot_contact.hpp).
  bool contacts = false;
  ContactSettings contact_settings{};
  // The offline RTS smoother instead of the causal filter (double only).
  bool smoother = false;
  // Per-frame measurement uncertainty (empty: settings.measurement_uncertainty throughout), set
  // at each frame boundary as the device does on a command: a transition raises it around the
  // joins so that the filter blends the clips (clip_splice.hpp).
  std::vector<float> frame_uncertainty;
};

using Progress = std::function<void(int frames_done, int frame_count)>;

// The filter's output over a clip, in double: frame-major, frame_count x joint_count.
struct ClipRun {
  int joint_count = 0;
  std::vector<Quat<double>> q_parent_segment;
  std::vector<Quat<double>> q_world_segment;
  std::vector<Vec3<double>> root_position_m;
  const Quat<double>& local(int frame, int joint) const {
    return q_parent_segment[frame * joint_count + joint];
  }
  const Quat<double>& world(int frame, int joint) const {
    return q_world_segment[frame * joint_count + joint];
  }
};

// The RTS smoother over prepared frames (rts_smoother.hpp).
Status smooth_sequence_for_clip(const BodyModel<kMaxSegments>& model,
                                const FilterSettings& settings,
                                ConstraintTable<double, kMaxSegments>* constraints,
                                const std::vector<FrameInput<double, kMaxSegments>>& frames,
                                const std::vector<float>& frame_uncertainty, ClipRun* out);

// How closely the contact pass after the smoother follows the smoothed motion.
constexpr float kFollowUncertainty = 1e-5f;

// The causal filter over prepared frames.
template <class S>
Status run_causal(const BodyModel<kMaxSegments>& model, const FilterSettings& settings,
                  ConstraintTable<S, kMaxSegments>* constraints,
                  const std::vector<FrameInput<S, kMaxSegments>>& frames,
                  const std::vector<float>& frame_uncertainty, ClipRun* out,
                  const Progress& progress) {
  auto filter = std::make_unique<SkeletonFilter<S, kMaxSegments>>();
  const Status st = filter->configure(&model, settings, constraints);
  if (st != Status::kOk) return st;
  const int joints = model.count, frame_count = static_cast<int>(frames.size());
  out->joint_count = joints;
  out->q_parent_segment.assign(size_t(frame_count) * joints, Quat<double>());
  out->q_world_segment.assign(size_t(frame_count) * joints, Quat<double>());
  out->root_position_m.assign(frame_count, Vec3<double>::Zero());
  for (int f = 0; f < frame_count; ++f) {
    if (f < int(frame_uncertainty.size()))
      filter->set_measurement_uncertainty_all(S(frame_uncertainty[f]));
    filter->step(frames[f]);
    for (int j = 0; j < joints; ++j) {
      out->q_parent_segment[size_t(f) * joints + j] =
          filter->q_parent_segment(j).template cast<double>();
      out->q_world_segment[size_t(f) * joints + j] =
          filter->q_world_segment(j).template cast<double>();
    }
    out->root_position_m[f] = filter->root_position_m().template cast<double>();
    if (progress) progress(f + 1, frame_count);
  }
  return Status::kOk;
}

// Runs SkeletonFilter<S> over every frame of the clip (the scalar chosen by the caller: tests
// compare double, float and fixed point on the same clip).
template <class S>
Status run_filter_on_clip(const bvh::Clip& clip, const ClipFilterOptions& options, ClipRun* out,
                          const Progress& progress = {}) {
  auto model = std::make_unique<BodyModel<kMaxSegments>>();
  Status st = body_model_from_clip(clip, options.units, model.get(), options.joint_overrides);
  if (st != Status::kOk) return st;
  auto table = std::make_unique<ConstraintTable<S, kMaxSegments>>();
  ClipContacts contacts;
  if (options.constraints || options.contacts) {
    ConstraintSettings c = options.constraint_settings;
    if (!options.constraints) c.dof = c.range = c.rate = c.unit_norm = false;
    st = table->configure(*model, c);
    if (st != Status::kOk) return st;
    if (options.contacts) {
      contacts = detect_clip_contacts(clip, options.units);
      for (const ContactPointSpec& p : contacts.points) {
        ContactSettings cs = contacts.settings;
        cs.uncertainty_m2 = options.contact_settings.uncertainty_m2;
        st = table->add_contact_point(p, cs);
        if (st != Status::kOk) return st;
      }
    }
  }
  ConstraintTable<S, kMaxSegments>* constraints =
      (options.constraints || options.contacts) ? table.get() : nullptr;
  const auto q_world = clip_global_rotations(clip);
  std::vector<FrameInput<S, kMaxSegments>> frames(clip.frame_count);
  for (int f = 0; f < clip.frame_count; ++f) {
    frame_input_from_clip(clip, q_world[f], f, options.units, &frames[f]);
    frames[f].contacts = contacts.bits.empty() ? 0 : contacts.bits[f];
  }
  FilterSettings settings = options.settings;
  std::vector<float> frame_uncertainty = options.frame_uncertainty;
  if constexpr (std::is_same_v<S, double>) {
    if (options.smoother) {
      st = smooth_sequence_for_clip(*model, settings, constraints, frames, frame_uncertainty, out);
      if (st != Status::kOk || !options.contacts) return st;
      // The smoother's legs are not held to the contacts (only its root is): one causal pass over
      // the smoothed motion, followed almost exactly, lets the contact constraints finish it.
      for (int f = 0; f < clip.frame_count; ++f) {
        for (int j = 0; j < model->count; ++j)
          frames[f].sensors[j].q_world_sensor = out->world(f, j);
        frames[f].root_position_m = out->root_position_m[f];
      }
      settings.measurement_uncertainty = kFollowUncertainty;
      settings.position_uncertainty_m2 = kFollowUncertainty;
      frame_uncertainty.clear();
    }
  }
  return run_causal(*model, settings, constraints, frames, frame_uncertainty, out, progress);
}

// Writes filtered rotations and root positions back in the clip's own channel layout.
void write_run_to_clip(const ClipRun& run, const ClipUnits& units, bvh::Clip* clip);

// Filters the clip in place (double precision) and writes the result in its own channel layout.
Status filter_clip(bvh::Clip* clip, const ClipFilterOptions& options,
                   const Progress& progress = {});

}  // namespace suitkf::edit

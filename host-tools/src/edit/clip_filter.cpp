#include "suitkf/edit/clip_filter.hpp"

#include "suitkf/edit/rts_smoother.hpp"
#include "suitkf/estimator/topologies/cmu31.hpp"
#include "suitkf/estimator/topologies/cmu31_joints.hpp"
#include "suitkf/estimator/topologies/suit23.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"
#include "suitkf/metrics/foot_contact.hpp"

namespace suitkf::edit {

namespace {

// The clip has a known skeleton (the CMU one of data/mocap, or the suit's, as suitkf export
// writes it) when every joint's name and parent match.
bool has_skeleton(const bvh::Clip& clip, const Segment* segments, int count) {
  if (int(clip.joints.size()) != count) return false;
  for (int j = 0; j < count; ++j) {
    if (clip.joints[j].name != segments[j].name || clip.joints[j].parent != segments[j].parent)
      return false;
  }
  return true;
}

}  // namespace

Status body_model_from_clip(const bvh::Clip& clip, const ClipUnits& units,
                            BodyModel<kMaxSegments>* model,
                            const std::vector<JointSpec>& joint_overrides) {
  model->count = 0;
  const int n = static_cast<int>(clip.joints.size());
  if (n > kMaxSegments) return Status::kTooManySegments;
  const bool cmu = has_skeleton(clip, topologies::kCmu31, topologies::kCmu31Count);
  const bool suit = has_skeleton(clip, topologies::kSuit23, topologies::kSuit23Count);
  for (int j = 0; j < n; ++j) {
    const bvh::Joint& joint = clip.joints[j];
    Segment& s = model->segments[j];
    s = Segment{};
    s.name = joint.name.c_str();
    s.parent = static_cast<int16_t>(joint.parent);
    for (int k = 0; k < 3; ++k) s.offset_m[k] = float(joint.offset[k] * units.metres_per_unit);
    s.has_sensor = true;
    if (!joint_overrides.empty() && j < int(joint_overrides.size())) {
      s.joint = joint_overrides[j];
    } else if (cmu) {
      s.joint = topologies::kCmu31Joints[j];
    } else if (suit) {
      s.joint = topologies::kSuit23Joints[j];
    }
  }
  model->count = n;
  return model->validate();
}

std::vector<JointSpec> default_joint_specs(const bvh::Clip& clip, const ClipUnits& units) {
  auto model = std::make_unique<BodyModel<kMaxSegments>>();
  std::vector<JointSpec> out;
  if (body_model_from_clip(clip, units, model.get()) != Status::kOk) return out;
  for (int j = 0; j < model->count; ++j) out.push_back(model->segments[j].joint);
  return out;
}

std::vector<std::vector<Eigen::Quaterniond>> clip_global_rotations(const bvh::Clip& clip) {
  std::vector<std::vector<Eigen::Quaterniond>> out(clip.frame_count);
  for (int f = 0; f < clip.frame_count; ++f) out[f] = bvh::global_rotations(clip, f);
  return out;
}

ClipContacts detect_clip_contacts(const bvh::Clip& clip, const ClipUnits& units) {
  ClipContacts out;
  const std::vector<int> feet = metrics::default_foot_joints(clip);
  const std::vector<metrics::FootContacts> detected = metrics::detect_contacts(clip, feet);
  out.bits.assign(clip.frame_count, 0);
  for (size_t c = 0; c < detected.size() && c < size_t(kMaxContactPoints); ++c) {
    const metrics::FootContacts& d = detected[c];
    if (d.joint < 0) continue;
    ContactPointSpec point;
    point.segment = int16_t(d.joint);
    const bvh::Joint& joint = clip.joints[d.joint];
    // The contact point is the foot's end site (the toe tip) when it has one.
    const Eigen::Vector3d offset =
        joint.end_sites.empty() ? Eigen::Vector3d::Zero() : joint.end_sites[0];
    for (int k = 0; k < 3; ++k) point.offset_m[k] = float(offset[k] * units.metres_per_unit);
    const int index = int(out.points.size());
    out.points.push_back(point);
    out.settings.floor_height_m = float(d.floor_height * units.metres_per_unit);
    out.settings.up_axis = d.up_axis;
    for (int f = 0; f < clip.frame_count && f < int(d.in_contact.size()); ++f)
      if (d.in_contact[f]) out.bits[f] |= uint8_t(1u << index);
  }
  return out;
}

Status smooth_sequence_for_clip(const BodyModel<kMaxSegments>& model,
                                const FilterSettings& settings,
                                ConstraintTable<double, kMaxSegments>* constraints,
                                const std::vector<FrameInput<double, kMaxSegments>>& frames,
                                const std::vector<float>& frame_uncertainty, ClipRun* out) {
  return smooth_sequence(model, settings, constraints, frames, frame_uncertainty, out);
}

void write_run_to_clip(const ClipRun& run, const ClipUnits& units, bvh::Clip* clip) {
  for (int f = 0; f < clip->frame_count; ++f) {
    for (int j = 0; j < run.joint_count; ++j) {
      const Quat<double>& q = run.local(f, j);
      bvh::set_local_rotation(*clip, f, j, Eigen::Quaterniond(q[0], q[1], q[2], q[3]));
    }
    bvh::set_root_position(*clip, f, run.root_position_m[f] / units.metres_per_unit);
  }
}

Status filter_clip(bvh::Clip* clip, const ClipFilterOptions& options, const Progress& progress) {
  ClipRun run;
  const Status st = run_filter_on_clip<double>(*clip, options, &run, progress);
  if (st != Status::kOk) return st;
  write_run_to_clip(run, options.units, clip);
  return Status::kOk;
}

}  // namespace suitkf::edit

#include "suitkf/view/bvh_track.hpp"

#include <Eigen/Geometry>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/view/joint_ranges.hpp"

namespace suitkf::view {
namespace {

constexpr double kCentimetre = 0.01;

// The shipped topology whose joints are the clip's, by name and parent, or nullptr.
const log::KnownTopology* matching_topology(const bvh::Clip& clip) {
  for (const char* name : {"suit23", "cmu31"}) {
    const log::KnownTopology* t = log::find_topology(name);
    if (t == nullptr || t->count != static_cast<int>(clip.joints.size())) continue;
    bool same = true;
    for (int i = 0; i < t->count && same; ++i) {
      same = clip.joints[i].name == t->segments[i].name &&
             clip.joints[i].parent == t->segments[i].parent;
    }
    if (same) return t;
  }
  return nullptr;
}

// Metres per clip unit from the topology's bone lengths; 0 if the clip's are all zero.
double topology_scale(const bvh::Clip& clip, const log::KnownTopology& t) {
  double metres = 0, units = 0;
  for (int i = 0; i < t.count; ++i) {
    const float* o = t.segments[i].offset_m;
    metres += Eigen::Vector3d(o[0], o[1], o[2]).norm();
    units += clip.joints[i].offset.norm();
  }
  return units > 0 ? metres / units : 0;
}

}  // namespace

bool track_from_bvh(const std::string& path, const BvhTrackOptions& options, Track* out,
                    std::string* error) {
  const bvh::ParseResult parsed = bvh::read_file(path);
  if (!parsed.ok()) {
    *error = parsed.error.line > 0
                 ? path + ":" + std::to_string(parsed.error.line) + ": " + parsed.error.message
                 : parsed.error.message;
    return false;
  }
  const bvh::Clip& clip = parsed.clip;
  double scale = options.metres_per_unit > 0 ? options.metres_per_unit : kCentimetre;
  Skeleton skeleton;
  const log::KnownTopology* known = matching_topology(clip);
  if (known != nullptr && topology_scale(clip, *known) > 0) {
    scale = topology_scale(clip, *known);
    skeleton.name = known->name;
  } else {
    const size_t slash = path.find_last_of('/');
    skeleton.name = slash == std::string::npos ? path : path.substr(slash + 1);
  }
  const int n = static_cast<int>(clip.joints.size());
  for (const bvh::Joint& j : clip.joints) {
    SkeletonJoint s;
    s.name = j.name;
    s.parent = j.parent;
    for (int k = 0; k < 3; ++k) s.offset_m[k] = j.offset[k] * scale;
    skeleton.joints.push_back(s);
  }
  // The root's offset goes into every frame's root position, so the skeleton's root sits at 0.
  if (!skeleton.joints.empty())
    skeleton.joints[0].offset_m[0] = skeleton.joints[0].offset_m[1] =
        skeleton.joints[0].offset_m[2] = 0;
  if (known != nullptr) skeleton.ranges = known_joint_ranges(known->name, n);

  out->source = path;
  out->summary = std::to_string(clip.frame_count) + " frames, " +
                 std::to_string(clip.frame_time_s > 0 ? 1.0 / clip.frame_time_s : 0.0) + " Hz";
  out->skeleton = skeleton;
  out->frames.clear();
  out->frames.reserve(static_cast<size_t>(clip.frame_count));
  const Eigen::Vector3d root_offset =
      clip.joints.empty() ? Eigen::Vector3d::Zero() : clip.joints[0].offset;
  for (int f = 0; f < clip.frame_count; ++f) {
    TrackFrame frame;
    frame.sequence = static_cast<uint32_t>(f);
    frame.time_s = f * clip.frame_time_s;
    const Eigen::Vector3d root = (bvh::root_position(clip, f) + root_offset) * scale;
    for (int k = 0; k < 3; ++k) frame.root_m[k] = root[k];
    const std::vector<Eigen::Quaterniond> world = bvh::global_rotations(clip, f);
    frame.q_world.reserve(static_cast<size_t>(n) * 4);
    for (const Eigen::Quaterniond& q : world) {
      const Eigen::Quaterniond u = q.normalized();
      frame.q_world.insert(frame.q_world.end(), {u.w(), u.x(), u.y(), u.z()});
    }
    frame.status.assign(static_cast<size_t>(n), 0);
    frame.violations = joint_violations(out->skeleton, frame.q_world);
    out->frames.push_back(std::move(frame));
  }
  return true;
}

}  // namespace suitkf::view

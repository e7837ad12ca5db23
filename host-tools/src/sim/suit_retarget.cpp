#include "suitkf/sim/suit_retarget.hpp"

#include <cstring>

#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/estimator/topologies/cmu31.hpp"
#include "suitkf/estimator/topologies/cmu31_joints.hpp"
#include "suitkf/estimator/topologies/suit23_joints.hpp"

namespace suitkf::sim {
namespace {

// suit23 segment -> CMU joint. T12 and T8 share Spine1 (CMU has one joint fewer in the spine);
// the write-back takes the first segment that names a joint.
constexpr const char* kSuit23FromCmu[][2] = {
    {"Pelvis", "Hips"},
    {"L5", "LowerBack"},
    {"L3", "Spine"},
    {"T12", "Spine1"},
    {"T8", "Spine1"},
    {"Neck", "Neck"},
    {"Head", "Head"},
    {"RightShoulder", "RightShoulder"},
    {"RightUpperArm", "RightArm"},
    {"RightForeArm", "RightForeArm"},
    {"RightHand", "RightHand"},
    {"LeftShoulder", "LeftShoulder"},
    {"LeftUpperArm", "LeftArm"},
    {"LeftForeArm", "LeftForeArm"},
    {"LeftHand", "LeftHand"},
    {"RightUpperLeg", "RightUpLeg"},
    {"RightLowerLeg", "RightLeg"},
    {"RightFoot", "RightFoot"},
    {"RightToe", "RightToeBase"},
    {"LeftUpperLeg", "LeftUpLeg"},
    {"LeftLowerLeg", "LeftLeg"},
    {"LeftFoot", "LeftFoot"},
    {"LeftToe", "LeftToeBase"},
};

int find_joint(const bvh::Clip& clip, const char* name) {
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    if (clip.joints[j].name == name) return static_cast<int>(j);
  }
  return -1;
}

const char* cmu_joint_for(const char* segment) {
  for (const auto& pair : kSuit23FromCmu) {
    if (std::strcmp(pair[0], segment) == 0) return pair[1];
  }
  return nullptr;
}

Eigen::Vector3d axis(const JointSpec& j) {
  return Eigen::Vector3d(j.axes[0][0], j.axes[0][1], j.axes[0][2]).normalized();
}

bool below(const log::KnownTopology& suit, int segment, int ancestor) {
  for (int s = segment; s >= 0; s = suit.segments[s].parent) {
    if (s == ancestor) return true;
  }
  return false;
}

// Per suit segment, the frame change that puts each suit hinge's axis on the CMU joint's.
std::vector<Eigen::Quaterniond> hinge_frames(const log::KnownTopology& suit) {
  std::vector<Eigen::Quaterniond> q(suit.count, Eigen::Quaterniond::Identity());
  for (int s = 0; s < suit.count; ++s) {
    const JointSpec& hinge = topologies::kSuit23Joints[s];
    const char* joint = cmu_joint_for(suit.segments[s].name);
    if (hinge.dof != 1 || joint == nullptr) continue;
    for (int c = 0; c < topologies::kCmu31Count; ++c) {
      if (std::strcmp(topologies::kCmu31[c].name, joint) != 0) continue;
      const JointSpec& cmu = topologies::kCmu31Joints[c];
      if (cmu.dof != 1) break;
      const Eigen::Quaterniond r = Eigen::Quaterniond::FromTwoVectors(axis(hinge), axis(cmu));
      const int parent = suit.segments[s].parent;
      for (int d = 0; d < suit.count; ++d) {
        if (parent >= 0 && below(suit, d, parent)) q[d] = r;
      }
    }
  }
  return q;
}

}  // namespace

bool retarget_to_suit23(const bvh::Clip& clip, SuitRetarget* out, std::string* error,
                        bool align_hinges) {
  SuitRetarget map;
  map.suit = log::find_topology("suit23");
  map.segment_of_clip_joint.assign(clip.joints.size(), -1);
  for (int s = 0; s < map.suit->count; ++s) {
    const Segment& seg = map.suit->segments[s];
    const char* joint_name = cmu_joint_for(seg.name);
    const int j = joint_name == nullptr ? -1 : find_joint(clip, joint_name);
    if (j < 0) {
      *error = std::string("the clip has no joint '") + (joint_name ? joint_name : "?") +
               "' for the suit's " + seg.name + " (the simulator knows the CMU skeleton)";
      return false;
    }
    map.clip_joint_of_segment.push_back(j);
    if (map.segment_of_clip_joint[j] < 0) {
      map.segment_of_clip_joint[j] = s;
      if (seg.has_sensor) map.sensor_joints.push_back(j);
    } else if (seg.has_sensor) {
      map.sensor_joints.push_back(j);  // T8 shares Spine1 with T12: the joint carries a sensor
      map.segment_of_clip_joint[j] = s;
    }
  }
  map.q_joint_segment = align_hinges ? hinge_frames(*map.suit)
                                     : std::vector<Eigen::Quaterniond>(
                                           map.suit->count, Eigen::Quaterniond::Identity());
  *out = map;
  return true;
}

std::vector<std::vector<Eigen::Quaterniond>> suit_truth(const bvh::Clip& clip,
                                                        const SuitRetarget& map) {
  std::vector<std::vector<Eigen::Quaterniond>> out(clip.frame_count);
  for (int f = 0; f < clip.frame_count; ++f) {
    const std::vector<Eigen::Quaterniond> world = bvh::global_rotations(clip, f);
    for (size_t s = 0; s < map.clip_joint_of_segment.size(); ++s) {
      out[f].push_back(world[map.clip_joint_of_segment[s]] * map.q_joint_segment[s]);
    }
  }
  return out;
}

bvh::Clip suit_to_clip(const bvh::Clip& clip, const SuitRetarget& map,
                       const std::vector<std::vector<Eigen::Quaterniond>>& suit_world,
                       const std::vector<Eigen::Vector3d>& root_m, double metres_per_unit) {
  bvh::Clip out = clip;
  const int joints = static_cast<int>(clip.joints.size());
  std::vector<Eigen::Quaterniond> world(joints);
  for (int f = 0; f < clip.frame_count && f < static_cast<int>(suit_world.size()); ++f) {
    for (int j = 0; j < joints; ++j) {
      const int parent = clip.joints[j].parent;
      const int s = map.segment_of_clip_joint[j];
      const Eigen::Quaterniond parent_world =
          parent < 0 ? Eigen::Quaterniond::Identity() : world[parent];
      world[j] = s >= 0 ? suit_world[f][s] * map.q_joint_segment[s].conjugate() : parent_world;
      bvh::set_local_rotation(out, f, j, parent_world.conjugate() * world[j]);
    }
    if (f < static_cast<int>(root_m.size())) {
      bvh::set_root_position(out, f, root_m[f] / metres_per_unit);
    }
  }
  return out;
}

}  // namespace suitkf::sim

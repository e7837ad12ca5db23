// Makes the browser test's inputs from a real clip (data/mocap/cmu/02_01.bvh, CMU Graphics Lab
// motion-capture database; see data/mocap/cmu/README.md):
//   OUT.skflog         a suitkf log as `suitkf log` writes it (LogWriter, suit-link wire frames
//   from
//                      protocol::encode_payload): a device hello for the cmu31 skeleton, then one
//                      pose frame per clip frame (120 Hz), with two frames missing (a sequence gap)
//                      and, in frames 150..170, the rigid LHipJoint twisted 30 degrees (a joint
//                      outside its range, for the page to colour)
//   OUT.wire           the same hello and pose frames as a controller sends them (for --live)
//   OUT.expected.json  the forward kinematics of the log as read back (joint positions, metres,
//                      by sequence number) and of the clip itself (by frame index), and which
//                      frames carry the injected violation
// usage: make_view_test_log CLIP.bvh OUT_PREFIX
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "suitkf/bvh/bvh.hpp"
#include "suitkf/bvh/bvh_pose.hpp"
#include "suitkf/estimator/topologies/cmu31.hpp"
#include "suitkf/estimator/topology_hash.hpp"
#include "suitkf/log/known_topologies.hpp"
#include "suitkf/log/log_reader.hpp"
#include "suitkf/log/log_writer.hpp"
#include "suitkf/log/pose_stream.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace {

using namespace suitkf;

constexpr uint32_t kFirstSequence = 1000;
constexpr int kMissing[] = {40, 41};  // frames the "host" never received
constexpr int kTwistFirst = 150, kTwistLast = 170;
constexpr int kTwistJoint = 1;  // LHipJoint: rigid within +-2 degrees
constexpr double kTwistRad = 30.0 * M_PI / 180.0;

int fail(const std::string& message) {
  std::fprintf(stderr, "make_view_test_log: %s\n", message.c_str());
  return 1;
}

bool missing(int f) { return f == kMissing[0] || f == kMissing[1]; }

// World rotations of frame f, with the injected twist.
std::vector<Eigen::Quaterniond> world_rotations(const bvh::Clip& clip, int f) {
  std::vector<Eigen::Quaterniond> world(clip.joints.size());
  for (size_t j = 0; j < clip.joints.size(); ++j) {
    Eigen::Quaterniond local = bvh::local_rotation(clip, f, static_cast<int>(j));
    if (static_cast<int>(j) == kTwistJoint && f >= kTwistFirst && f <= kTwistLast) {
      local = local * Eigen::Quaterniond(Eigen::AngleAxisd(kTwistRad, Eigen::Vector3d::UnitX()));
    }
    const int p = clip.joints[j].parent;
    world[j] = p < 0 ? local : world[p] * local;
  }
  return world;
}

void append_wire(std::string* wire, const uint8_t* bytes, size_t n) {
  wire->append(reinterpret_cast<const char*>(bytes), n);
}

// pos[i] = pos[parent] + R(q_world_parent) offset_i: the same rule the page uses, computed here
// independently of it.
std::vector<Eigen::Vector3d> forward_kinematics(const std::vector<Eigen::Quaterniond>& world,
                                                const std::vector<int>& parents,
                                                const std::vector<Eigen::Vector3d>& offsets,
                                                const Eigen::Vector3d& root) {
  std::vector<Eigen::Vector3d> pos(world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    const int p = parents[i];
    pos[i] = p < 0 ? root : Eigen::Vector3d(pos[p] + world[p] * offsets[i]);
  }
  return pos;
}

void append_positions(const std::vector<Eigen::Vector3d>& pos, std::string* out) {
  *out += "[";
  char buf[96];
  for (size_t i = 0; i < pos.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%s[%.6f,%.6f,%.6f]", i ? "," : "", pos[i].x(), pos[i].y(),
                  pos[i].z());
    *out += buf;
  }
  *out += "]";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) return fail("usage: make_view_test_log CLIP.bvh OUT_PREFIX");
  const bvh::ParseResult parsed = bvh::read_file(argv[1]);
  if (!parsed.ok()) return fail(std::string(argv[1]) + ": " + parsed.error.message);
  const bvh::Clip& clip = parsed.clip;
  const log::KnownTopology* suit = log::find_topology("cmu31");
  if (suit == nullptr || static_cast<int>(clip.joints.size()) != suit->count) {
    return fail("the clip is not the CMU 31-joint skeleton");
  }
  const std::string prefix = argv[2];
  const std::string log_path = prefix + ".skflog";
  std::remove(log_path.c_str());
  log::LogWriter writer;
  std::string error;
  if (!writer.open(log_path, log::WriterOptions{}, &error)) return fail(error);

  std::string wire;
  uint8_t frame[protocol::kMaxWireFrameSize];
  protocol::DeviceHello hello;
  std::snprintf(hello.board_name, sizeof(hello.board_name), "%s", "cmu-replay");
  hello.topology_hash = suit->hash;
  hello.segment_count = static_cast<uint8_t>(suit->count);
  hello.frame_rate_hz = static_cast<uint16_t>(std::lround(1.0 / clip.frame_time_s));
  protocol::EncodeResult e = protocol::encode_payload(hello, protocol::ByteSpan(frame));
  if (e.status != protocol::Status::kOk) return fail("cannot encode the hello");
  uint64_t host_us = log::unix_time_us();
  // The log holds a wire frame without its 0x00 delimiter.
  if (!writer.append_link_frame(0, host_us, frame, e.size - 1, &error)) return fail(error);
  append_wire(&wire, frame, e.size);

  for (int f = 0; f < clip.frame_count; ++f) {
    protocol::PoseFrame pose;
    pose.sequence = kFirstSequence + static_cast<uint32_t>(f);
    pose.timestamp_us = static_cast<uint64_t>(std::llround(f * clip.frame_time_s * 1e6));
    pose.flags = protocol::kPoseRootPositionValid;
    pose.segment_count = static_cast<uint8_t>(suit->count);
    const Eigen::Vector3d root = bvh::root_position(clip, f) * topologies::kCmuUnitM * 1000.0;
    for (int k = 0; k < 3; ++k)
      pose.root_position_mm[k] = static_cast<int32_t>(std::lround(root[k]));
    const std::vector<Eigen::Quaterniond> world = world_rotations(clip, f);
    for (int i = 0; i < suit->count; ++i) {
      const Eigen::Quaterniond q = world[i].normalized();
      const double c[4] = {q.w(), q.x(), q.y(), q.z()};
      for (int k = 0; k < 4; ++k) {
        pose.segments[i].q_world_segment_q14[k] = protocol::to_q14(static_cast<float>(c[k]));
      }
    }
    e = protocol::encode_payload(pose, protocol::ByteSpan(frame));
    if (e.status != protocol::Status::kOk) return fail("cannot encode a pose frame");
    append_wire(&wire, frame, e.size);
    if (missing(f)) continue;
    host_us += 8333;
    if (!writer.append_link_frame(0, host_us, frame, e.size - 1, &error)) return fail(error);
  }
  if (!writer.close(&error)) return fail(error);
  std::ofstream(prefix + ".wire", std::ios::binary) << wire;

  // The log's forward kinematics, from the log as read back.
  const log::ReadResult read = log::read_log(log_path);
  if (!read.ok()) return fail(read.error);
  const log::PoseStream stream = log::decode_pose_stream(read.records, 0);
  std::vector<int> parents;
  std::vector<Eigen::Vector3d> offsets;
  for (int i = 0; i < suit->count; ++i) {
    const float* o = suit->segments[i].offset_m;
    parents.push_back(suit->segments[i].parent);
    offsets.emplace_back(o[0], o[1], o[2]);
  }
  std::string json = "{\"names\":[";
  for (int i = 0; i < suit->count; ++i) {
    json += std::string(i ? "," : "") + "\"" + suit->segments[i].name + "\"";
  }
  json += "],\"twist\":{\"joint\":" + std::to_string(kTwistJoint) +
          ",\"first_seq\":" + std::to_string(kFirstSequence + kTwistFirst) +
          ",\"last_seq\":" + std::to_string(kFirstSequence + kTwistLast) + "},\"log_fk\":{";
  for (size_t k = 0; k < stream.poses.size(); ++k) {
    const protocol::PoseFrame& p = stream.poses[k].pose;
    std::vector<Eigen::Quaterniond> world;
    for (int i = 0; i < suit->count; ++i) {
      const int16_t* q = p.segments[i].q_world_segment_q14;
      world.push_back(Eigen::Quaterniond(protocol::from_q14(q[0]), protocol::from_q14(q[1]),
                                         protocol::from_q14(q[2]), protocol::from_q14(q[3]))
                          .normalized());
    }
    const Eigen::Vector3d root(p.root_position_mm[0], p.root_position_mm[1], p.root_position_mm[2]);
    json += (k ? ",\"" : "\"") + std::to_string(p.sequence) + "\":";
    append_positions(forward_kinematics(world, parents, offsets, root * 1e-3), &json);
  }
  // The clip's own forward kinematics (BVH: offsets in CMU units, 0.056444 m).
  json += "},\"log_sequences\":[";
  for (size_t k = 0; k < stream.poses.size(); ++k) {
    json += (k ? "," : "") + std::to_string(stream.poses[k].pose.sequence);
  }
  json += "],\"clip_fk\":[";
  std::vector<Eigen::Vector3d> clip_offsets;
  for (const bvh::Joint& j : clip.joints) clip_offsets.push_back(j.offset * topologies::kCmuUnitM);
  clip_offsets[0].setZero();  // the root's offset is in its position
  for (int f = 0; f < clip.frame_count; ++f) {
    const Eigen::Vector3d root =
        (bvh::root_position(clip, f) + clip.joints[0].offset) * topologies::kCmuUnitM;
    json += f ? "," : "";
    append_positions(
        forward_kinematics(bvh::global_rotations(clip, f), parents, clip_offsets, root), &json);
  }
  json += "]}\n";
  std::ofstream(prefix + ".expected.json") << json;
  std::printf("%s: %zu poses (%llu missed), %d clip frames\n", log_path.c_str(),
              stream.poses.size(), static_cast<unsigned long long>(stream.missed_frames),
              clip.frame_count);
  return 0;
}

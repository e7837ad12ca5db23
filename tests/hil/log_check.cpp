#include "log_check.hpp"

#include <cmath>

#include "suitkf/log/known_topologies.hpp"
#include "suitkf/log/log_reader.hpp"

namespace suitkf::hil {

std::string LogVerdict::summary() const {
  std::string s = log::describe(stream) + (topology.empty() ? "" : ", suit " + topology);
  for (const std::string& f : failures) s += "\n  FAIL: " + f;
  return s;
}

LogVerdict check_log(const std::string& path, uint64_t min_frames) {
  LogVerdict v;
  const log::ReadResult read = log::read_log(path);
  if (!read.ok()) {
    v.failures.push_back(path + ": " + read.error);
    return v;
  }
  if (read.report.corrupt_records != 0 || read.report.torn_tail_bytes != 0) {
    v.failures.push_back(std::to_string(read.report.corrupt_records) + " corrupt records, " +
                         std::to_string(read.report.torn_tail_bytes) + " torn tail bytes");
  }
  v.stream = log::decode_pose_stream(read.records, 0);
  const log::PoseStream& s = v.stream;
  const log::KnownTopology* suit =
      s.has_hello ? log::find_topology(s.hello.topology_hash) : nullptr;
  if (!s.has_hello) {
    v.failures.push_back("no hello");
  } else if (suit == nullptr) {
    v.failures.push_back("the hello's topology hash " + std::to_string(s.hello.topology_hash) +
                         " is not a known suit");
  } else {
    v.topology = suit->name;
  }
  if (s.undecodable != 0) v.failures.push_back(std::to_string(s.undecodable) + " undecodable");
  if (s.missed_frames != 0 || s.duplicate_frames != 0 || s.restarts != 0) {
    v.failures.push_back("sequence: " + log::describe(s));
  }
  if (s.poses.size() < min_frames) {
    v.failures.push_back(std::to_string(s.poses.size()) + " frames, expected at least " +
                         std::to_string(min_frames));
  }
  size_t bad_poses = 0;
  for (const log::TimedPose& p : s.poses) {
    bool good = suit == nullptr || p.pose.segment_count == suit->count;
    for (int i = 0; good && i < p.pose.segment_count; ++i) {
      double n2 = 0;
      for (int16_t c : p.pose.segments[i].q_world_segment_q14) n2 += (c / 16384.0) * (c / 16384.0);
      good = std::fabs(std::sqrt(n2) - 1.0) < 1e-3;
    }
    bad_poses += !good;
  }
  if (bad_poses != 0) {
    v.failures.push_back(std::to_string(bad_poses) + " poses of the wrong size or not unit");
  }
  return v;
}

}  // namespace suitkf::hil

// What the end-to-end tests require of a log the logger wrote from the Linux board: it reads
// back without corrupt or torn records, suit 0 sent a hello whose topology hash the host knows,
// every link frame decodes, the pose frames cover at least `min_frames` consecutive sequence
// numbers with none missed, duplicated or restarted, and every pose is the known suit's with
// unit quaternions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/log/pose_stream.hpp"

namespace suitkf::hil {

struct LogVerdict {
  std::vector<std::string> failures;  // empty: the log passes
  log::PoseStream stream;
  std::string topology;  // the known suit's name, if any

  bool ok() const { return failures.empty(); }
  std::string summary() const;
};

LogVerdict check_log(const std::string& path, uint64_t min_frames);

}  // namespace suitkf::hil

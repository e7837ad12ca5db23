#include "recording_input.hpp"

#include <cstdio>

#include "suitkf/calibration/suit_calibration.hpp"
#include "suitkf/log/known_topologies.hpp"

namespace suitkf::cli {

bool load_recording_input(const char* command, const std::string& path,
                          const std::optional<std::string>& map_path, RecordingInput* out) {
  io::LoadError err;
  if (!io::load_suit_recording(path, &out->recording, &err)) {
    std::fprintf(stderr, "suitkf %s: %s:%d: %s\n", command, path.c_str(), err.line,
                 err.message.c_str());
    return false;
  }
  out->map = io::qmt_sensor_map();
  if (map_path && !io::load_sensor_map(*map_path, &out->map, &err)) {
    std::fprintf(stderr, "suitkf %s: %s:%d: %s\n", command, map_path->c_str(), err.line,
                 err.message.c_str());
    return false;
  }
  const log::KnownTopology* suit = log::find_topology(out->map.topology.c_str());
  if (suit == nullptr || suit->hash != calibration::boards_suit().topology_hash) {
    std::fprintf(stderr,
                 "suitkf %s: topology \"%s\": only suit23 has calibration poses (boards/common)\n",
                 command, out->map.topology.c_str());
    return false;
  }
  std::vector<std::string> names;
  for (int i = 0; i < suit->count; ++i) names.push_back(suit->segments[i].name);
  edit::RecordingOnSuit& on = out->on_suit;
  on.recording = &out->recording;
  on.suit = suit;
  std::string error;
  if (!io::resolve_sensor_map(out->map, out->recording, names, &on.sensor_of_segment, &error)) {
    std::fprintf(stderr, "suitkf %s: %s: %s\n", command,
                 map_path ? map_path->c_str() : "the default map (data/suit's names)",
                 error.c_str());
    return false;
  }
  double q[4];
  io::model_from_recording_world(out->map.up, q);
  on.q_model_recording = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  return true;
}

}  // namespace suitkf::cli

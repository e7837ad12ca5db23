#include "recording_nodes.hpp"

#include <cmath>

#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/sensors/suit_can.hpp"

namespace suitkf::linux_board {

namespace suit_can = sensors::suit_can;

bool RecordingNodes::load(const std::string& csv_path, int first_row, int rows,
                          std::string* error) {
  io::LoadError err;
  if (!io::load_suit_recording(csv_path, &recording_, &err)) {
    *error = csv_path + ":" + std::to_string(err.line) + ": " + err.message;
    return false;
  }
  const int available = recording_.row_count() - first_row;
  if (first_row < 0 || available <= 0) {
    *error = csv_path + " has " + std::to_string(recording_.row_count()) + " rows";
    return false;
  }
  first_row_ = first_row;
  rows_ = rows > 0 && rows < available ? rows : available;
  nodes_.clear();
  for (int c = 0; c < recording_.segment_count(); ++c) {
    const int seg = io::suit23_segment_for(recording_.segment_names[c]);
    if (seg < 0) continue;
    const uint8_t id = boards::kSuitSensorIds[seg];
    if (suit_can::valid_node(id)) nodes_.push_back({id, c});
  }
  if (nodes_.empty()) {
    *error = csv_path + ": no recorded IMU sits on a suit sensor";
    return false;
  }
  return true;
}

bool RecordingNodes::next_frames(bool loop, std::vector<hal::CanFrame>* out) {
  out->clear();
  if (row_ >= rows_) {
    if (!loop) return false;
    row_ = 0;
  }
  for (const Node& n : nodes_) {
    const io::SuitRecording::Sample& s = recording_.at(first_row_ + row_, n.column);
    double norm = 0;
    for (double v : s.q_wxyz) norm += v * v;
    norm = std::sqrt(norm);
    float q[4];
    for (int k = 0; k < 4; ++k) q[k] = static_cast<float>(s.q_wxyz[k] / norm);
    hal::CanFrame f;
    if (suit_can::encode_orientation(n.id, q, &f) == sensors::DecodeStatus::kOk) out->push_back(f);
  }
  ++row_;
  return true;
}

void RecordingNodes::heartbeats(uint8_t state, std::vector<hal::CanFrame>* out) const {
  out->clear();
  for (const Node& n : nodes_) {
    hal::CanFrame f;
    if (suit_can::encode_heartbeat(n.id, static_cast<suit_can::NodeState>(state), &f) ==
        sensors::DecodeStatus::kOk) {
      out->push_back(f);
    }
  }
}

}  // namespace suitkf::linux_board

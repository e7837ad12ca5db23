// The suit's CAN nodes played from a real recording (data/suit, host-tools' SuitRecording): each
// recorded IMU that sits on a suit sensor (io::suit23_segment_for, the mapping the firmware's
// host runs use) becomes node n = that sensor's bus id (boards/common kSuitSensorIds). The
// recording's lower-back IMU sits on L3, which has no sensor in the suit: it stays silent, and
// so do the suit's two shoulder sensors, which the recording lacks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "suitkf/hal/can_frame.hpp"
#include "suitkf/io/suit_recording.hpp"

namespace suitkf::linux_board {

class RecordingNodes {
 public:
  // false with *error if the recording cannot be read or has no row in [first_row, ...).
  bool load(const std::string& csv_path, int first_row, int rows, std::string* error);
  int node_count() const { return static_cast<int>(nodes_.size()); }
  int rows() const { return rows_; }
  int row() const { return row_; }
  // The orientation frames of the current row, one per node (suit_can encode), then advances;
  // false when the rows are used up (with loop: starts over instead).
  bool next_frames(bool loop, std::vector<hal::CanFrame>* out);
  // One heartbeat per node in the given NMT state code.
  void heartbeats(uint8_t state, std::vector<hal::CanFrame>* out) const;

 private:
  struct Node {
    uint8_t id;
    int column;  // index of the recorded IMU
  };
  io::SuitRecording recording_;
  std::vector<Node> nodes_;
  int first_row_ = 0;
  int rows_ = 0;
  int row_ = 0;  // 0..rows_-1, relative to first_row_
};

}  // namespace suitkf::linux_board

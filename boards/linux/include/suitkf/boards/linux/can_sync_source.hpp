// A hal::SensorSource over a hal::CanPort speaking the suit's CAN protocol
// (drivers/sensors/include/suitkf/sensors/suit_can.hpp): begin_instant() sends SYNC k, collect()
// takes every orientation frame 0x180 + n until the deadline or until every sensor has answered.
// A node's frame belongs to the instant of the last SYNC before it, so the sample's timestamp is
// that instant; frames still queued when the next SYNC is due arrived late and are dropped (and
// counted), as is a node's second frame in one window. Node n is the sensor whose bus id is n in
// the suit table (SuitConfig::sensor_ids, the same ids the Xbus boards use as BIDs).
// Heartbeats and error frames are recorded per node; they carry no sample.
#pragma once

#include <cstddef>
#include <cstdint>

#include "suitkf/firmware/board_control.hpp"
#include "suitkf/firmware/suit_config.hpp"
#include "suitkf/hal/can_port.hpp"
#include "suitkf/hal/clock.hpp"
#include "suitkf/hal/sensor_source.hpp"
#include "suitkf/sensors/suit_can.hpp"

namespace suitkf::linux_board {

struct CanSourceCounters {
  uint32_t syncs_sent = 0;
  uint32_t sync_send_failures = 0;
  uint32_t orientations = 0;  // accepted into a window
  uint32_t late = 0;          // arrived after their window closed
  uint32_t duplicates = 0;    // a node's second frame in one window
  uint32_t unknown_nodes = 0;
  uint32_t bad_frames = 0;  // rejected by suit_can::decode
  uint32_t heartbeats = 0;
  uint32_t node_errors = 0;  // 0x080 + n error reports
  uint32_t bus_errors = 0;   // controller error frames
  uint32_t overflows = 0;    // receive queue overflows
  uint32_t disconnects = 0;
};

class CanSyncSource final : public hal::SensorSource, public firmware::SampleLossCounter {
 public:
  static constexpr int kMaxNodes = sensors::suit_can::kMaxNodeId + 1;
  // Frames read before a SYNC at most: every node's answer and heartbeat several times over.
  static constexpr size_t kMaxDrainFrames = 4 * kMaxNodes;

  CanSyncSource(hal::CanPort* port, const hal::Clock* clock, const firmware::SuitConfig& suit);

  hal::IoStatus begin_instant(hal::TimeUs now_us) override;
  hal::IoStatus collect(hal::SensorSample* out, size_t capacity, size_t* count,
                        hal::TimeUs deadline_us) override;
  uint32_t lost_samples() const override;

  const CanSourceCounters& counters() const { return counters_; }
  size_t sensor_count() const { return sensor_count_; }
  // The last heartbeat state of node n (kBootUp until one arrived).
  sensors::suit_can::NodeState node_state(uint8_t node) const;
  // Set when the port reported kDisconnected; the board reconnects and clears it.
  bool disconnected() const { return disconnected_; }
  void clear_disconnected() { disconnected_ = false; }

 private:
  static constexpr uint8_t kUnmapped = 0xFF;

  // Handles one received frame; a sample for the current window goes to out.
  void take(const hal::CanFrame& f, bool in_window, hal::SensorSample* out, size_t capacity,
            size_t* count);
  void note_status(hal::IoStatus s);

  hal::CanPort* port_;
  const hal::Clock* clock_;
  uint8_t segment_for_node_[kMaxNodes];
  bool answered_[kMaxNodes] = {};
  sensors::suit_can::NodeState state_[kMaxNodes] = {};
  size_t sensor_count_ = 0;
  size_t fresh_ = 0;
  uint8_t sync_counter_ = 0;
  hal::TimeUs instant_us_ = 0;
  bool disconnected_ = false;
  CanSourceCounters counters_;
};

}  // namespace suitkf::linux_board

#include "suitkf/boards/linux/can_sync_source.hpp"

namespace suitkf::linux_board {

namespace suit_can = sensors::suit_can;

CanSyncSource::CanSyncSource(hal::CanPort* port, const hal::Clock* clock,
                             const firmware::SuitConfig& suit)
    : port_(port), clock_(clock) {
  for (int i = 0; i < kMaxNodes; ++i) segment_for_node_[i] = kUnmapped;
  for (int i = 0; i < suit.count && suit.sensor_ids != nullptr; ++i) {
    const uint8_t node = suit.sensor_ids[i];
    if (!suit_can::valid_node(node)) continue;
    segment_for_node_[node] = static_cast<uint8_t>(i);
    ++sensor_count_;
  }
}

hal::IoStatus CanSyncSource::begin_instant(hal::TimeUs now_us) {
  // What is still queued answered the previous SYNC after its window closed. Bounded: a node
  // that floods the bus (a babbling node) would otherwise keep this loop reading for as long as
  // it babbles and the device loop would miss its instants; what is left stays queued (or the
  // kernel drops it and says so, kOverflow).
  hal::CanFrame f;
  hal::TimeUs arrival = 0;
  for (size_t drained = 0; drained < kMaxDrainFrames; ++drained) {
    const hal::IoStatus s = port_->receive(&f, &arrival, 0);
    if (s == hal::IoStatus::kOk) {
      take(f, false, nullptr, 0, nullptr);
      continue;
    }
    note_status(s);
    if (s == hal::IoStatus::kTimeout || s == hal::IoStatus::kDisconnected) break;
  }
  instant_us_ = now_us;
  fresh_ = 0;
  for (bool& a : answered_) a = false;
  hal::CanFrame sync;
  suit_can::encode_sync(sync_counter_++, &sync);
  const hal::IoStatus s = port_->send(sync, 1);
  if (s == hal::IoStatus::kOk) {
    ++counters_.syncs_sent;
  } else {
    ++counters_.sync_send_failures;
    note_status(s);
  }
  return s;
}

hal::IoStatus CanSyncSource::collect(hal::SensorSample* out, size_t capacity, size_t* count,
                                     hal::TimeUs deadline_us) {
  *count = 0;
  while (fresh_ < sensor_count_ && *count < capacity) {
    const hal::TimeUs now = clock_->now_us();
    if (now >= deadline_us) break;
    const uint32_t wait_ms = static_cast<uint32_t>((deadline_us - now) / 1000u);
    hal::CanFrame f;
    hal::TimeUs arrival = 0;
    const hal::IoStatus s = port_->receive(&f, &arrival, wait_ms);
    if (s == hal::IoStatus::kOk) {
      take(f, true, out, capacity, count);
      continue;
    }
    note_status(s);
    if (s == hal::IoStatus::kDisconnected) return s;
    if (s == hal::IoStatus::kTimeout && wait_ms == 0) break;
  }
  return hal::IoStatus::kOk;
}

void CanSyncSource::take(const hal::CanFrame& f, bool in_window, hal::SensorSample* out,
                         size_t capacity, size_t* count) {
  suit_can::Message m;
  if (suit_can::decode(f, &m) != sensors::DecodeStatus::kOk) {
    ++counters_.bad_frames;
    return;
  }
  switch (m.kind) {
    case suit_can::MessageKind::kSync:
      return;  // another controller on the bus; ours are not looped back
    case suit_can::MessageKind::kHeartbeat:
      ++counters_.heartbeats;
      state_[m.node_id] = m.state;
      return;
    case suit_can::MessageKind::kError:
      ++counters_.node_errors;
      return;
    case suit_can::MessageKind::kOrientation:
      break;
  }
  const uint8_t seg = segment_for_node_[m.node_id];
  if (seg == kUnmapped) {
    ++counters_.unknown_nodes;
    return;
  }
  if (!in_window) {
    ++counters_.late;
    return;
  }
  if (answered_[m.node_id] || *count >= capacity) {
    ++counters_.duplicates;
    return;
  }
  answered_[m.node_id] = true;
  ++fresh_;
  ++counters_.orientations;
  hal::SensorSample& s = out[(*count)++];
  s = hal::SensorSample{};
  s.segment = seg;
  s.sensor_id = m.node_id;
  s.status = hal::SampleStatus::kFresh;
  s.timestamp_us = instant_us_;  // sampled at the SYNC (suit_can.hpp, "Timing")
  for (int k = 0; k < 4; ++k) s.q_wxyz[k] = m.q_wxyz[k];
}

void CanSyncSource::note_status(hal::IoStatus s) {
  switch (s) {
    case hal::IoStatus::kBusError:
      ++counters_.bus_errors;
      break;
    case hal::IoStatus::kOverflow:
      ++counters_.overflows;
      break;
    case hal::IoStatus::kDisconnected:
      if (!disconnected_) ++counters_.disconnects;
      disconnected_ = true;
      break;
    default:
      break;
  }
}

uint32_t CanSyncSource::lost_samples() const {
  return counters_.late + counters_.duplicates + counters_.bad_frames + counters_.overflows;
}

suit_can::NodeState CanSyncSource::node_state(uint8_t node) const {
  return node < kMaxNodes ? state_[node] : suit_can::NodeState::kBootUp;
}

}  // namespace suitkf::linux_board

// The device loop: one frame per period of the board's Clock.
//   instant:  begin a sampling instant on the SensorSource, collect its samples until the frame's
//             collection deadline, align them, step the filter (fresh segments fused, the others
//             predicted and flagged), send the pose frame if the host asked for them;
//   boundary: read what the host sent, serve its commands with an Ack, send the hello (until the
//             host speaks) and, every N frames, the diagnostics; sleep until the next instant.
// A late or missing sensor costs only its own segment's freshness: collection ends at the
// deadline whatever arrived. A frame that overruns the next instant skips the instants it missed
// instead of drifting. Skipped instants get no frame and no sequence number: sequence numbers
// count the frames the device produced, so a gap on the host is a frame lost on the way; the
// skip shows in the timestamps, the measured frame rate and overruns().
//
// Freestanding: static storage only (the board owns one DeviceLoop as a static object), no heap,
// no exceptions. S is the filter's scalar: float on the M4F, Fixed32 on the M3, double on a host.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "suitkf/firmware/board_control.hpp"
#include "suitkf/firmware/command_handler.hpp"
#include "suitkf/firmware/diagnostics_report.hpp"
#include "suitkf/firmware/estimation.hpp"
#include "suitkf/firmware/loop_config.hpp"
#include "suitkf/firmware/pose_encoding.hpp"
#include "suitkf/firmware/sample_alignment.hpp"
#include "suitkf/hal/clock.hpp"
#include "suitkf/hal/host_link.hpp"
#include "suitkf/hal/sensor_source.hpp"
#include "suitkf/protocol/suit_link.hpp"

namespace suitkf::firmware {

struct LoopPorts {
  hal::Clock* clock = nullptr;
  hal::SensorSource* sensors = nullptr;
  hal::HostLink* link = nullptr;
  BoardControl* board = nullptr;              // optional: no bootloader without it
  const SampleLossCounter* losses = nullptr;  // optional: the source's bus-level losses
  // optional: where the calibration is kept across a reset (calibration_record.hpp)
  ConfigStore* store = nullptr;
};

inline constexpr size_t kMaxCommandsPerFrame = 16;
inline constexpr size_t kHostReadChunk = 64;
inline constexpr int kMaxHostReadsPerFrame = 16;  // bounds the boundary's time on a flooding host
// The most commands one chunk can hold (the shortest, Start and Stop, on the wire). The loop reads
// no further chunk than its command buffer can take whole: the rest waits on the link for the
// next boundary (a host that sends a calibration's dozen commands at once loses none). A chunk's
// commands beyond the buffer are still answered kBusy.
inline constexpr size_t kMaxCommandsPerChunk =
    kHostReadChunk / protocol::wire_frame_size(protocol::kCommandFixedSize);

template <class S, int N>
class DeviceLoop {
 public:
  Status configure(const SuitConfig& suit, const LoopConfig& config, const LoopPorts& ports) {
    if (!valid(config) || ports.clock == nullptr || ports.sensors == nullptr ||
        ports.link == nullptr) {
      return Status::kBadArgument;
    }
    const Status st = est_.configure(suit, config);
    if (st != Status::kOk) return st;
    config_ = config;
    ports_ = ports;
    period_us_ = period_us(config.rate_hz);
    collect_us_ =
        static_cast<hal::TimeUs>(static_cast<float>(period_us_) * config.collect_fraction);
    hello_every_frames_ = static_cast<uint32_t>(config.rate_hz + 0.5f);
    state_ = StreamState{};
    state_.running = config.run_without_host;
    frame_ = 0;
    sequence_ = 0;
    host_spoke_ = false;
    next_us_ = ports.clock->now_us();
    diag_ = DiagnosticsReport{};
    diag_.start(next_us_);
    frames_in_interval_ = 0;
    load_calibration();
    encode_record();
    send_start_delimiter();
    send_hello();  // at boot, then once a second until the host speaks
    return Status::kOk;
  }

  // What configure() found in the store: kOk (applied), kEmpty (no store, or nothing stored), or
  // why a stored calibration was refused (the suit then runs uncalibrated).
  RecordStatus stored_calibration() const { return stored_calibration_; }
  uint32_t store_failures() const { return store_failures_; }  // saves that did not take

  // A new host on the link while the loop runs (the last one went away without a Stop: killed,
  // unplugged): greets it as configure() would, with the start delimiter and a hello (then once
  // a second until it speaks), but keeps the filter and the frame numbering, so that the host can
  // count the frames produced while nobody listened as missing instead of seeing a restart.
  void resume_for_new_host() {
    host_spoke_ = false;
    decoder_ = protocol::FrameDecoder{};
    command_count_ = 0;
    report_offset_ = 0;  // the new host has not seen the calibration
    send_start_delimiter();
    send_hello();
  }

  // One frame: waits for its instant, then the instant's work and the boundary's.
  void run_frame() {
    ports_.clock->sleep_until_us(next_us_);
    const hal::TimeUs instant = next_us_;
    if (state_.running) estimate(instant);
    serve_boundary();
    ++frame_;
    next_us_ = instant + period_us_;
    const hal::TimeUs now = ports_.clock->now_us();
    if (now >= next_us_ + period_us_) {
      const hal::TimeUs missed = (now - next_us_) / period_us_;
      next_us_ += missed * period_us_;
      overruns_ += static_cast<uint32_t>(missed);
    }
  }

  const Estimation<S, N>& estimation() const { return est_; }
  const StreamState& state() const { return state_; }
  uint32_t frame() const { return frame_; }        // loop frames since configure
  uint32_t sequence() const { return sequence_; }  // estimated frames since Start
  uint32_t overruns() const { return overruns_; }  // instants skipped after overlong frames
  const DiagnosticsReport& diagnostics() const { return diag_; }
  const protocol::PoseFrame& last_pose() const { return pose_; }
  const protocol::DecoderStats& host_rx_stats() const { return decoder_.stats(); }
  hal::TimeUs period() const { return period_us_; }

 private:
  void estimate(hal::TimeUs instant) {
    hal::SensorSource& src = *ports_.sensors;
    size_t n = 0;
    src.begin_instant(instant);
    src.collect(samples_, kSampleCapacity, &n, instant + collect_us_);
    const AlignmentCounts c =
        align_samples(samples_, n, instant, period_us_, est_.model(), frame_, &input_, &latest_);
    if (est_.calibrating()) {
      using Calibration = typename Estimation<S, N>::Calibration;
      const Calibration progress = est_.add_calibration_frame(latest_, frame_);
      if (progress == Calibration::kDone) {
        save_calibration();
        send_ack(calibration_command_, protocol::AckResult::kOk);
      }
      if (progress == Calibration::kFailed)
        send_ack(calibration_command_, protocol::AckResult::kFailed);
    }
    diag_.add_dropped(c.dropped);
    diag_.add_stale(c.stale);
    const hal::TimeUs t0 = ports_.clock->now_us();
    est_.step(input_);
    const hal::TimeUs t1 = ports_.clock->now_us();
    diag_.add_frame(static_cast<uint32_t>(t1 - t0));
    encode_pose(est_.filter(), sequence_, instant, &pose_);
    if (state_.streaming) {
      send(pose_, true);
      send_report_chunk();
    }
    ++sequence_;
    if (++frames_in_interval_ >= config_.diagnostics_every_frames) {
      frames_in_interval_ = 0;
      const uint32_t lost = ports_.losses != nullptr ? ports_.losses->lost_samples() : 0;
      send(diag_.report(ports_.clock->now_us(), lost, decoder_.stats().total_errors()), false);
    }
  }

  void serve_boundary() {
    read_host();
    for (size_t i = 0; i < command_count_; ++i) {
      const protocol::AckResult result =
          handle_command(commands_[i], config_.run_without_host, ports_.board,
                         calibration_hold_frames(), &est_, &state_);
      if (state_.ack_deferred) {
        state_.ack_deferred = false;
        calibration_command_ = commands_[i];
      } else {
        send_ack(commands_[i], result);
      }
      if (state_.reboot && ports_.board != nullptr) {
        state_.reboot = false;
        ports_.board->reboot_to_bootloader();
      }
    }
    command_count_ = 0;
    if (state_.calibration_changed) {  // one store write per boundary, however many commands
      state_.calibration_changed = false;
      save_calibration();
    }
    if (!state_.running && est_.calibrating()) {  // stopped during the hold
      est_.cancel_calibration();
      send_ack(calibration_command_, protocol::AckResult::kFailed);
    }
    if (state_.restart) {  // Start after a stop (or at first): frame 0 is the next instant
      state_.restart = false;
      sequence_ = 0;
      frames_in_interval_ = 0;
      diag_.start(ports_.clock->now_us());
      report_offset_ = 0;  // a new stream begins with the calibration it runs on
    }
    if (!host_spoke_ && frame_ > 0 && frame_ % hello_every_frames_ == 0) send_hello();
  }

  void read_host() {
    uint8_t chunk[kHostReadChunk];
    for (int r = 0; r < kMaxHostReadsPerFrame; ++r) {
      if (command_count_ + kMaxCommandsPerChunk > kMaxCommandsPerFrame) break;
      const hal::IoResult got = ports_.link->receive(chunk, sizeof chunk, 0);
      if (!got.ok() || got.bytes == 0) break;
      decoder_.push(protocol::ConstByteSpan(chunk, got.bytes), [this](const protocol::Message& m) {
        if (m.type != protocol::MessageType::kCommand) return;  // only commands flow this way
        host_spoke_ = true;
        if (command_count_ < kMaxCommandsPerFrame) {
          commands_[command_count_++] = m.command;
        } else {
          send_ack(m.command, protocol::AckResult::kBusy);
        }
      });
    }
  }

  void load_calibration() {
    stored_calibration_ = RecordStatus::kEmpty;
    size_t size = 0;
    if (ports_.store == nullptr || !ports_.store->load(record_, sizeof record_, &size)) return;
    CalibrationRecord r;
    stored_calibration_ =
        decode_calibration(protocol::ConstByteSpan(record_, size), est_.suit().topology_hash, &r);
    if (stored_calibration_ == RecordStatus::kOk && est_.apply_calibration(r) != Status::kOk)
      stored_calibration_ = RecordStatus::kBadValue;
  }

  // The calibration the estimator runs on, as a record: what is stored and what is reported.
  void encode_record() {
    CalibrationRecord r;
    est_.export_calibration(&r);
    record_size_ = encode_calibration(r, protocol::ByteSpan(record_, sizeof record_));
  }

  // After a calibration: the mountings and the joint axes the host has set, for the next boot,
  // and for the host, reported from the first chunk again.
  void save_calibration() {
    encode_record();
    report_offset_ = 0;
    if (ports_.store == nullptr) return;
    if (record_size_ == 0 || !ports_.store->save(record_, record_size_)) ++store_failures_;
  }

  // One chunk of the calibration report per pose frame until the record is through: 8 frames
  // for the 23-segment suit, 140 bytes on a link that carries 240-byte pose frames.
  void send_report_chunk() {
    if (report_offset_ >= record_size_) return;
    protocol::CalibrationChunk c;
    c.offset = static_cast<uint16_t>(report_offset_);
    c.total = static_cast<uint16_t>(record_size_);
    const size_t left = record_size_ - report_offset_;
    c.size = static_cast<uint8_t>(left < sizeof c.bytes ? left : sizeof c.bytes);
    for (size_t i = 0; i < c.size; ++i) c.bytes[i] = record_[report_offset_ + i];
    send(c, false);
    report_offset_ += c.size;
  }

  uint32_t calibration_hold_frames() const {
    return static_cast<uint32_t>(config_.rate_hz * kCalibrationHoldS + 0.5f);
  }

  void send_ack(const protocol::Command& cmd, protocol::AckResult result) {
    protocol::Ack ack;
    ack.token = cmd.token;
    ack.code = cmd.code;
    ack.result = result;
    send(ack, false);
  }

  void send_hello() {
    protocol::DeviceHello h;
    const BoardIdentity& b = config_.board;
    h.firmware_major = b.firmware_major;
    h.firmware_minor = b.firmware_minor;
    h.firmware_patch = b.firmware_patch;
    h.board_id = b.board_id;
    for (size_t i = 0; b.name != nullptr && i < protocol::kBoardNameCapacity && b.name[i]; ++i) {
      h.board_name[i] = b.name[i];  // NUL-padded, not necessarily terminated
    }
    h.topology_hash = est_.suit().topology_hash;
    h.segment_count = static_cast<uint8_t>(est_.count());
    h.frame_rate_hz = static_cast<uint16_t>(config_.rate_hz + 0.5f);
    send(h, false);
  }

  // A lone 0x00 closes whatever partial frame the host's decoder holds (suit_link.hpp).
  void send_start_delimiter() {
    const uint8_t zero = protocol::kFrameDelimiter;
    ports_.link->send_frame(&zero, 1);
  }

  template <class Payload>
  void send(const Payload& payload, bool is_pose) {
    if (!ports_.link->host_attached()) {
      if (is_pose) diag_.add_link_drop();
      return;
    }
    const protocol::EncodeResult e = protocol::encode_payload(payload, protocol::ByteSpan(wire_));
    if (e.status != protocol::Status::kOk) return;
    if (ports_.link->send_frame(wire_, e.size) != hal::IoStatus::kOk && is_pose) {
      diag_.add_link_drop();
    }
  }

  static constexpr size_t kSampleCapacity = 2 * N;  // room for a duplicate of every sensor

  LoopConfig config_;
  LoopPorts ports_;
  Estimation<S, N> est_;
  FrameInput<S, N> input_;
  hal::SensorSample samples_[kSampleCapacity];
  LatestSamples latest_;
  protocol::FrameDecoder decoder_;
  protocol::Command commands_[kMaxCommandsPerFrame];
  protocol::Command calibration_command_;  // the calibration whose Ack waits for its hold
  uint8_t record_[kMaxCalibrationRecordSize] = {};
  size_t record_size_ = 0;    // of the record the estimator runs on (record_)
  size_t report_offset_ = 0;  // of its next chunk to report; record_size_: reported
  RecordStatus stored_calibration_ = RecordStatus::kEmpty;
  uint32_t store_failures_ = 0;
  size_t command_count_ = 0;
  protocol::PoseFrame pose_;
  uint8_t wire_[protocol::kMaxWireFrameSize] = {};
  DiagnosticsReport diag_;
  StreamState state_;
  hal::TimeUs period_us_ = 10000;
  hal::TimeUs collect_us_ = 7000;
  hal::TimeUs next_us_ = 0;
  uint32_t hello_every_frames_ = 100;
  uint32_t frames_in_interval_ = 0;
  uint32_t frame_ = 0;
  uint32_t sequence_ = 0;
  uint32_t overruns_ = 0;
  bool host_spoke_ = false;
};

}  // namespace suitkf::firmware

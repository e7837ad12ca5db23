#include "suitkf/simrun/host_board.hpp"

#include <algorithm>
#include <cstring>
#include <memory>

#include "suitkf/boards/board_main.hpp"
#include "suitkf/estimator/fixed_point.hpp"

namespace suitkf::simrun {
namespace {

class VirtualClock final : public hal::Clock {
 public:
  hal::TimeUs now_us() const override { return now_; }
  void sleep_until_us(hal::TimeUs deadline) override { now_ = std::max(now_, deadline); }
  void advance(hal::TimeUs us) { now_ += us; }

 private:
  hal::TimeUs now_ = 1000;
};

class StreamPort final : public hal::BytePort {
 public:
  StreamPort(VirtualClock* clock, const std::vector<uint8_t>& bytes)
      : clock_(clock), bytes_(bytes) {}
  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override {
    if (pos_ >= bytes_.size()) {
      clock_->advance(hal::TimeUs{timeout_ms} * 1000);
      return {hal::IoStatus::kTimeout, 0};
    }
    const size_t n = std::min({capacity, kChunk, bytes_.size() - pos_});
    std::memcpy(dst, bytes_.data() + pos_, n);
    pos_ += n;
    return {hal::IoStatus::kOk, n};
  }
  hal::IoResult write(const uint8_t*, size_t size, uint32_t) override {
    return {hal::IoStatus::kOk, size};
  }

 private:
  static constexpr size_t kChunk = 32;
  VirtualClock* clock_;
  const std::vector<uint8_t>& bytes_;
  size_t pos_ = 0;
};

class CaptureLink final : public hal::HostLink {
 public:
  CaptureLink(const std::vector<uint8_t>& from_host, std::vector<uint8_t>* to_host)
      : from_host_(from_host), to_host_(to_host) {}
  bool host_attached() const override { return true; }
  hal::IoStatus send_frame(const uint8_t* frame, size_t size) override {
    to_host_->insert(to_host_->end(), frame, frame + size);
    return hal::IoStatus::kOk;
  }
  hal::IoResult receive(uint8_t* dst, size_t capacity, uint32_t) override {
    if (pos_ >= from_host_.size()) return {hal::IoStatus::kTimeout, 0};
    const size_t n = std::min(capacity, from_host_.size() - pos_);
    std::memcpy(dst, from_host_.data() + pos_, n);
    pos_ += n;
    return {hal::IoStatus::kOk, n};
  }

 private:
  const std::vector<uint8_t>& from_host_;
  std::vector<uint8_t>* to_host_;
  size_t pos_ = 0;
};

template <class S>
HostBoardRun run(const std::vector<uint8_t>& sensor_bytes, const std::vector<uint8_t>& host_bytes,
                 uint32_t max_frames, bool heading_alignment) {
  HostBoardRun out;
  VirtualClock clock;
  StreamPort port(&clock, sensor_bytes);
  CaptureLink link(host_bytes, &out.device_bytes);
  // Large: on the heap, not the stack.
  auto source =
      std::make_unique<firmware::XbusBusSource>(&port, &clock, boards::kSuit, boards::kSuitRateHz);
  auto loop = std::make_unique<firmware::DeviceLoop<S, boards::kSuitSegments>>();
  firmware::LoopPorts ports;
  ports.clock = &clock;
  ports.sensors = source.get();
  ports.link = &link;
  ports.losses = source.get();
  firmware::LoopConfig config = boards::board_loop_config("host");
  config.heading_alignment = heading_alignment;
  if (loop->configure(boards::kSuit, config, ports) != Status::kOk) {
    out.error = "the device loop rejected the suit or its settings";
    return out;
  }
  uint32_t last_bytes = 0, idle = 0;
  while (out.frames_run < max_frames) {
    loop->run_frame();
    ++out.frames_run;
    const uint32_t bytes = source->bytes_received();
    idle = (bytes == last_bytes && bytes > 0) ? idle + 1 : 0;
    last_bytes = bytes;
    if (idle >= boards::kIdleFramesToEnd) break;
  }
  out.overruns = loop->overruns();
  return out;
}

}  // namespace

HostBoardRun run_host_board(HostScalar scalar, const std::vector<uint8_t>& sensor_bytes,
                            const std::vector<uint8_t>& host_bytes, uint32_t max_frames,
                            bool heading_alignment) {
  return scalar == HostScalar::kFloat
             ? run<float>(sensor_bytes, host_bytes, max_frames, heading_alignment)
             : run<Fixed32>(sensor_bytes, host_bytes, max_frames, false);  // estimation.hpp
}

}  // namespace suitkf::simrun

#include "suitkf/soak/soak_run.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>

#include "suitkf/boards/board_loop_config.hpp"
#include "suitkf/boards/suit_definition.hpp"
#include "suitkf/firmware/device_loop.hpp"
#include "suitkf/firmware/xbus_bus_source.hpp"
#include "suitkf/log/log_reader.hpp"
#include "suitkf/log/log_writer.hpp"
#include "suitkf/log/pose_stream.hpp"
#include "suitkf/logger/link_session.hpp"
#include "suitkf/protocol/pose_angle.hpp"
#include "suitkf/soak/soak_bus.hpp"

namespace suitkf::soak {
namespace {

using Loop = firmware::DeviceLoop<float, boards::kSuitSegments>;
constexpr size_t kUartBuffer = 4096;  // the sensor UART's receive buffer, bytes

// The device's host link: frames go into a byte queue the host side reads (lost or corrupted on
// purpose during a link fault); the host's bytes come back the other way.
class SoakLink final : public hal::HostLink {
 public:
  bool host_attached() const override { return true; }
  hal::IoStatus send_frame(const uint8_t* frame, size_t size) override {
    if (fault_ != Fault::kNone && is_pose(frame, size)) {
      ++poses_lost_;
      if (fault_ == Fault::kDrop) return hal::IoStatus::kOk;  // gone on the wire
      // One byte flipped inside the frame (never into a delimiter): it arrives, and fails.
      const size_t at = 1 + (poses_lost_ * 7919) % (size > 3 ? size - 2 : 1);
      to_host.insert(to_host.end(), frame, frame + size);
      uint8_t& b = to_host[to_host.size() - size + at];
      b = (b ^ 0x55) != 0 ? b ^ 0x55 : 0xAA;
      return hal::IoStatus::kOk;
    }
    to_host.insert(to_host.end(), frame, frame + size);
    return hal::IoStatus::kOk;
  }
  hal::IoResult receive(uint8_t* dst, size_t capacity, uint32_t) override {
    const size_t n = std::min(capacity, to_device.size());
    for (size_t i = 0; i < n; ++i) {
      dst[i] = to_device.front();
      to_device.pop_front();
    }
    return {n > 0 ? hal::IoStatus::kOk : hal::IoStatus::kTimeout, n};
  }

  enum class Fault { kNone, kDrop, kCorrupt };
  void set_fault(Fault f) { fault_ = f; }
  uint64_t poses_lost() const { return poses_lost_; }

  std::deque<uint8_t> to_host, to_device;

 private:
  bool is_pose(const uint8_t* frame, size_t size) {
    bool pose = false;
    protocol::FrameDecoder d;
    d.push(protocol::ConstByteSpan(frame, size),
           [&](const protocol::Message& m) { pose = m.type == protocol::MessageType::kPoseFrame; });
    return pose;
  }
  Fault fault_ = Fault::kNone;
  uint64_t poses_lost_ = 0;
};

// The host's end of that link, as the logger's transport would present it.
class HostPort final : public hal::BytePort {
 public:
  explicit HostPort(SoakLink* link) : link_(link) {}
  hal::IoResult read(uint8_t* dst, size_t capacity, uint32_t) override {
    const size_t n = std::min(capacity, link_->to_host.size());
    if (n == 0) return {hal::IoStatus::kTimeout, 0};
    std::copy_n(link_->to_host.begin(), n, dst);
    link_->to_host.erase(link_->to_host.begin(), link_->to_host.begin() + n);
    return {hal::IoStatus::kOk, n};
  }
  hal::IoResult write(const uint8_t* src, size_t size, uint32_t) override {
    link_->to_device.insert(link_->to_device.end(), src, src + size);
    return {hal::IoStatus::kOk, size};
  }

 private:
  SoakLink* link_;
};

// One device: the board's loop on its own virtual clock and sensor UART.
struct Device {
  Device(SensorBus* bus, bool faulted, float rate_hz)
      : port(&clock, bus, faulted, 1000 + firmware::period_us(rate_hz),
             static_cast<uint32_t>(firmware::period_us(rate_hz)), kUartBuffer),
        source(&port, &clock, soak_suit(), rate_hz) {}
  bool configure(float rate_hz, bool constraints) {
    firmware::LoopConfig config = boards::board_loop_config("soak");
    config.rate_hz = rate_hz;
    config.diagnostics_every_frames = static_cast<uint32_t>(rate_hz + 0.5f);
    config.use_constraints = constraints;
    firmware::LoopPorts ports;
    ports.clock = &clock;
    ports.sensors = &source;
    ports.link = &link;
    ports.losses = &source;
    return loop->configure(soak_suit(), config, ports) == Status::kOk;
  }
  VirtualClock clock;
  PacedSensorPort port;
  firmware::XbusBusSource source;
  SoakLink link;
  std::unique_ptr<Loop> loop = std::make_unique<Loop>();  // large: on the heap
};

bool is_dropout(FaultKind k) {
  return k == FaultKind::kDropSegment || k == FaultKind::kDropLimb || k == FaultKind::kDropAll;
}

// Follows the episodes through the run: the error during and after each, and when it was last
// at or above the recovery threshold.
class EpisodeTracker {
 public:
  EpisodeTracker(const std::vector<FaultEpisode>& episodes, double rate_hz, double threshold_deg,
                 SoakReport* report)
      : episodes_(episodes), rate_(rate_hz), threshold_(threshold_deg), r_(report) {}

  void add(uint32_t j, double error_deg) {
    while (next_ < episodes_.size() && episodes_[next_].first <= j) {
      finish();
      current_ = static_cast<int>(next_++);
      excursion_ = 0;
      last_bad_ = -1;
    }
    if (error_deg > r_->max_excursion_deg) {
      r_->max_excursion_deg = error_deg;
      r_->max_excursion_at_s = j / rate_;
      r_->max_excursion_kind = current_ >= 0 ? fault_name(episodes_[current_].kind) : "none";
    }
    if (current_ < 0) return;
    const FaultEpisode& e = episodes_[current_];
    excursion_ = std::max(excursion_, error_deg);
    if (j >= e.end && error_deg >= threshold_) last_bad_ = j;
    if (j >= e.end + static_cast<uint32_t>(rate_)) {
      r_->error_after_1s_max_deg = std::max(r_->error_after_1s_max_deg, error_deg);
    }
    end_seen_ = j;
  }
  void finish() {
    if (current_ < 0) return;
    const FaultEpisode& e = episodes_[current_];
    KindFigures& k = r_->kinds[static_cast<int>(e.kind)];
    ++k.episodes;
    ++r_->episodes;
    k.max_excursion_deg = std::max(k.max_excursion_deg, excursion_);
    // Recovered: below the threshold from some frame after the end through the last one seen
    // before the next episode, with a second of that at least.
    const bool ok = last_bad_ < 0 || end_seen_ >= static_cast<uint32_t>(last_bad_) + rate_;
    const double t = last_bad_ < 0 ? 0.0 : (last_bad_ + 1 - static_cast<double>(e.end)) / rate_;
    if (ok) {
      ++k.recovered;
      ++r_->recovered;
      k.sum_recovery_s += t;
      k.max_recovery_s = std::max(k.max_recovery_s, t);
      r_->max_recovery_s = std::max(r_->max_recovery_s, t);
      sum_recovery_ += t;
    }
    r_->episode_figures.push_back(
        {e.kind, e.first / rate_, (e.end - e.first) / rate_, excursion_, t, ok});
    r_->mean_recovery_s = r_->recovered > 0 ? sum_recovery_ / r_->recovered : 0;
    current_ = -1;
  }

 private:
  const std::vector<FaultEpisode>& episodes_;
  double rate_, threshold_;
  SoakReport* r_;
  size_t next_ = 0;
  int current_ = -1;
  double excursion_ = 0;
  int64_t last_bad_ = -1;
  uint32_t end_seen_ = 0;
  double sum_recovery_ = 0;
};

std::string temp_log_path() {
  char path[] = "/tmp/suitkf-soak-XXXXXX";
  const int fd = ::mkstemp(path);
  if (fd < 0) return "";
  ::close(fd);
  ::unlink(path);  // the writer creates it with its header
  return std::string(path) + ".skflog";
}

}  // namespace

MemoryUse memory_use() {
  MemoryUse m;
  FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return m;
  char line[256];
  while (std::fgets(line, sizeof line, f) != nullptr) {
    std::sscanf(line, "VmRSS: %ld", &m.rss_kb);
    std::sscanf(line, "VmHWM: %ld", &m.hwm_kb);
  }
  std::fclose(f);
  return m;
}

bool SoakReport::accounted() const {
  const bool session = frames_logged + frames_lost == frames_sent &&
                       frames_lost == frames_lost_on_link && restarts == 0;
  return error.empty() && session &&
         (!log_verified ||
          (log_poses == frames_logged && log_missed == frames_lost && log_corrupt == 0));
}

SoakReport run_soak(const SoakOptions& o) {
  SoakReport r;
  r.rate_hz = o.rate_hz;
  r.seed = o.seed;
  r.constraints = o.constraints;
  const auto wall0 = std::chrono::steady_clock::now();
  const float rate = static_cast<float>(o.rate_hz);
  const uint32_t period = static_cast<uint32_t>(firmware::period_us(rate));
  const uint32_t frames = static_cast<uint32_t>(std::lround(o.seconds * o.rate_hz));
  const std::vector<FaultEpisode> episodes =
      make_fault_schedule(o.seed, frames, o.rate_hz, o.mean_gap_s, o.quiet_s);
  const SuitMotion motion(o.seed);
  // The sensors' clock wraps (2^32 us) half an hour in, or half way through a shorter run.
  const uint32_t clock_start = 0u - static_cast<uint32_t>(std::min(1800.0, o.seconds / 2) * 1e6);
  SensorBus bus(&motion, period, clock_start, &episodes);
  auto faulty = std::make_unique<Device>(&bus, true, rate);
  auto clean = std::make_unique<Device>(&bus, false, rate);
  if (!faulty->configure(rate, o.constraints) || !clean->configure(rate, o.constraints)) {
    r.error = "the device loop rejected the suit or its settings";
    return r;
  }
  const std::string log_path = o.log_path.empty() ? temp_log_path() : o.log_path;
  log::LogWriter writer;
  std::string error;
  if (!writer.open(log_path, log::WriterOptions{}, &error)) {
    r.error = error;
    return r;
  }
  HostPort host_port(&faulty->link);
  logger::LinkSession session(host_port, &writer, 0);
  protocol::Command start;
  start.code = protocol::CommandCode::kStart;
  session.send(start, nullptr);
  clean->link.to_device.assign(faulty->link.to_device.begin(), faulty->link.to_device.end());

  EpisodeTracker tracker(episodes, o.rate_hz, o.recovered_deg, &r);
  size_t link_episode = 0;
  uint64_t last_diag_us = 0;
  bool diag_seen = false;
  const uint32_t report_every = static_cast<uint32_t>(300 * o.rate_hz);
  const uint32_t sensed = sensored_segments();
  // One frame to read Start, then one per instant.
  for (uint32_t f = 0; f <= frames; ++f) {
    if (f == static_cast<uint32_t>(o.rate_hz)) r.memory_start = memory_use();  // warmed up
    const uint32_t j = faulty->loop->sequence();
    while (link_episode < episodes.size() && episodes[link_episode].end <= j) ++link_episode;
    SoakLink::Fault lf = SoakLink::Fault::kNone;
    if (link_episode < episodes.size()) {
      const FaultEpisode& e = episodes[link_episode];
      if (e.kind == FaultKind::kLinkLoss && e.first <= j && j < e.end) {
        lf = e.seed % 2 == 0 ? SoakLink::Fault::kDrop : SoakLink::Fault::kCorrupt;
      }
    }
    faulty->link.set_fault(lf);
    faulty->loop->run_frame();
    clean->loop->run_frame();
    clean->link.to_host.clear();  // the clean loop's frames are read from the loop itself
    while (!faulty->link.to_host.empty()) {
      if (session.poll(0) != hal::IoStatus::kOk) {
        r.error = "the session stopped: " + session.log_error();
        return r;
      }
    }
    const logger::SessionStats& st = session.stats();
    if (st.has_diagnostics && st.diagnostics.timestamp_us != last_diag_us) {
      last_diag_us = st.diagnostics.timestamp_us;
      const double hz = st.diagnostics.frame_rate_hz_x100 / 100.0;
      if (!diag_seen || hz < r.measured_rate_hz_min) r.measured_rate_hz_min = hz;
      if (!diag_seen || hz > r.measured_rate_hz_max) r.measured_rate_hz_max = hz;
      diag_seen = true;
    }
    if (faulty->loop->sequence() == j || clean->loop->sequence() != faulty->loop->sequence()) {
      continue;  // no new pose (the Start frame), or the loops are out of step (never, in sim)
    }
    const protocol::PoseFrame& a = faulty->loop->last_pose();
    const protocol::PoseFrame& b = clean->loop->last_pose();
    // Every segment; without the joint constraints only the sensed ones: a segment without a
    // sensor is then unobservable, and its prediction wanders apart in the two runs.
    double worst = 0;
    for (int s = 0; s < a.segment_count; ++s) {
      if (!o.constraints && (sensed >> s & 1u) == 0) continue;
      worst = std::max(worst, protocol::segment_angle_deg(a.segments[s], b.segments[s]));
    }
    tracker.add(j, worst);
    const FaultEpisode* e = bus.episode_at(j);
    if (e != nullptr && is_dropout(e->kind)) {
      for (int s = 0; s < a.segment_count; ++s) {
        if ((e->segment_mask >> s & 1u) &&
            a.segments[s].status == protocol::SegmentStatus::kFresh) {
          ++r.dropout_frames_not_flagged;
        }
      }
    }
    if (o.progress && j > 0 && j % report_every == 0) {
      std::fprintf(stderr, "soak: %.0f s simulated, %llu frames logged, %llu lost, max %.2f deg\n",
                   j / o.rate_hz, static_cast<unsigned long long>(st.poses),
                   static_cast<unsigned long long>(st.missed_poses), r.max_excursion_deg);
    }
  }
  tracker.finish();
  r.memory_end = memory_use();
  r.simulated_s = faulty->loop->sequence() / o.rate_hz;
  r.frames_sent = faulty->loop->sequence();
  r.overruns = faulty->loop->overruns();
  r.stale_segment_frames = faulty->loop->diagnostics().stale();
  r.bus_lost_samples = faulty->source.lost_samples();
  r.uart_overflow_bytes = faulty->port.overflow_bytes();
  const sensors::xbus::Counters& c = faulty->source.bus_counters();
  r.garbage_bytes = c.garbage_bytes;
  r.bad_header = c.bad_header;
  r.bad_length = c.bad_length;
  r.bad_checksum = c.bad_checksum;
  r.non_finite = c.non_finite;
  const logger::SessionStats& st = session.stats();
  r.frames_logged = st.poses;
  r.frames_lost = st.missed_poses;
  r.frames_lost_on_link = faulty->link.poses_lost();
  r.bad_frames = st.bad_frames;
  r.restarts = st.restarts;
  writer.close(&error);
  struct stat sb {};
  if (::stat(log_path.c_str(), &sb) == 0) r.log_bytes = static_cast<uint64_t>(sb.st_size);
  if (o.verify_log) {
    const log::ReadResult read = log::read_log(log_path);
    if (read.ok()) {
      const log::PoseStream ps = log::decode_pose_stream(read.records, 0);
      r.log_verified = true;
      r.log_poses = ps.poses.size();
      r.log_missed = ps.missed_frames;
      r.log_gaps = ps.gaps.size();
      r.log_corrupt = read.report.corrupt_records;
      r.log_undecodable = ps.undecodable;
    } else {
      r.error = "the log does not read back: " + read.error;
    }
  }
  if (o.log_path.empty()) ::unlink(log_path.c_str());
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

}  // namespace suitkf::soak

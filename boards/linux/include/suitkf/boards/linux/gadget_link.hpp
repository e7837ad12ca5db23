// The common part of the Linux board's USB gadget links (FunctionFS vendor bulk, CDC-ACM, HID):
// the gadget's files block while the host does not read or write, so each link has a reader and
// a writer thread; the loop's thread only queues frames (dropped when the queue is full, which
// the loop counts) and takes received bytes. stop() wakes the threads (SIGUSR2 without
// SA_RESTART interrupts their blocking calls) and joins them.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include "suitkf/boards/linux/link_queues.hpp"
#include "suitkf/boards/linux/session_link.hpp"

namespace suitkf::linux_board {

class GadgetLink : public SessionLink {
 public:
  GadgetLink() = default;
  ~GadgetLink() override { stop(); }
  GadgetLink(const GadgetLink&) = delete;
  GadgetLink& operator=(const GadgetLink&) = delete;

  bool host_attached() const override { return attached_; }
  hal::IoStatus send_frame(const uint8_t* frame, size_t size) override;
  hal::IoResult receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) override;

  // Waits up to timeout_ms for the queued frames to be written (before the board exits).
  void drain(uint32_t timeout_ms);
  void stop();
  uint64_t frames_written() const { return frames_written_; }
  uint64_t frames_dropped() const { return frames_dropped_; }
  uint64_t bytes_received() const { return rx_.total(); }

 protected:
  static constexpr size_t kQueueFrames = 64;

  // Runs fn on a new thread; fn returns when stopping() is true or its file failed for good.
  template <class Fn>
  void spawn(Fn fn) {
    threads_.emplace_back([this, fn] {
      fn();
      ++finished_;
    });
  }
  bool stopping() const { return stopping_; }
  const std::atomic<bool>* stop_flag() const { return &stopping_; }
  void set_attached(bool a) { attached_ = a; }

  FrameQueue tx_{kQueueFrames};
  ByteInbox rx_;
  std::atomic<uint64_t> frames_written_{0};

 private:
  std::vector<std::thread> threads_;
  std::atomic<int> finished_{0};
  std::atomic<bool> stopping_{false};
  std::atomic<bool> attached_{false};
  std::atomic<uint64_t> frames_dropped_{0};
};

// Installs the no-op SIGUSR2 handler that stop() relies on (once per process).
void install_wakeup_signal();

}  // namespace suitkf::linux_board

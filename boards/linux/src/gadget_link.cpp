#include "suitkf/boards/linux/gadget_link.hpp"

#include <pthread.h>
#include <signal.h>

#include <chrono>
#include <cstring>

namespace suitkf::linux_board {
namespace {

void on_wakeup(int) {}

}  // namespace

void install_wakeup_signal() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_wakeup;  // no SA_RESTART: blocking reads and writes return EINTR
  sigemptyset(&sa.sa_mask);
  sigaction(SIGUSR2, &sa, nullptr);
}

hal::IoStatus GadgetLink::send_frame(const uint8_t* frame, size_t size) {
  if (!attached_) return hal::IoStatus::kDisconnected;
  if (tx_.push(frame, size)) return hal::IoStatus::kOk;
  ++frames_dropped_;
  return hal::IoStatus::kTimeout;
}

hal::IoResult GadgetLink::receive(uint8_t* dst, size_t capacity, uint32_t timeout_ms) {
  const size_t n = rx_.take(dst, capacity, timeout_ms);
  if (n == 0) return {hal::IoStatus::kTimeout, 0};
  return {hal::IoStatus::kOk, n};
}

void GadgetLink::drain(uint32_t timeout_ms) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (tx_.size() > 0 && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

void GadgetLink::stop() {
  if (threads_.empty()) return;
  stopping_ = true;
  attached_ = false;
  tx_.close();
  // A signal sent just before a thread enters its blocking call is lost: keep sending.
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (finished_ < static_cast<int>(threads_.size()) && std::chrono::steady_clock::now() < end) {
    for (std::thread& t : threads_) pthread_kill(t.native_handle(), SIGUSR2);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  for (std::thread& t : threads_) {
    if (finished_ >= static_cast<int>(threads_.size())) {
      t.join();
    } else {
      t.detach();  // stuck in the kernel: the process exit ends it
    }
  }
  threads_.clear();
}

}  // namespace suitkf::linux_board

// The FunctionFS peer: descriptors and strings to ep0 (then the UDC may be bound), ep0's events
// served on the main thread, and the echo: one thread reads bulk OUT (ep1) into a queue, another
// writes the queue to bulk IN (ep2). Two threads, because a host sends a whole transfer before it
// reads the echo: a peer blocked writing IN would stop reading OUT and both sides would wait.
// While the gadget is unbound or disabled the endpoint files fail (ESHUTDOWN) or block: the
// threads pause and reopen them, and a disable drops what was queued (a cable pull loses it too).
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ffs_descriptors.hpp"
#include "peers.hpp"

namespace suitkf::guest_peers {
namespace {

class ChunkQueue {
 public:
  void push(std::vector<unsigned char> chunk) {
    std::lock_guard<std::mutex> lock(mutex_);
    chunks_.push_back(std::move(chunk));
    ready_.notify_one();
  }
  std::vector<unsigned char> pop() {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait(lock, [this] { return !chunks_.empty(); });
    std::vector<unsigned char> chunk = std::move(chunks_.front());
    chunks_.pop_front();
    return chunk;
  }
  void clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    chunks_.clear();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::vector<unsigned char>> chunks_;
};

// Reads one high-speed packet at a time: a transfer that is a whole number of packets ends
// without a short packet, and a larger read would wait for data that never comes. A
// zero-length read is the host's ZLP ending such a transfer: it is queued (and echoed) too, so
// the host's IN transfer ends where its OUT transfer ended.
void read_bulk_out(const std::string& path, ChunkQueue& queue) {
  unsigned char buf[kHighSpeedBulkPacket];
  for (;;) {
    const int fd = ::open(path.c_str(), O_RDWR);
    while (fd >= 0) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) break;  // ESHUTDOWN: unbound or disabled
      queue.push(std::vector<unsigned char>(buf, buf + n));
    }
    if (fd >= 0) ::close(fd);
    pause_ms(20);
  }
}

void write_bulk_in(const std::string& path, ChunkQueue& queue) {
  for (;;) {
    const int fd = ::open(path.c_str(), O_RDWR);
    while (fd >= 0) {
      const std::vector<unsigned char> chunk = queue.pop();
      // Dropped when the gadget goes away under the write, as on a real unplug.
      if (::write(fd, chunk.data(), chunk.size()) < 0 && errno != ESHUTDOWN) break;
    }
    if (fd >= 0) ::close(fd);
    pause_ms(20);
  }
}

// Class or vendor requests to the interface: none are defined, so stall them (a transfer in the
// direction opposite to the request's data stage stalls ep0).
void stall(int ep0, const usb_ctrlrequest& setup) {
  if (setup.bRequestType & USB_DIR_IN) {
    [[maybe_unused]] ssize_t r = ::read(ep0, nullptr, 0);
  } else {
    [[maybe_unused]] ssize_t r = ::write(ep0, nullptr, 0);
  }
}

}  // namespace

int run_ffs_echo(const char* ffs_dir) {
  const std::string dir = ffs_dir;
  const int ep0 = ::open((dir + "/ep0").c_str(), O_RDWR);
  if (ep0 < 0) {
    report_errno("ffs", "open ep0");
    return 1;
  }
  const FfsDescriptors descriptors = ffs_descriptors();
  const FfsStrings strings = ffs_strings();
  if (!write_all(ep0, &descriptors, sizeof descriptors)) {
    report_errno("ffs", "write descriptors");
    return 1;
  }
  if (!write_all(ep0, &strings, sizeof strings)) {
    report_errno("ffs", "write strings");
    return 1;
  }
  static ChunkQueue queue;  // lives as long as the detached threads
  std::thread(read_bulk_out, dir + "/ep1", std::ref(queue)).detach();
  std::thread(write_bulk_in, dir + "/ep2", std::ref(queue)).detach();
  for (;;) {
    usb_functionfs_event events[4];
    const ssize_t n = ::read(ep0, events, sizeof events);
    if (n < 0) {
      if (errno != EINTR && errno != EAGAIN) pause_ms(20);
      continue;
    }
    for (size_t i = 0; i < static_cast<size_t>(n) / sizeof events[0]; ++i) {
      if (events[i].type == FUNCTIONFS_SETUP) stall(ep0, events[i].u.setup);
      if (events[i].type == FUNCTIONFS_DISABLE || events[i].type == FUNCTIONFS_UNBIND) {
        queue.clear();
      }
    }
  }
}

}  // namespace suitkf::guest_peers

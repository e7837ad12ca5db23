#include "suitkf/log/log_writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace suitkf::log {
namespace {

uint64_t monotonic_ms() {
  using namespace std::chrono;
  return duration_cast<milliseconds>(steady_clock::now().time_since_epoch()).count();
}

// Writes all of `size` bytes, retrying on EINTR and short writes.
bool write_all(int fd, const uint8_t* data, size_t size, std::string* error) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      *error = std::string("log write failed: ") + (n < 0 ? std::strerror(errno) : "no progress");
      return false;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  return true;
}

bool has_log_magic(int fd) {
  uint8_t magic[sizeof(kFileMagic)];
  if (::pread(fd, magic, sizeof(magic), 0) != static_cast<ssize_t>(sizeof(magic))) return false;
  return std::memcmp(magic, kFileMagic, sizeof(magic)) == 0;
}

}  // namespace

uint64_t unix_time_us() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

LogWriter::~LogWriter() {
  std::string ignored;
  close(&ignored);
}

bool LogWriter::open(const std::string& path, const WriterOptions& options, std::string* error) {
  std::string ignored;
  close(&ignored);
  options_ = options;
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    *error = "cannot open log " + path + ": " + std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    *error = "cannot stat log " + path + ": " + std::strerror(errno);
    ::close(fd);
    return false;
  }
  if (st.st_size == 0) {
    const std::vector<uint8_t> header = encode_file_header(unix_time_us());
    if (!write_all(fd, header.data(), header.size(), error) || ::fdatasync(fd) != 0) {
      ::close(fd);
      return false;
    }
  } else if (!has_log_magic(fd)) {
    *error = path + " exists and is not a suitkf log: refusing to append to it";
    ::close(fd);
    return false;
  }
  fd_ = fd;
  records_ = 0;
  last_sync_ms_ = monotonic_ms();
  return true;
}

bool LogWriter::append(const Record& record, std::string* error) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) {
    *error = "log is not open";
    return false;
  }
  if (record.payload.size() > kMaxPayloadSize) {
    *error = "log record payload too large";
    return false;
  }
  const std::vector<uint8_t> bytes = encode_record(record);
  if (!write_all(fd_, bytes.data(), bytes.size(), error)) return false;
  ++records_;
  const uint64_t now = monotonic_ms();
  if (now - last_sync_ms_ >= options_.sync_interval_ms) {
    last_sync_ms_ = now;
    return sync_locked(error);
  }
  return true;
}

bool LogWriter::append_link_frame(uint8_t source, uint64_t host_time_us, const uint8_t* frame,
                                  size_t size, std::string* error) {
  Record r;
  r.type = RecordType::kLinkFrame;
  r.source = source;
  r.host_time_us = host_time_us;
  r.payload.assign(frame, frame + size);
  return append(r, error);
}

bool LogWriter::append_event(uint8_t source, uint64_t host_time_us, const std::string& text,
                             std::string* error) {
  Record r;
  r.type = RecordType::kHostEvent;
  r.source = source;
  r.host_time_us = host_time_us;
  r.payload.assign(text.begin(), text.end());
  return append(r, error);
}

bool LogWriter::sync(std::string* error) {
  const std::lock_guard<std::mutex> lock(mutex_);
  return sync_locked(error);
}

bool LogWriter::sync_locked(std::string* error) {
  if (fd_ >= 0 && ::fdatasync(fd_) != 0) {
    *error = std::string("log fdatasync failed: ") + std::strerror(errno);
    return false;
  }
  return true;
}

bool LogWriter::close(std::string* error) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (fd_ < 0) return true;
  const bool synced = sync_locked(error);
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!closed && synced) *error = std::string("log close failed: ") + std::strerror(errno);
  return synced && closed;
}

}  // namespace suitkf::log
